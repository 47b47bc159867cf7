package raytracer.accel;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import raytracer.geometry.Hit;
import raytracer.geometry.Ray;
import raytracer.geometry.Shape;
import raytracer.geometry.ShapeList;
import raytracer.geometry.Sphere;
import raytracer.geometry.TriangleMesh;
import raytracer.math.Vec3;

/**
 * The tree the builder makes: its structure (every entry in exactly one leaf, every box holding
 * what lies under it), its answers (those of the plain list, on triangle soups made to be hard for
 * a builder), the parallel build against the sequential one, and the two-thread partition against
 * a plain one written here.
 */
class BvhBuilderTest {

    static final int SEQUENTIAL = Integer.MAX_VALUE;

    /** A soup of triangles and its vertex coordinates (nine per triangle, in order). */
    record Soup(TriangleMesh mesh, double[] vertices) {
    }

    /**
     * {@code count} separate triangles in the cube [-1, 1]^3, of several kinds in turn: ordinary
     * small ones, ones flat in an axis plane (a box of no thickness), long slivers, boxes all
     * centred on one of two points (many coincident centroids, boxes of every size), and exact
     * copies of one triangle (everything coincident).
     */
    static Soup soup(SplittableRandom r, int count) {
        double[] p = new double[9 * count];
        Vec3 centreA = new Vec3(0.25, -0.125, 0.5), centreB = new Vec3(-0.5, 0.375, -0.25);
        double[] copy = {0.1, 0.2, 0.3, 0.15, 0.21, 0.33, 0.12, 0.26, 0.31};
        for (int t = 0; t < count; t++) {
            int o = 9 * t;
            do {
                int kind = r.nextInt(10);
                if (kind < 4) { // ordinary
                    double x = r.nextDouble(-1, 1), y = r.nextDouble(-1, 1), z = r.nextDouble(-1, 1);
                    for (int v = 0; v < 3; v++) {
                        p[o + 3 * v] = x + r.nextDouble(-0.05, 0.05);
                        p[o + 3 * v + 1] = y + r.nextDouble(-0.05, 0.05);
                        p[o + 3 * v + 2] = z + r.nextDouble(-0.05, 0.05);
                    }
                } else if (kind < 6) { // flat in the plane of axis a
                    int a = r.nextInt(3);
                    double level = r.nextDouble(-1, 1);
                    double x = r.nextDouble(-1, 1), y = r.nextDouble(-1, 1), z = r.nextDouble(-1, 1);
                    for (int v = 0; v < 3; v++) {
                        p[o + 3 * v] = x + r.nextDouble(-0.1, 0.1);
                        p[o + 3 * v + 1] = y + r.nextDouble(-0.1, 0.1);
                        p[o + 3 * v + 2] = z + r.nextDouble(-0.1, 0.1);
                        p[o + 3 * v + a] = level;
                    }
                } else if (kind == 6) { // a sliver across much of the cube
                    double x = r.nextDouble(-1, 1), y = r.nextDouble(-1, 1), z = r.nextDouble(-1, 1);
                    double dx = r.nextDouble(-1, 1), dy = r.nextDouble(-1, 1), dz = r.nextDouble(-1, 1);
                    p[o] = x;
                    p[o + 1] = y;
                    p[o + 2] = z;
                    p[o + 3] = x + dx;
                    p[o + 4] = y + dy;
                    p[o + 5] = z + dz;
                    p[o + 6] = x + dx / 2 + 1e-3;
                    p[o + 7] = y + dy / 2;
                    p[o + 8] = z + dz / 2 - 1e-3;
                } else if (kind < 9) { // a box centred on one of two points: x in [-a, a], y in [-b, b], z in [-e, e]
                    Vec3 c = r.nextBoolean() ? centreA : centreB;
                    double a = r.nextDouble(0.001, 0.3), b = r.nextDouble(0.001, 0.3), e = r.nextDouble(0.001, 0.3);
                    double[] v = {c.x() - a, c.y() - b, c.z(), c.x() + a, c.y() - b, c.z() + e, c.x(), c.y() + b, c.z() - e};
                    System.arraycopy(v, 0, p, o, 9);
                } else { // the same triangle again
                    System.arraycopy(copy, 0, p, o, 9);
                }
            } while (TriangleMesh.isDegenerate(p, 3 * t, 3 * t + 1, 3 * t + 2)
                    && !Arrays.equals(p, o, o + 9, copy, 0, 9));
        }
        int[] tri = new int[3 * count];
        for (int i = 0; i < tri.length; i++) {
            tri[i] = i;
        }
        return new Soup(TriangleMesh.adopt(p.clone(), tri, null, null), p);
    }

