package raytracer.accel;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import raytracer.geometry.Hit;
import raytracer.geometry.Plane;
import raytracer.geometry.Ray;
import raytracer.geometry.Shape;
import raytracer.geometry.ShapeList;
import raytracer.geometry.Sphere;
import raytracer.geometry.Triangle;
import raytracer.geometry.TriangleMesh;
import raytracer.math.Vec3;
import raytracer.mesh.ObjReader;

class BvhTest {

    private static Vec3 randomPoint(SplittableRandom r, double extent) {
        return new Vec3(r.nextDouble(-extent, extent), r.nextDouble(-extent, extent), r.nextDouble(-extent, extent));
    }

    private static Vec3 randomDirection(SplittableRandom r) {
        // One ray in four runs along an axis or in a coordinate plane: zero components, infinite reciprocals.
        while (true) {
            Vec3 d = randomPoint(r, 1);
            int kind = r.nextInt(8);
            if (kind == 0) {
                d = new Vec3(d.x(), 0, 0);
            } else if (kind == 1) {
                d = new Vec3(0, d.y(), d.z());
            }
            if (d.length() > 1e-3) {
                return d.normalized();
            }
        }
    }

    /** A grid of {@code n x n} quads on the unit square at height z, two triangles each: shared edges and vertices. */
    static TriangleMesh grid(int n, double z) {
        double[] p = new double[3 * (n + 1) * (n + 1)];
        for (int j = 0; j <= n; j++) {
            for (int i = 0; i <= n; i++) {
                int v = 3 * (j * (n + 1) + i);
                p[v] = (double) i / n;
                p[v + 1] = (double) j / n;
                p[v + 2] = z + 0.1 * Math.sin(7.0 * i / n) * Math.cos(5.0 * j / n);
            }
        }
        int[] t = new int[6 * n * n];
        int k = 0;
        for (int j = 0; j < n; j++) {
            for (int i = 0; i < n; i++) {
                int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
                t[k++] = a;
                t[k++] = b;
                t[k++] = d;
                t[k++] = a;
                t[k++] = d;
                t[k++] = c;
            }
        }
        return TriangleMesh.adopt(p, t, null, null);
    }

    static List<Shape> randomScene(SplittableRandom r, int spheres, int triangles) {
        List<Shape> shapes = new ArrayList<>();
        for (int i = 0; i < spheres; i++) {
            shapes.add(new Sphere(randomPoint(r, 4), r.nextDouble(0.01, 0.6)));
        }
        for (int i = 0; i < triangles; i++) {
            Vec3 a = randomPoint(r, 4);
            Vec3 b = a.plus(randomPoint(r, 0.7)), c = a.plus(randomPoint(r, 0.7));
            if (Triangle.checkedNormal(a, b, c) != null) {
                shapes.add(new Triangle(a, b, c));
            }
        }
        shapes.add(new Plane(new Vec3(0, -4, 0), new Vec3(0, 1, 0.1)));
        shapes.add(grid(12, 0.3));
        // The same sphere twice and the same mesh twice: exact ties, which the lower index must win.
        Sphere twin = new Sphere(new Vec3(0.5, 0.5, 2), 0.4);
        shapes.add(twin);
        shapes.add(twin);
        TriangleMesh g = grid(5, -1);
        shapes.add(g);
        shapes.add(g);
        return shapes;
    }

    private static void assertSameAnswers(List<Shape> shapes, SplittableRandom r, int rays, double extent) {
        ShapeList list = new ShapeList(shapes);
        Bvh bvh = Bvh.build(shapes);
        int hits = 0;
        for (int i = 0; i < rays; i++) {
            Vec3 origin = randomPoint(r, extent);
            // Half the rays aim at a point near the middle of the scene, the others go anywhere.
            Vec3 dir = r.nextBoolean() ? randomDirection(r)
                    : randomPoint(r, 0.5).plus(new Vec3(0.5, 0.5, 0)).minus(origin).normalized();
            Ray ray = new Ray(origin, dir);
            double tMax = r.nextInt(4) == 0 ? r.nextDouble(0.1, 5) : Double.POSITIVE_INFINITY;
            Hit expected = list.closestHit(ray, tMax);
            Hit actual = bvh.closestHit(ray, tMax);
            assertEquals(expected, actual, ray::toString); // record equality: t bit for bit, shape, primitive
            assertEquals(list.occluded(ray, tMax), bvh.occluded(ray, tMax), ray::toString);
            if (expected != null) {
                hits++;
            }
        }
        assertTrue(hits > rays / 10, "too few hits for the test to mean anything: " + hits);
    }

