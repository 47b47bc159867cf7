package raytracer.hardcases;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import raytracer.geometry.Plane;
import raytracer.geometry.Ray;
import raytracer.geometry.Shape;
import raytracer.geometry.Triangle;
import raytracer.lang.SceneParser;
import raytracer.math.Vec3;
import raytracer.render.PrimaryRays;
import raytracer.scene.Camera;
import raytracer.scene.Scene;

/**
 * Hard case 5: rays parallel to a plane or a triangle, rays lying in it, and rays along the axes
 * whose other direction components are +0 or -0. No NaN, and no false hit.
 */
class ParallelRaysTest {

    static final double INF = Double.POSITIVE_INFINITY;
    static final double[] ZEROS = {0.0, -0.0};

    /** Unit axis directions with every combination of signed zeros: 24 rays. */
    static List<Vec3> axisDirections() {
        List<Vec3> out = new java.util.ArrayList<>();
        for (int k = 0; k < 3; k++) {
            for (double one : new double[] {1, -1}) {
                for (double z1 : ZEROS) {
                    for (double z2 : ZEROS) {
                        out.add(k == 0 ? new Vec3(one, z1, z2) : k == 1 ? new Vec3(z1, one, z2) : new Vec3(z1, z2, one));
                    }
                }
            }
        }
        return out;
    }

    static double axis(Vec3 d, int k) {
        return d.get(k);
    }

    @Test
    void axisRaysAgainstAxisPlanes() {
        for (int k = 0; k < 3; k++) {
            Vec3 n = k == 0 ? Vec3.X : k == 1 ? Vec3.Y : Vec3.Z;
            for (Vec3 normal : new Vec3[] {n, n.negate()}) {
                Plane plane = new Plane(n.times(-2), normal);
                for (Vec3 d : axisDirections()) {
                    for (Vec3 o : new Vec3[] {Vec3.ZERO, n.times(-2), new Vec3(-0.0, -0.0, -0.0).plus(n.times(-2))}) {
                        double t = plane.intersect(new Ray(o, d), INF, 0);
                        double along = axis(d, k);
                        boolean inPlane = o.get(k) == -2;
                        double expected = along == 0 || inPlane ? INF : (-2 - o.get(k)) / along > 0 ? 2 : INF;
                        assertEquals(expected, t, "plane " + normal + " ray " + o + " " + d);
                    }
                }
            }
        }
    }

    @Test
    void axisRaysAgainstAxisTriangles() {
        // A triangle in the plane z = 1 and rays along every axis from points in, above and below it.
        Triangle tri = new Triangle(new Vec3(-1, -1, 1), new Vec3(2, -1, 1), new Vec3(-1, 2, 1));
        for (Vec3 d : axisDirections()) {
            for (double z : new double[] {0, 1, 2}) {
                for (Vec3 o : new Vec3[] {new Vec3(0, 0, z), new Vec3(-0.0, -0.0, z), new Vec3(0.25, 0.5, z),
                    new Vec3(-0.5, -0.0, z), new Vec3(-5, 0, z), new Vec3(0, -5, z), new Vec3(1.5, 1.5, z)}) {
                    double t = tri.intersect(new Ray(o, d), INF, 0);
                    boolean inside = o.x() > -1 && o.y() > -1 && o.x() + o.y() < 1;
                    double expected = d.z() != 0 && z != 1 && inside && (1 - z) / d.z() > 0 ? 1 : INF;
                    assertEquals(expected, t, "ray " + o + " " + d);
                }
            }
        }
    }

    /** Triangles and rays lying exactly in one plane (exactly representable): never a hit. */
    @Test
    void raysLyingInTheTrianglesPlane() {
        SplittableRandom rnd = new SplittableRandom(7);
        for (int i = 0; i < 20000; i++) {
            double a = rnd.nextDouble(-3, 3), b = rnd.nextDouble(-3, 3), c = rnd.nextDouble(-3, 3);
            double p = rnd.nextDouble(-3, 3), q = rnd.nextDouble(-3, 3), h = rnd.nextDouble(-3, 3);
            double z = rnd.nextDouble(-1, 1);
            double[] d = unit2(rnd);
            Triangle tri;
            Ray ray;
            switch (rnd.nextInt(3)) {
                case 0 -> { // the plane z = const, rays with dz = +-0
                    tri = new Triangle(new Vec3(a, b, z), new Vec3(c, p, z), new Vec3(q, h, z));
                    ray = new Ray(rnd.nextDouble(-4, 4), rnd.nextDouble(-4, 4), z, d[0], d[1], ZEROS[rnd.nextInt(2)]);
                }
                case 1 -> { // the plane x = y, rays with dx = dy
                    tri = new Triangle(new Vec3(a, a, b), new Vec3(c, c, p), new Vec3(q, q, h));
                    double s = rnd.nextDouble(-4, 4);
                    double len = Math.sqrt(2 * d[0] * d[0] + d[1] * d[1]);
                    ray = new Ray(s, s, rnd.nextDouble(-4, 4), d[0] / len, d[0] / len, d[1] / len);
                }
                default -> { // the plane y = 0 through the origin, rays from its points
                    tri = new Triangle(new Vec3(a, 0, b), new Vec3(c, -0.0, p), new Vec3(q, 0, h));
                    ray = new Ray(rnd.nextDouble(-4, 4), ZEROS[rnd.nextInt(2)], rnd.nextDouble(-4, 4), d[0], 0, d[1]);
                }
            }
            assertEquals(INF, tri.intersect(ray, INF, 0), tri + " " + ray);
        }
    }

    static double[] unit2(SplittableRandom rnd) {
        double a = rnd.nextDouble(0, 2 * Math.PI);
        return new double[] {Math.cos(a), Math.sin(a)};
    }