    /** The soup with spheres beside it: some coincident, one tiny. */
    static List<Shape> withSpheres(Soup s, SplittableRandom r) {
        List<Shape> shapes = new ArrayList<>();
        shapes.add(new Sphere(new Vec3(0.25, -0.125, 0.5), 0.05));
        shapes.add(s.mesh());
        for (int i = 0; i < 40; i++) {
            shapes.add(new Sphere(new Vec3(r.nextDouble(-1, 1), r.nextDouble(-1, 1), r.nextDouble(-1, 1)), r.nextDouble(0.01, 0.2)));
        }
        shapes.add(new Sphere(new Vec3(0.25, -0.125, 0.5), 0.05));
        shapes.add(new Sphere(new Vec3(0.5, 0.5, 0.5), 1e-9));
        return shapes;
    }

    /** The exact box of entry (shape s, primitive p), worked out here from the coordinates. */
    static double[] exactBox(List<Shape> shapes, Soup soup, int s, int p) {
        Shape shape = shapes.get(s);
        if (shape == soup.mesh()) {
            double[] v = soup.vertices();
            double[] b = new double[6];
            for (int d = 0; d < 3; d++) {
                double x = v[9 * p + d], y = v[9 * p + 3 + d], z = v[9 * p + 6 + d];
                b[d] = Math.min(x, Math.min(y, z));
                b[3 + d] = Math.max(x, Math.max(y, z));
            }
            return b;
        }
        Sphere sp = (Sphere) shape;
        Vec3 c = sp.center();
        double rad = sp.radius();
        return new double[] {c.x() - rad, c.y() - rad, c.z() - rad, c.x() + rad, c.y() + rad, c.z() + rad};
    }

    /**
     * Walks the tree from the root: every node reached once, every leaf of 1 to
     * {@link BvhBuilder#MAX_LEAF} entries, the leaves' ranges covering each position once, every
     * node's box holding its children's boxes and its entries' exact boxes, and the entries being
     * each (shape, primitive) of the scene exactly once.
     */
    static void assertWellFormed(Bvh bvh, List<Shape> shapes, Soup soup) {
        float[] nd = bvh.nodeArray();
        int nodes = bvh.nodeCount(), entries = bvh.entryCount();
        int[] covered = new int[entries];
        boolean[] seen = new boolean[nodes];
        int[] stack = new int[4 * 64 + entries];
        int sp = 0;
        stack[sp++] = 0;
        while (sp > 0) {
            int n = stack[--sp];
            assertTrue(n >= 0 && n < nodes && !seen[n], "node " + n + " reached twice or out of range");
            seen[n] = true;
            int first = Float.floatToRawIntBits(nd[8 * n + 6]), count = Float.floatToRawIntBits(nd[8 * n + 7]);
            if (count > 0) {
                assertTrue(count <= BvhBuilder.MAX_LEAF, "leaf of " + count);
                for (int i = first; i < first + count; i++) {
                    covered[i]++;
                    double[] b = exactBox(shapes, soup, bvh.entryShapes()[i], bvh.entryPrimitives()[i]);
                    for (int d = 0; d < 3; d++) {
                        assertTrue(nd[8 * n + d] <= b[d] && nd[8 * n + 3 + d] >= b[3 + d], "entry " + i + " outside its leaf's box");
                    }
                }
            } else {
                for (int c = first; c < first + 2; c++) {
                    assertTrue(c > 0 && c < nodes, "child " + c);
                    for (int d = 0; d < 3; d++) {
                        assertTrue(nd[8 * n + d] <= nd[8 * c + d] && nd[8 * n + 3 + d] >= nd[8 * c + 3 + d], "child box outside its parent's");
                    }
                    stack[sp++] = c;
                }
            }
        }
        for (int i = 0; i < entries; i++) {
            assertEquals(1, covered[i], "leaf position " + i);
        }
        // Each (shape, primitive) once: as many entries as bounded primitives, no pair twice.
        long expected = 0;
        for (Shape s : shapes) {
            expected += s.primitiveCount();
        }
        assertEquals(expected, entries);
        long[] keys = new long[entries];
        for (int i = 0; i < entries; i++) {
            keys[i] = ((long) bvh.entryShapes()[i] << 32) | bvh.entryPrimitives()[i];
        }
        Arrays.sort(keys);
        for (int i = 1; i < entries; i++) {
            assertTrue(keys[i] != keys[i - 1], "an entry twice");
        }
    }

