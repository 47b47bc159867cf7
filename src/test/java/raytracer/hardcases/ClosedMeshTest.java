package raytracer.hardcases;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import raytracer.geometry.Ray;
import raytracer.geometry.Shape;
import raytracer.geometry.Triangle;
import raytracer.lang.SceneParser;
import raytracer.math.Vec3;
import raytracer.scene.SceneObject;
import raytracer.render.PrimaryRays;
import raytracer.scene.Camera;
import raytracer.scene.Scene;

/**
 * Hard case 4: closed triangle meshes. No ray passes between two triangles that share an edge or
 * a vertex, and none counts one crossing of the surface twice: over all the triangles of a
 * closed convex mesh, a ray that enters it hits exactly two.
 */
class ClosedMeshTest {

    static final List<Triangle> SPHERE = Meshes.uvSphere(Vec3.ZERO, 1, 24, 48);
    static final List<Triangle> CONE = Meshes.doubleCone(1, 1, 16);
    /** A coarser sphere for the rendered images, to keep them fast. */
    static final List<Triangle> RENDERED = Meshes.uvSphere(Vec3.ZERO, 1, 16, 32);

    /** Number of triangles the ray hits, counted over all of them. */
    static int crossings(List<? extends Shape> shapes, Ray ray) {
        int n = 0;
        for (Shape s : shapes) {
            if (s.intersect(ray, Double.POSITIVE_INFINITY, 0) < Double.POSITIVE_INFINITY) {
                n++;
            }
        }
        return n;
    }

    static List<Shape> textbook(List<Triangle> mesh) {
        return mesh.stream().map(Textbook::of).toList();
    }

    /**
     * Vertices, edge midpoints and centroids of a mesh (the points rays are aimed at), each with
     * the unit normals of the triangles that touch it.
     */
    static Map<Vec3, List<Vec3>> targets(List<Triangle> mesh) {
        Map<Vec3, List<Vec3>> points = new LinkedHashMap<>();
        for (Triangle t : mesh) {
            Vec3 a = t.v0(), b = t.v1(), c = t.v2();
            for (Vec3 p : List.of(a, b, c, a.plus(b).times(0.5), b.plus(c).times(0.5), c.plus(a).times(0.5),
                    a.plus(b).plus(c).times(1.0 / 3))) {
                points.computeIfAbsent(p, k -> new ArrayList<>()).add(t.normal());
            }
        }
        return points;
    }

    /**
     * Rays from {@code eye} at the points of a convex mesh whose every touching triangle faces
     * the eye (so that the ray enters the solid there, rather than grazing its rim): how many do
     * not cross exactly two triangles.
     */
    static int wrongCounts(List<? extends Shape> shapes, Map<Vec3, List<Vec3>> targets, Vec3 eye) {
        int wrong = 0;
        for (Map.Entry<Vec3, List<Vec3>> e : targets.entrySet()) {
            Vec3 p = e.getKey(), toEye = eye.minus(p).normalized();
            if (e.getValue().stream().anyMatch(n -> n.dot(toEye) < 0.1)) {
                continue;
            }
            if (crossings(shapes, new Ray(eye, toEye.negate())) != 2) {
                wrong++;
            }
        }
        return wrong;
    }

    static final Vec3[] EYES = {new Vec3(0.3, -0.7, 4.1), new Vec3(-3.3, 1.9, 0.45), new Vec3(2.5, 2.5, -2.5),
        new Vec3(0, 0, 5), new Vec3(5, 0, 0)};

    @Test
    void raysAimedAtEveryVertexEdgeAndFaceOfATessellatedSphereCrossItTwice() {
        Map<Vec3, List<Vec3>> targets = targets(SPHERE);
        for (Vec3 eye : EYES) {
            assertEquals(0, wrongCounts(SPHERE, targets, eye), "from " + eye);
        }
    }

    @Test
    void raysAimedAtTheFansOfADoubleConeCrossItTwice() {
        Map<Vec3, List<Vec3>> targets = targets(CONE);
        for (Vec3 eye : EYES) {
            assertEquals(0, wrongCounts(CONE, targets, eye), "from " + eye);
        }
    }

    @Test
    void mollerTrumboreMissesOrDoubleCountsSomeOfThem() {
        int sphere = 0, cone = 0;
        List<Shape> mtSphere = textbook(RENDERED), mtCone = textbook(CONE);
        for (Vec3 eye : EYES) {
            sphere += wrongCounts(mtSphere, targets(RENDERED), eye);
            cone += wrongCounts(mtCone, targets(CONE), eye);
        }
        assertTrue(sphere > 0 && cone > 0, sphere + " " + cone);
    }