    @ParameterizedTest
    @ValueSource(longs = {1, 2, 3, 4})
    void sameHitsAsThePlainListOnRandomScenes(long seed) {
        SplittableRandom r = new SplittableRandom(seed);
        assertSameAnswers(randomScene(r, 200, 300), r, 4000, 5);
    }

    @Test
    void sameHitsOnRaysThroughSharedEdgesAndVertices() {
        // Rays aimed exactly at grid vertices and edge midpoints: a watertight mesh must be hit,
        // and by the same triangle as the list picks.
        TriangleMesh g = grid(8, 0);
        List<Shape> shapes = List.of(g);
        ShapeList list = new ShapeList(shapes);
        Bvh bvh = Bvh.build(shapes);
        for (int j = 1; j < 16; j++) {
            for (int i = 1; i < 16; i++) {
                Vec3 target = new Vec3(i / 16.0, j / 16.0, 0);
                Vec3 origin = new Vec3(0.5, 0.5, 3);
                Ray ray = new Ray(origin, target.minus(origin).normalized());
                Hit expected = list.closestHit(ray, Double.POSITIVE_INFINITY);
                assertNotNull(expected);
                assertEquals(expected, bvh.closestHit(ray, Double.POSITIVE_INFINITY));
            }
        }
    }

    @Test
    void emptyAndUnboundedOnly() {
        Bvh empty = Bvh.build(List.of());
        Ray ray = new Ray(new Vec3(0, 0, 0), new Vec3(0, 0, 1));
        assertNull(empty.closestHit(ray, Double.POSITIVE_INFINITY));
        Bvh planes = Bvh.build(List.of(new Plane(new Vec3(0, 0, 2), Vec3.Z), new Plane(new Vec3(0, 0, 1), Vec3.Z)));
        assertEquals(new Hit(1, 1, 0), planes.closestHit(ray, Double.POSITIVE_INFINITY));
        assertTrue(planes.occluded(ray, 1.5));
        assertEquals(0, planes.nodeCount());
    }

    @Test
    void rayLyingInABoxFaceStillFindsTheTriangleThere() {
        // The triangle lies in the plane x = 0, which is a face of its (flat) box; a ray in that
        // plane, parallel to the x = 0 slabs, hits its edge-on... not at all (edge-on triangles are
        // not hit), but a triangle behind it in the same plane's box must still be found.
        Triangle flat = new Triangle(new Vec3(0, -1, 5), new Vec3(0, 1, 5), new Vec3(0, 0, 6));
        Sphere ball = new Sphere(new Vec3(0, 0, 10), 1);
        List<Shape> shapes = new ArrayList<>();
        shapes.add(flat);
        shapes.add(ball);
        Ray ray = new Ray(new Vec3(0, 0, 0), new Vec3(0, 0, 1));
        assertEquals(new ShapeList(shapes).closestHit(ray, Double.POSITIVE_INFINITY),
                Bvh.build(shapes).closestHit(ray, Double.POSITIVE_INFINITY));
    }

    @Test
    void largeMeshBuiltInParallelGivesTheSameHits() {
        // Enough triangles to fork build tasks.
        SplittableRandom r = new SplittableRandom(9);
        List<Shape> shapes = List.of(grid(120, 0), grid(60, 0.05));
        Bvh bvh = Bvh.build(shapes);
        assertEquals(2 * 120 * 120 + 2 * 60 * 60, bvh.entryCount());
        assertTrue(bvh.depth() < 64, "depth " + bvh.depth());
        assertSameAnswers(shapes, r, 1500, 1.5);
    }

    @Test
    void sharedBunnyMesh() throws Exception {
        Path file = Path.of("../shared/models/stanford-bunny.obj");
        assumeTrue(Files.isReadable(file), "shared models are not present");
        TriangleMesh bunny = ObjReader.read(file, false).mesh();
        SplittableRandom r = new SplittableRandom(5);
        ShapeList list = new ShapeList(List.of(bunny));
        Bvh bvh = Bvh.build(List.of(bunny));
        int hits = 0;
        for (int i = 0; i < 300; i++) {
            // From a sphere around the bunny toward points inside its box.
            Vec3 target = new Vec3(r.nextDouble(-0.09, 0.06), r.nextDouble(0.04, 0.18), r.nextDouble(-0.06, 0.05));
            Vec3 origin = target.plus(randomDirection(r).times(0.5));
            Ray ray = new Ray(origin, target.minus(origin).normalized());
            Hit expected = list.closestHit(ray, Double.POSITIVE_INFINITY);
            assertEquals(expected, bvh.closestHit(ray, Double.POSITIVE_INFINITY));
            hits += expected == null ? 0 : 1;
        }
        assertTrue(hits > 100);
    }
}