    /** Rays at random points of the scene and in random directions, against the plain list. */
    static void assertSameHits(Bvh bvh, List<Shape> shapes, SplittableRandom r, int rays) {
        ShapeList list = new ShapeList(shapes);
        int hits = 0;
        for (int i = 0; i < rays; i++) {
            Vec3 origin = new Vec3(r.nextDouble(-1.5, 1.5), r.nextDouble(-1.5, 1.5), r.nextDouble(-1.5, 1.5));
            Vec3 target = r.nextInt(3) == 0 ? new Vec3(0.25, -0.125, 0.5)
                    : new Vec3(r.nextDouble(-1, 1), r.nextDouble(-1, 1), r.nextDouble(-1, 1));
            Vec3 dir = target.minus(origin);
            if (r.nextInt(6) == 0) { // along an axis: infinite reciprocals
                int a = r.nextInt(3);
                dir = new Vec3(a == 0 ? 1 : 0, a == 1 ? 1 : 0, a == 2 ? -1 : 0);
            }
            Ray ray = new Ray(origin, dir.normalized());
            double tMax = r.nextInt(4) == 0 ? r.nextDouble(0.1, 2) : Double.POSITIVE_INFINITY;
            Hit expected = list.closestHit(ray, tMax);
            assertEquals(expected, bvh.closestHit(ray, tMax), ray::toString);
            assertEquals(list.occluded(ray, tMax), bvh.occluded(ray, tMax), ray::toString);
            hits += expected == null ? 0 : 1;
        }
        assertTrue(hits > rays / 4, "too few hits to mean anything: " + hits);
    }

    @ParameterizedTest
    @ValueSource(ints = {9, 100, 3000, 20_000})
    void smallAndMediumSoupsAreWellFormedAndAnswerAsTheList(int count) {
        SplittableRandom r = new SplittableRandom(count);
        Soup soup = soup(r, count);
        List<Shape> shapes = withSpheres(soup, r);
        Bvh bvh = Bvh.build(shapes);
        assertWellFormed(bvh, shapes, soup);
        assertSameHits(bvh, shapes, r, 400);
    }

    @Test
    void aSoupLargeEnoughToBeSampledAndSplitByTwoThreads() {
        // 70,000 triangles: the root and its larger children are binned on a sample; with these
        // thresholds the root is partitioned by two threads and every subtree of 64 entries or
        // more is a task of its own.
        SplittableRandom r = new SplittableRandom(77);
        Soup soup = soup(r, 70_000);
        List<Shape> shapes = withSpheres(soup, r);
        Bvh parallel = Bvh.build(shapes, 64, 40_000);
        assertWellFormed(parallel, shapes, soup);
        assertSameHits(parallel, shapes, r, 150);
        // The sequential build makes the same tree: the same entries in the same leaf order, the
        // same boxes along the same walk of the tree (node slots may be numbered otherwise).
        Bvh sequential = Bvh.build(shapes, SEQUENTIAL, SEQUENTIAL);
        assertArrayEquals(sequential.entryShapes(), parallel.entryShapes());
        assertArrayEquals(sequential.entryPrimitives(), parallel.entryPrimitives());
        assertEquals(walk(sequential), walk(parallel));
        assertEquals(sequential.depth(), parallel.depth());
        assertWellFormed(sequential, shapes, soup);
    }

    @Test
    void defaultParallelBuildAnswersAsTheSequentialOne() {
        SplittableRandom r = new SplittableRandom(5);
        Soup soup = soup(r, 40_000);
        List<Shape> shapes = withSpheres(soup, r);
        Bvh parallel = Bvh.build(shapes), sequential = Bvh.build(shapes, SEQUENTIAL, SEQUENTIAL);
        assertEquals(walk(sequential), walk(parallel));
        for (int i = 0; i < 500; i++) {
            Ray ray = new Ray(new Vec3(r.nextDouble(-2, 2), r.nextDouble(-2, 2), 2),
                    new Vec3(r.nextDouble(-0.5, 0.5), r.nextDouble(-0.5, 0.5), -1).normalized());
            assertEquals(sequential.closestHit(ray, Double.POSITIVE_INFINITY), parallel.closestHit(ray, Double.POSITIVE_INFINITY));
            assertEquals(sequential.occluded(ray, 3), parallel.occluded(ray, 3));
        }
    }