    /**
     * Axis-aligned rays through the exact positions of vertices and edge midpoints (x and y are
     * exact doubles, the ray runs along z): the edge functions are exactly zero and the tie rule
     * alone decides. Through each pole, 32 triangles meet; exactly one of each fan is hit.
     */
    @Test
    void axisRaysExactlyThroughVerticesAndEdgesCrossTwice() {
        int wrongOurs = 0, wrongTextbook = 0, tested = 0;
        for (List<Triangle> mesh : List.of(RENDERED, CONE)) {
            List<Shape> mt = textbook(mesh);
            for (Vec3 p : targets(mesh).keySet()) {
                if (Math.hypot(p.x(), p.y()) > 0.9) {
                    continue; // at the rim, seen along z
                }
                for (double dz : new double[] {-1, 1}) {
                    Ray ray = new Ray(p.x(), p.y(), -8 * dz, 0, 0, dz);
                    tested++;
                    if (crossings(mesh, ray) != 2) {
                        wrongOurs++;
                    }
                    if (crossings(mt, ray) != 2) {
                        wrongTextbook++;
                    }
                }
            }
        }
        assertEquals(0, wrongOurs);
        assertTrue(wrongTextbook > 0);
    }

    /** Pixels of a render of the tessellated sphere, against the crossings of their rays. */
    record Silhouette(int pixels, int holes, int oddCounts, int background) {
    }

    static Silhouette inspect(Image img, Scene scene, List<? extends Shape> shapes) {
        return inspect(img, scene, shapes, 16, 32);
    }

    static Silhouette inspect(Image img, Scene scene, List<? extends Shape> shapes, int rings, int segments) {
        int w = scene.settings().width();
        PrimaryRays rays = new PrimaryRays(scene.camera(), w, w);
        // The polyhedron contains the ball of radius cos(pi/rings) cos(pi/segments) (minus rounding).
        double inner = Math.cos(Math.PI / rings) * Math.cos(Math.PI / segments) * 0.999;
        int holes = 0, odd = 0, background = 0;
        for (int j = 0; j < w; j++) {
            for (int i = 0; i < w; i++) {
                Ray ray = rays.through(i + 0.5, j + 0.5);
                int n = crossings(shapes, ray);
                boolean hit = img.value(j * w + i, 0) > 0;
                Vec3 o = ray.origin(), d = ray.direction();
                double along = -o.dot(d);
                double miss = o.plus(d.times(along)).length(); // distance from the centre to the ray
                if (n != 0 && n != 2) {
                    odd++;
                }
                if (!hit && (n != 0 || miss < inner)) {
                    holes++;
                }
                if (!hit) {
                    background++;
                }
            }
        }
        return new Silhouette(w * w, holes, odd, background);
    }

    static Scene sphereScene(Vec3 eye, List<? extends Shape> mesh) {
        return HardScenes.scene(64, new Camera(eye, Vec3.ZERO, Vec3.Y.plus(new Vec3(0.1, 0, 0.2)), 30), 0.3,
                List.of(HardScenes.light(new Vec3(1, 2, 3), 0.7)),
                mesh.stream().map(t -> HardScenes.object("triangle", t, HardScenes.WHITE)).toList());
    }

    @Test
    void noBackgroundPixelInsideTheSilhouetteOfTheRenderedSphere() {
        for (Vec3 eye : new Vec3[] {new Vec3(0.3, -0.7, 4.1), new Vec3(0, 0, 4), new Vec3(4, 0, 0)}) {
            Scene scene = sphereScene(eye, RENDERED);
            Silhouette ours = inspect(Renders.project(scene), scene, RENDERED);
            assertEquals(0, ours.holes(), ours.toString());
            assertEquals(0, ours.oddCounts(), ours.toString());
        }
    }

    @Test
    void theSceneFileHasNoHole() throws Exception {
        Scene scene = SceneParser.parse(Path.of("scenes/hard/closed-mesh.scene"));
        List<Shape> shapes = scene.objects().stream().map(SceneObject::shape).toList();
        Silhouette ours = inspect(Renders.project(scene), scene, shapes, 12, 24);
        assertEquals(0, ours.holes(), ours.toString());
        assertEquals(0, ours.oddCounts(), ours.toString());
    }

    /** Two triangles sharing an edge, in every order and winding: a ray exactly on the edge hits one. */
    @Test
    void aRayExactlyOnASharedEdgeHitsExactlyOneOfItsTriangles() {
        Vec3 a = new Vec3(0, -1, 0), b = new Vec3(0, 1, 0), l = new Vec3(-1, 0.25, 0), r = new Vec3(1, -0.5, 0);
        Vec3[][] lefts = {{a, b, l}, {b, a, l}, {l, a, b}, {b, l, a}}, rights = {{a, b, r}, {b, a, r}, {r, b, a}};
        for (Vec3[] p : lefts) {
            for (Vec3[] q : rights) {
                List<Triangle> pair = List.of(new Triangle(p[0], p[1], p[2]), new Triangle(q[0], q[1], q[2]));
                for (double y : new double[] {-0.5, 0, 0.25, 0.75}) {
                    for (double dz : new double[] {-1, 1}) {
                        for (double dx : new double[] {0.0, -0.0}) {
                            Ray ray = new Ray(0, y, -4 * dz, dx, 0, dz);
                            assertEquals(1, crossings(pair, ray), "y " + y + " dz " + dz);
                        }
                    }
                    // And slanted rays through the same points of the edge.
                    Ray slant = new Ray(new Vec3(0.3, y + 0.2, 2), new Vec3(-0.3, -0.2, -2).normalized());
                    assertEquals(1, crossings(pair, slant), "slanted, y " + y);
                }
            }
        }
    }
}