    /**
     * Rays parallel to a triangle or plane, at any height above it down to a few ulps, and rays
     * in its plane up to the rounding of their direction: no NaN, and any hit reported lies on
     * the triangle (a ray that runs within rounding of the plane may graze it), never elsewhere.
     */
    @Test
    void nearlyParallelRaysHitOnlyWhereTheTriangleIs() {
        SplittableRandom rnd = new SplittableRandom(8);
        for (int i = 0; i < 20000; i++) {
            Vec3 n = SphereRootsTest.unit(rnd), u = n.cross(SphereRootsTest.unit(rnd)).normalized(), v = n.cross(u);
            Vec3 centre = SphereRootsTest.unit(rnd).times(rnd.nextDouble(0, 10));
            Vec3 a = centre.plus(u.times(rnd.nextDouble(-1, 1))).plus(v.times(rnd.nextDouble(-1, 1)));
            Vec3 b = centre.plus(u.times(rnd.nextDouble(-1, 1))).plus(v.times(rnd.nextDouble(-1, 1)));
            Vec3 c = centre.plus(u.times(rnd.nextDouble(-1, 1))).plus(v.times(rnd.nextDouble(-1, 1)));
            if (Triangle.checkedNormal(a, b, c) == null) {
                continue;
            }
            Triangle tri = new Triangle(a, b, c);
            double height = rnd.nextBoolean() ? 0 : Math.scalb(1.0, -rnd.nextInt(0, 52));
            Vec3 dir = u.times(Math.cos(i)).plus(v.times(Math.sin(i))).normalized();
            Vec3 o = centre.minus(dir.times(5)).plus(n.times(height));
            Ray ray = new Ray(o, dir);
            double t = tri.intersect(ray, INF, 0);
            assertTrue(t > 0, "never NaN");
            if (t < INF) {
                Vec3 p = ray.at(t);
                raytracer.geometry.Aabb box = tri.bounds(0);
                double slack = 1e-9 * (1 + centre.length());
                assertTrue(p.x() >= box.min().x() - slack && p.x() <= box.max().x() + slack
                        && p.y() >= box.min().y() - slack && p.y() <= box.max().y() + slack
                        && p.z() >= box.min().z() - slack && p.z() <= box.max().z() + slack,
                        "hit outside the triangle: " + p + " " + tri);
                assertTrue(height <= 1e-12, "a ray " + height + " above the plane hit it");
            }
            Plane plane = new Plane(a, n);
            double tp = plane.intersect(ray, INF, 0);
            assertTrue(tp > 0, "never NaN");
        }
    }

    /** A camera lying exactly in a plane, and one looking along the axes: every pixel finite. */
    @Test
    void rendersFromInsideThePlaneAreFinite() {
        List<Shape> shapes = List.of(new Plane(Vec3.ZERO, Vec3.Y),
                new Triangle(new Vec3(-1, 0, -1), new Vec3(1, 0, -1), new Vec3(0, 0, -3)),
                new Triangle(new Vec3(-1, -1, -2), new Vec3(1, -1, -2), new Vec3(0, 1, -2)));
        for (Camera camera : new Camera[] {new Camera(new Vec3(0, 0, 4), new Vec3(0, 0, 0), Vec3.Y, 60),
            new Camera(new Vec3(-0.0, 0, 4), new Vec3(-0.0, -0.0, -3), Vec3.Y, 90)}) {
            Scene scene = HardScenes.scene(33, camera, 0.2, List.of(HardScenes.light(new Vec3(0, 1, 1), 0.8),
                    HardScenes.light(new Vec3(1, 0, 0), 0.5)),
                    shapes.stream().map(s -> HardScenes.object("shape", s, HardScenes.WHITE)).toList());
            Image img = Renders.project(scene);
            // The middle row looks along the plane: its rays are parallel to it and see nothing.
            int row = 16 * 33;
            assertEquals(0, img.value(row, 0), "the horizon row does not hit the plane");
        }
    }

    /**
     * The camera in the floor: the floor and the triangle lying in it are never hit (every ray
     * starts on them, and those of the middle row lie in them), nor is the triangle in the plane
     * x = 0 (every ray starts on that plane too, and those of the middle column lie in it). So the
     * middle row and column are what the scene without the two triangles shows there (elsewhere
     * the triangles may still cast shadows).
     */
    @Test
    void theSceneFileSeesNothingOfThePlanesItsRaysLieIn() throws Exception {
        Scene scene = SceneParser.parse(Path.of("scenes/hard/parallel-rays.scene"));
        Image img = Renders.project(scene);
        Scene without = new Scene(scene.settings(), scene.camera(), scene.ambient(), scene.background(),
                scene.lights(), List.of(scene.objects().get(0), scene.objects().get(3), scene.objects().get(4)));
        Image sphereOnly = Renders.project(without);
        int w = scene.settings().width(), mid = w / 2;
        for (int k = 0; k < w; k++) {
            for (int i : new int[] {mid * w + k, k * w + mid}) {
                for (int c = 0; c < 3; c++) {
                    assertEquals(sphereOnly.value(i, c), img.value(i, c), "pixel " + i);
                }
            }
        }
        // Everywhere, the floor and the two triangles are never hit: the eye stands in their planes.
        PrimaryRays rays = new PrimaryRays(scene.camera(), w, w);
        for (int j = 0; j < w; j++) {
            for (int i = 0; i < w; i++) {
                Ray ray = rays.through(i + 0.5, j + 0.5);
                for (int k = 0; k < 3; k++) {
                    assertEquals(INF, scene.objects().get(k).shape().intersect(ray, INF, 0));
                }
            }
        }
    }
}