    /** The tree as text: each node's box and entries in depth-first order, children left first. */
    static String walk(Bvh bvh) {
        StringBuilder sb = new StringBuilder();
        float[] nd = bvh.nodeArray();
        int[] stack = new int[bvh.entryCount() + 64];
        int sp = 0;
        stack[sp++] = 0;
        while (sp > 0) {
            int n = stack[--sp];
            int first = Float.floatToRawIntBits(nd[8 * n + 6]), count = Float.floatToRawIntBits(nd[8 * n + 7]);
            for (int d = 0; d < 6; d++) {
                sb.append(nd[8 * n + d]).append(' ');
            }
            if (count > 0) {
                sb.append('[').append(first).append(' ').append(count).append("]\n");
            } else {
                sb.append("*\n");
                stack[sp++] = first + 1;
                stack[sp++] = first;
            }
        }
        return sb.toString();
    }

    // ---------------------------------------------------------------- the partitions

    /** The bin of doubled centroid {@code c}, as the builder's documentation defines it. */
    static int bin(float c, float cmin, float scale, int nb) {
        int j = (int) ((c - cmin) * scale);
        return Math.max(0, Math.min(nb - 1, j));
    }

    /**
     * Hoare's partition of records {@code [start, end)}: scan from the left for a record of bin
     * {@code split} or above, from the right for one below, swap them, until the scans meet.
     */
    static int hoare(float[] rec, int start, int end, int axis, float cmin, float scale, int nb, int split) {
        int i = start, k = end - 1;
        while (true) {
            while (i <= k && bin(rec[8 * i + axis] + rec[8 * i + 3 + axis], cmin, scale, nb) < split) {
                i++;
            }
            while (i <= k && bin(rec[8 * k + axis] + rec[8 * k + 3 + axis], cmin, scale, nb) >= split) {
                k--;
            }
            if (i >= k) {
                return i;
            }
            float[] t = Arrays.copyOfRange(rec, 8 * i, 8 * i + 8);
            System.arraycopy(rec, 8 * k, rec, 8 * i, 8);
            System.arraycopy(t, 0, rec, 8 * k, 8);
            i++;
            k--;
        }
    }

    /** Records of random boxes, with runs of equal centroids; the last two floats number them. */
    static float[] records(SplittableRandom r, int n) {
        float[] rec = new float[8 * n];
        for (int i = 0; i < n; i++) {
            for (int d = 0; d < 3; d++) {
                float c = r.nextInt(5) == 0 ? 0.5f : (float) r.nextDouble(-1, 1);
                float h = (float) r.nextDouble(0, 0.1);
                rec[8 * i + d] = c - h;
                rec[8 * i + 3 + d] = c + h;
            }
            rec[8 * i + 6] = Float.intBitsToFloat(i);
            rec[8 * i + 7] = Float.intBitsToFloat(-i);
        }
        return rec;
    }

    @Test
    void twoThreadPartitionIsHoaresPartition() {
        SplittableRandom r = new SplittableRandom(11);
        int n = 150_000;
        // Whole and part ranges; splits that send almost everything one way, none, and the middle.
        // The last two: a first bin far below every centroid (all go right, nothing to swap) and
        // far above (all go left).
        int[][] cases = {{0, n, 8}, {0, n, 1}, {0, n, 15}, {1234, n - 777, 5}, {16_384, 3 * 16_384, 9},
            {0, n, 8, -100}, {5, n, 8, 100}};
        for (int[] c : cases) {
            for (int axis = 0; axis < 3; axis++) {
                float[] rec = records(r, n);
                float[] expected = rec.clone();
                int start = c[0], end = c[1], split = c[2], nb = 16;
                float cmin = c.length > 3 ? c[3] : -2f, scale = nb * (1 - 0x1p-20f) / 4f;
                int mid = hoare(expected, start, end, axis, cmin, scale, nb, split);
                float[] left = new float[12], right = new float[12];
                BvhBuilder.initBounds(left);
                BvhBuilder.initBounds(right);
                BvhBuilder b = new BvhBuilder(rec, n, 64, 64);
                String what = "case " + Arrays.toString(c) + " axis " + axis;
                assertEquals(mid, b.parallelPartition(start, end, axis, cmin, scale, nb, split, left, right), what);
                assertArrayEquals(expected, rec, what);
                assertArrayEquals(bounds(expected, start, mid), left, what);
                assertArrayEquals(bounds(expected, mid, end), right, what);
            }
        }
    }

    @Test
    void sequentialPartitionWithBoundsIsHoaresPartition() {
        SplittableRandom r = new SplittableRandom(12);
        int n = 5000;
        for (int split = 1; split < 16; split += 3) {
            float[] rec = records(r, n);
            float[] expected = rec.clone();
            float cmin = -2f, scale = 16 * (1 - 0x1p-20f) / 4f;
            int mid = hoare(expected, 10, n - 10, 1, cmin, scale, 16, split);
            float[] left = new float[12], right = new float[12];
            BvhBuilder.initBounds(left);
            BvhBuilder.initBounds(right);
            assertEquals(mid, new BvhBuilder(rec, n, SEQUENTIAL, SEQUENTIAL)
                    .partitionWithBounds(10, n - 10, 1, cmin, scale, 16, split, left, right));
            assertArrayEquals(expected, rec);
            assertArrayEquals(bounds(expected, 10, mid), left);
            assertArrayEquals(bounds(expected, mid, n - 10), right);
        }
    }

    /** Box and doubled-centroid box of records {@code [a, b)}, worked out here. */
    static float[] bounds(float[] rec, int a, int b) {
        float[] out = {Float.POSITIVE_INFINITY, Float.POSITIVE_INFINITY, Float.POSITIVE_INFINITY,
            Float.NEGATIVE_INFINITY, Float.NEGATIVE_INFINITY, Float.NEGATIVE_INFINITY,
            Float.POSITIVE_INFINITY, Float.POSITIVE_INFINITY, Float.POSITIVE_INFINITY,
            Float.NEGATIVE_INFINITY, Float.NEGATIVE_INFINITY, Float.NEGATIVE_INFINITY};
        for (int i = a; i < b; i++) {
            for (int d = 0; d < 3; d++) {
                float lo = rec[8 * i + d], hi = rec[8 * i + 3 + d], c = lo + hi;
                out[d] = Math.min(out[d], lo);
                out[3 + d] = Math.max(out[3 + d], hi);
                out[6 + d] = Math.min(out[6 + d], c);
                out[9 + d] = Math.max(out[9 + d], c);
            }
        }
        return out;
    }

    // ---------------------------------------------------------------- rounding outward

    @Test
    void boxesRoundOutwardToTheNearestFloats() {
        SplittableRandom r = new SplittableRandom(3);
        List<Double> values = new ArrayList<>(List.of(0.0, -0.0, 1.0, -1.0, 0.1, -0.1, 1e-46, -1e-46, 1e-40, -1e-40,
                (double) Float.MIN_VALUE, -(double) Float.MIN_VALUE, (double) Float.MAX_VALUE, -(double) Float.MAX_VALUE,
                Math.nextUp((double) Float.MAX_VALUE), -Math.nextUp((double) Float.MAX_VALUE), 1e300, -1e300,
                Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY));
        for (int i = 0; i < 20_000; i++) {
            double m = r.nextDouble(-1, 1) * Math.pow(2, r.nextInt(-160, 140));
            values.add(m);
            values.add(Math.nextUp((double) (float) m));
            values.add(Math.nextDown((double) (float) m));
        }
        for (double v : values) {
            float lo = Bvh.down(v), hi = Bvh.up(v);
            // The largest float not above v and the smallest not below it.
            assertTrue(lo <= v && !(Math.nextUp(lo) <= v && Math.nextUp(lo) != lo), "down(" + v + ") = " + lo);
            assertTrue(hi >= v && !(Math.nextDown(hi) >= v && Math.nextDown(hi) != hi), "up(" + v + ") = " + hi);
            if ((double) (float) v == v) {
                assertEquals((float) v, lo);
                assertEquals((float) v, hi);
            }
        }
    }
}
