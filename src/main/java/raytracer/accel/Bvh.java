package raytracer.accel;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ForkJoinPool;
import java.util.concurrent.RecursiveAction;
import java.util.concurrent.atomic.AtomicInteger;
import raytracer.geometry.Aabb;
import raytracer.geometry.Hit;
import raytracer.geometry.Intersector;
import raytracer.geometry.Ray;
import raytracer.geometry.Shape;
import raytracer.geometry.TriangleMesh;

/**
 * A bounding volume hierarchy over the primitives of a scene's shapes: every bounded primitive
 * (each triangle of a mesh individually) is a leaf entry; unbounded shapes (infinite planes) are
 * kept beside it in a short list that every ray tests. Immutable once built; safe to share
 * between threads.
 *
 * <h2>Layout</h2>
 * The tree is flattened into arrays. The two children of an interior node are stored side by side
 * ({@code c} and {@code c + 1}), so that a node names its children with one index and the build
 * can hand out pairs of slots from several threads at once. Per node: its box as six floats
 * (rounded outward from the doubles of the geometry, so a float box always contains the exact
 * one) and two ints: the first child (interior) or first entry (leaf), and the entry count
 * ({@code 0} for an interior node). Entries are (shape, primitive) pairs in leaf order.
 *
 * <h2>Build</h2>
 * Top-down, with the surface area heuristic evaluated over {@value #BINS} bins of the centroids
 * along the axis where they spread most (Wald 2007). A node becomes a leaf when no split is
 * cheaper than testing its entries, up to {@value #MAX_LEAF} of them. Subtrees above a few
 * thousand entries are built in parallel on the common fork-join pool.
 *
 * <h2>Traversal</h2>
 * At an interior node both children's boxes are tested and the nearer one (by entry distance) is
 * visited first, the other pushed on a small stack; a box is skipped when its entry lies beyond
 * the nearest hit so far. Shadow rays ({@link #occluded}) stop at the first hit. The box test
 * follows pbrt (section 6.8.2): the far slab distance is enlarged by {@code 1 + 2 gamma(3)} so that
 * rounding never makes a ray miss a box it enters.
 *
 * <h2>Same answer as the plain list</h2>
 * Every primitive test is the shape's own {@link Shape#intersect}, with the same arguments as
 * {@link raytracer.geometry.ShapeList} would give it, so distances agree bit for bit. Where two
 * primitives are hit at exactly the same distance, the list keeps the first in (shape, primitive)
 * order; so does this hierarchy, by comparing those indices on ties. Hence {@link #closestHit}
 * returns exactly what the plain list returns.
 */
public final class Bvh implements Intersector {

    static final int BINS = 16;
    static final int MAX_LEAF = 8;
    /** Cost of visiting a node, relative to one primitive test (pbrt's 1/8 with two box tests). */
    private static final double TRAVERSAL_COST = 0.25;
    /** Subtrees larger than this are built as separate fork-join tasks. */
    private static final int PARALLEL_MIN = 4096;
    private static final double GAMMA3 = 3 * 0x1p-53 / (1 - 3 * 0x1p-53);
    private static final double FAR_SCALE = 1 + 2 * GAMMA3;

    private final Shape[] shapes;
    /** Unbounded shapes, by index into {@link #shapes}. */
    private final int[] unbounded;
    private final float[] box;
    private final int[] link;
    private final int[] count;
    private final int nodeCount;
    private final int[] entryShape;
    private final int[] entryPrimitive;
    /** Meshes by shape index (null for other shapes), for a direct call in the leaf loop. */
    private final TriangleMesh[] meshes;
    private final int depth;
    private final long buildNanos;

    /** Builds the hierarchy over {@code shapes} (indices of hits are positions in this list). */
    public static Bvh build(List<? extends Shape> shapes) {
        return new Bvh(shapes);
    }

    private Bvh(List<? extends Shape> list) {
        long t0 = System.nanoTime();
        this.shapes = list.toArray(new Shape[0]);
        this.meshes = new TriangleMesh[shapes.length];
        List<Integer> unb = new ArrayList<>();
        int total = 0;
        int[] firstEntry = new int[shapes.length + 1];
        for (int s = 0; s < shapes.length; s++) {
            Shape shape = shapes[s];
            firstEntry[s] = total;
            if (shape instanceof TriangleMesh m) {
                meshes[s] = m;
                total = Math.addExact(total, m.triangleCount());
            } else if (!shape.bounds(0).isBounded() && shape.primitiveCount() == 1) {
                unb.add(s);
            } else {
                total = Math.addExact(total, shape.primitiveCount());
            }
        }
        firstEntry[shapes.length] = total;
        this.unbounded = unb.stream().mapToInt(Integer::intValue).toArray();

        // Entries: boxes rounded outward to float, and centroids.
        int n = total;
        int[] eShape = new int[n], ePrim = new int[n];
        float[] lo = new float[3 * n], hi = new float[3 * n], cen = new float[3 * n];
        boolean[] isUnbounded = new boolean[shapes.length];
        for (int s : unbounded) {
            isUnbounded[s] = true;
        }
        fillEntries(firstEntry, isUnbounded, eShape, ePrim, lo, hi, cen);

        Builder b = new Builder(lo, hi, cen, n);
        if (n > 0) {
            b.run();
        }
        this.nodeCount = n > 0 ? b.nodes.get() : 0;
        this.box = java.util.Arrays.copyOf(b.box, 6 * nodeCount);
        this.link = java.util.Arrays.copyOf(b.link, nodeCount);
        this.count = java.util.Arrays.copyOf(b.count, nodeCount);
        this.entryShape = new int[n];
        this.entryPrimitive = new int[n];
        int[] order = b.order;
        for (int i = 0; i < n; i++) {
            entryShape[i] = eShape[order[i]];
            entryPrimitive[i] = ePrim[order[i]];
        }
        this.depth = b.maxDepth.get();
        this.buildNanos = System.nanoTime() - t0;
    }

    private void fillEntries(int[] firstEntry, boolean[] isUnbounded, int[] eShape, int[] ePrim,
                             float[] lo, float[] hi, float[] cen) {
        List<Runnable> work = new ArrayList<>();
        for (int s = 0; s < shapes.length; s++) {
            if (isUnbounded[s]) {
                continue;
            }
            int shapeIndex = s;
            int from = firstEntry[s], prims = firstEntry[s + 1] - from;
            int chunk = 1 << 16;
            for (int p0 = 0; p0 < prims; p0 += chunk) {
                int start = p0, end = Math.min(prims, p0 + chunk);
                work.add(() -> {
                    double[] bb = new double[6];
                    Shape shape = shapes[shapeIndex];
                    TriangleMesh mesh = meshes[shapeIndex];
                    for (int p = start; p < end; p++) {
                        int e = from + p;
                        eShape[e] = shapeIndex;
                        ePrim[e] = p;
                        if (mesh != null) {
                            mesh.bounds(p, bb, 0);
                        } else {
                            Aabb a = shape.bounds(p);
                            if (!a.isBounded()) {
                                throw new IllegalArgumentException("shape " + shapeIndex + " mixes bounded and unbounded primitives");
                            }
                            bb[0] = a.min().x();
                            bb[1] = a.min().y();
                            bb[2] = a.min().z();
                            bb[3] = a.max().x();
                            bb[4] = a.max().y();
                            bb[5] = a.max().z();
                        }
                        for (int d = 0; d < 3; d++) {
                            float l = down(bb[d]), h = up(bb[3 + d]);
                            lo[3 * e + d] = l;
                            hi[3 * e + d] = h;
                            cen[3 * e + d] = 0.5f * l + 0.5f * h;
                        }
                    }
                });
            }
        }
        if (work.size() == 1) {
            work.get(0).run();
        } else {
            work.parallelStream().forEach(Runnable::run);
        }
    }

    /** The largest float not above {@code v}. */
    static float down(double v) {
        float f = (float) v;
        return f > v ? Math.nextDown(f) : f;
    }

    /** The smallest float not below {@code v}. */
    static float up(double v) {
        float f = (float) v;
        return f < v ? Math.nextUp(f) : f;
    }

    // ---------------------------------------------------------------- build

    /** The top-down binned SAH build, writing into shared arrays from several tasks. */
    private static final class Builder {
        final float[] lo, hi, cen;
        final int[] order;
        final float[] box;
        final int[] link, count;
        final AtomicInteger nodes = new AtomicInteger(1);
        final AtomicInteger maxDepth = new AtomicInteger();
        final int n;

        Builder(float[] lo, float[] hi, float[] cen, int n) {
            this.lo = lo;
            this.hi = hi;
            this.cen = cen;
            this.n = n;
            this.order = new int[n];
            for (int i = 0; i < n; i++) {
                order[i] = i;
            }
            int capacity = Math.max(1, 2 * n - 1);
            this.box = new float[6 * capacity];
            this.link = new int[capacity];
            this.count = new int[capacity];
        }

        void run() {
            // Root bounds and centroid bounds.
            float[] b = new float[12];
            initBounds(b);
            for (int i = 0; i < n; i++) {
                grow(b, i);
            }
            System.arraycopy(b, 0, box, 0, 6);
            Task root = new Task(this, 0, 0, n, b, 1);
            if (n >= PARALLEL_MIN) {
                ForkJoinPool.commonPool().invoke(root);
            } else {
                root.compute();
            }
        }

        static void initBounds(float[] b) {
            for (int d = 0; d < 3; d++) {
                b[d] = Float.POSITIVE_INFINITY;
                b[3 + d] = Float.NEGATIVE_INFINITY;
                b[6 + d] = Float.POSITIVE_INFINITY;
                b[9 + d] = Float.NEGATIVE_INFINITY;
            }
        }

        /** Grows box {@code b[0..5]} and centroid box {@code b[6..11]} by entry {@code e}. */
        void grow(float[] b, int e) {
            int k = 3 * e;
            for (int d = 0; d < 3; d++) {
                b[d] = Math.min(b[d], lo[k + d]);
                b[3 + d] = Math.max(b[3 + d], hi[k + d]);
                b[6 + d] = Math.min(b[6 + d], cen[k + d]);
                b[9 + d] = Math.max(b[9 + d], cen[k + d]);
            }
        }

        void leaf(int node, int start, int end, int depth) {
            link[node] = start;
            count[node] = end - start;
            maxDepth.accumulateAndGet(depth, Math::max);
        }

        /**
         * Builds the subtree of {@code node} over {@code order[start, end)}, whose box and centroid
         * box are {@code bounds}; may fork the right child.
         */
        void build(int node, int start, int end, float[] bounds, int depth, List<Task> forked) {
            while (true) {
                int size = end - start;
                if (size <= 1) {
                    leaf(node, start, end, depth);
                    return;
                }
                int axis = 0;
                float ext = bounds[9] - bounds[6];
                for (int d = 1; d < 3; d++) {
                    float e = bounds[9 + d] - bounds[6 + d];
                    if (e > ext) {
                        ext = e;
                        axis = d;
                    }
                }
                int mid;
                float[] left = new float[12], right = new float[12];
                if (!(ext > 0)) {
                    // Every centroid in one point: no plane separates them.
                    if (size <= MAX_LEAF) {
                        leaf(node, start, end, depth);
                        return;
                    }
                    mid = start + size / 2;
                    initBounds(left);
                    initBounds(right);
                    for (int i = start; i < mid; i++) {
                        grow(left, order[i]);
                    }
                    for (int i = mid; i < end; i++) {
                        grow(right, order[i]);
                    }
                } else {
                    mid = split(start, end, bounds, axis, ext, left, right);
                    if (mid < 0) {
                        leaf(node, start, end, depth);
                        return;
                    }
                }
                int c = nodes.getAndAdd(2);
                link[node] = c;
                count[node] = 0;
                System.arraycopy(left, 0, box, 6 * c, 6);
                System.arraycopy(right, 0, box, 6 * (c + 1), 6);
                if (end - mid >= PARALLEL_MIN && forked != null) {
                    Task t = new Task(this, c + 1, mid, end, right, depth + 1);
                    t.fork();
                    forked.add(t);
                } else {
                    build(c + 1, mid, end, right, depth + 1, forked);
                }
                node = c;
                end = mid;
                bounds = left;
                depth++;
            }
        }

        /**
         * Bins the centroids of {@code order[start, end)} along {@code axis}, picks the cheapest
         * split by the SAH, partitions the range around it and returns its middle, with the bounds
         * of both sides in {@code left} and {@code right}; or returns -1 when a leaf is cheaper.
         */
        int split(int start, int end, float[] bounds, int axis, float ext, float[] left, float[] right) {
            int size = end - start;
            float cmin = bounds[6 + axis];
            float scale = BINS * (1 - 0x1p-20f) / ext;
            int[] binCount = new int[BINS];
            float[] bin = new float[12 * BINS];
            for (int i = 0; i < BINS; i++) {
                for (int d = 0; d < 3; d++) {
                    bin[12 * i + d] = Float.POSITIVE_INFINITY;
                    bin[12 * i + 3 + d] = Float.NEGATIVE_INFINITY;
                    bin[12 * i + 6 + d] = Float.POSITIVE_INFINITY;
                    bin[12 * i + 9 + d] = Float.NEGATIVE_INFINITY;
                }
            }
            for (int i = start; i < end; i++) {
                int e = order[i];
                int k = 3 * e;
                int j = binOf(cen[k + axis], cmin, scale);
                binCount[j]++;
                int o = 12 * j;
                for (int d = 0; d < 3; d++) {
                    bin[o + d] = Math.min(bin[o + d], lo[k + d]);
                    bin[o + 3 + d] = Math.max(bin[o + 3 + d], hi[k + d]);
                    bin[o + 6 + d] = Math.min(bin[o + 6 + d], cen[k + d]);
                    bin[o + 9 + d] = Math.max(bin[o + 9 + d], cen[k + d]);
                }
            }
            // Sweep from the right: area and count of bins j..BINS-1.
            double[] rightCost = new double[BINS];
            float[] acc = new float[12];
            initBounds(acc);
            int cnt = 0;
            for (int j = BINS - 1; j > 0; j--) {
                merge(acc, bin, 12 * j);
                cnt += binCount[j];
                rightCost[j] = cnt == 0 ? 0 : cnt * area(acc);
            }
            initBounds(acc);
            cnt = 0;
            double best = Double.POSITIVE_INFINITY;
            int bestSplit = -1;
            for (int j = 1; j < BINS; j++) {
                merge(acc, bin, 12 * (j - 1));
                cnt += binCount[j - 1];
                if (cnt == 0 || cnt == size) {
                    continue;
                }
                double cost = cnt * area(acc) + rightCost[j];
                if (cost < best) {
                    best = cost;
                    bestSplit = j;
                }
            }
            if (bestSplit < 0) {
                return -1;
            }
            double splitCost = TRAVERSAL_COST + best / area(bounds);
            if (size <= MAX_LEAF && splitCost >= size) {
                return -1;
            }
            initBounds(left);
            initBounds(right);
            for (int j = 0; j < BINS; j++) {
                merge(j < bestSplit ? left : right, bin, 12 * j);
            }
            // Partition order[start, end) by bin.
            int i = start, k = end - 1;
            while (true) {
                while (i <= k && binOf(cen[3 * order[i] + axis], cmin, scale) < bestSplit) {
                    i++;
                }
                while (i <= k && binOf(cen[3 * order[k] + axis], cmin, scale) >= bestSplit) {
                    k--;
                }
                if (i >= k) {
                    break;
                }
                int t = order[i];
                order[i] = order[k];
                order[k] = t;
                i++;
                k--;
            }
            return i;
        }

        private static int binOf(float c, float cmin, float scale) {
            int j = (int) ((c - cmin) * scale);
            return j < 0 ? 0 : j >= BINS ? BINS - 1 : j;
        }

        private static void merge(float[] acc, float[] bin, int o) {
            for (int d = 0; d < 3; d++) {
                acc[d] = Math.min(acc[d], bin[o + d]);
                acc[3 + d] = Math.max(acc[3 + d], bin[o + 3 + d]);
                acc[6 + d] = Math.min(acc[6 + d], bin[o + 6 + d]);
                acc[9 + d] = Math.max(acc[9 + d], bin[o + 9 + d]);
            }
        }

        private static double area(float[] b) {
            double x = (double) b[3] - b[0], y = (double) b[4] - b[1], z = (double) b[5] - b[2];
            return x * y + y * z + z * x;
        }
    }

    /** One subtree built as a fork-join task; it joins the subtrees it forks itself. */
    private static final class Task extends RecursiveAction {
        private final Builder b;
        private final int node, start, end, depth;
        private final float[] bounds;

        Task(Builder b, int node, int start, int end, float[] bounds, int depth) {
            this.b = b;
            this.node = node;
            this.start = start;
            this.end = end;
            this.bounds = bounds;
            this.depth = depth;
        }

        @Override
        protected void compute() {
            List<Task> forked = new ArrayList<>();
            b.build(node, start, end, bounds, depth, forked);
            for (Task t : forked) {
                t.join();
            }
        }
    }

    // ---------------------------------------------------------------- traversal

    /**
     * Entry distance of the ray into the box of {@code node}, or {@code +inf} when it misses the
     * box or enters it only beyond {@code tMax}. {@code sx, sy, sz} are 0 where the direction
     * component is positive (the near slab is the box's minimum), 3 where it is negative.
     */
    private double enter(int node, double ox, double oy, double oz, double ix, double iy, double iz,
                         int sx, int sy, int sz, double tMax) {
        int o = 6 * node;
        float[] bx = box;
        double nx = (bx[o + sx] - ox) * ix, fx = (bx[o + 3 - sx] - ox) * ix * FAR_SCALE;
        double ny = (bx[o + 1 + sy] - oy) * iy, fy = (bx[o + 4 - sy] - oy) * iy * FAR_SCALE;
        double nz = (bx[o + 2 + sz] - oz) * iz, fz = (bx[o + 5 - sz] - oz) * iz * FAR_SCALE;
        // A NaN (the ray lies in a slab's plane, parallel to it) fails every comparison and so
        // leaves that bound open: the box counts as entered, which is the conservative answer.
        double n = nx > 0 ? nx : 0;
        n = ny > n ? ny : n;
        n = nz > n ? nz : n;
        double f = fx < tMax ? fx : tMax;
        f = fy < f ? fy : f;
        f = fz < f ? fz : f;
        return n <= f ? n : Double.POSITIVE_INFINITY;
    }

    @Override
    public Hit closestHit(Ray ray, double tMax) {
        double best = tMax;
        int bestShape = -1, bestPrim = -1;
        for (int s : unbounded) {
            double lim = bestShape < 0 ? best : Math.nextUp(best);
            double t = shapes[s].intersect(ray, lim, 0);
            if (t < best || (t == best && bestShape >= 0 && s < bestShape)) {
                best = t;
                bestShape = s;
                bestPrim = 0;
            }
        }
        if (nodeCount == 0) {
            return bestShape < 0 ? null : new Hit(best, bestShape, bestPrim);
        }
        double ox = ray.ox, oy = ray.oy, oz = ray.oz, ix = ray.invDx, iy = ray.invDy, iz = ray.invDz;
        int sx = ix >= 0 ? 0 : 3, sy = iy >= 0 ? 0 : 3, sz = iz >= 0 ? 0 : 3;
        // With a hit found, ties at its distance must still be looked at: the bound is widened by one ulp.
        if (enter(0, ox, oy, oz, ix, iy, iz, sx, sy, sz, bestShape < 0 ? best : Math.nextUp(best)) == Double.POSITIVE_INFINITY) {
            return bestShape < 0 ? null : new Hit(best, bestShape, bestPrim);
        }
        int[] stack = new int[depth + 1];
        int sp = 0;
        int node = 0;
        while (true) {
            int c = count[node];
            if (c > 0) {
                int first = link[node];
                for (int i = first; i < first + c; i++) {
                    int s = entryShape[i], p = entryPrimitive[i];
                    double lim = bestShape < 0 ? best : Math.nextUp(best);
                    TriangleMesh m = meshes[s];
                    double t = m != null ? m.intersect(ray, lim, p) : shapes[s].intersect(ray, lim, p);
                    if (t < best || (t == best && bestShape >= 0 && (s < bestShape || (s == bestShape && p < bestPrim)))) {
                        best = t;
                        bestShape = s;
                        bestPrim = p;
                    }
                }
            } else {
                int l = link[node];
                double lim = bestShape < 0 ? best : Math.nextUp(best);
                double tl = enter(l, ox, oy, oz, ix, iy, iz, sx, sy, sz, lim);
                double tr = enter(l + 1, ox, oy, oz, ix, iy, iz, sx, sy, sz, lim);
                if (tl != Double.POSITIVE_INFINITY) {
                    if (tr != Double.POSITIVE_INFINITY) {
                        if (tl <= tr) {
                            stack[sp++] = l + 1;
                            node = l;
                        } else {
                            stack[sp++] = l;
                            node = l + 1;
                        }
                    } else {
                        node = l;
                    }
                    continue;
                } else if (tr != Double.POSITIVE_INFINITY) {
                    node = l + 1;
                    continue;
                }
            }
            if (sp == 0) {
                break;
            }
            node = stack[--sp];
        }
        return bestShape < 0 ? null : new Hit(best, bestShape, bestPrim);
    }

    @Override
    public boolean occluded(Ray ray, double tMax) {
        for (int s : unbounded) {
            if (shapes[s].intersect(ray, tMax, 0) < tMax) {
                return true;
            }
        }
        if (nodeCount == 0) {
            return false;
        }
        double ox = ray.ox, oy = ray.oy, oz = ray.oz, ix = ray.invDx, iy = ray.invDy, iz = ray.invDz;
        int sx = ix >= 0 ? 0 : 3, sy = iy >= 0 ? 0 : 3, sz = iz >= 0 ? 0 : 3;
        if (enter(0, ox, oy, oz, ix, iy, iz, sx, sy, sz, tMax) == Double.POSITIVE_INFINITY) {
            return false;
        }
        int[] stack = new int[depth + 1];
        int sp = 0;
        int node = 0;
        while (true) {
            int c = count[node];
            if (c > 0) {
                int first = link[node];
                for (int i = first; i < first + c; i++) {
                    int s = entryShape[i], p = entryPrimitive[i];
                    TriangleMesh m = meshes[s];
                    double t = m != null ? m.intersect(ray, tMax, p) : shapes[s].intersect(ray, tMax, p);
                    if (t < tMax) {
                        return true;
                    }
                }
            } else {
                int l = link[node];
                boolean hl = enter(l, ox, oy, oz, ix, iy, iz, sx, sy, sz, tMax) != Double.POSITIVE_INFINITY;
                boolean hr = enter(l + 1, ox, oy, oz, ix, iy, iz, sx, sy, sz, tMax) != Double.POSITIVE_INFINITY;
                if (hl) {
                    if (hr) {
                        stack[sp++] = l + 1;
                    }
                    node = l;
                    continue;
                } else if (hr) {
                    node = l + 1;
                    continue;
                }
            }
            if (sp == 0) {
                return false;
            }
            node = stack[--sp];
        }
    }

    // ---------------------------------------------------------------- figures

    /** Number of nodes, interior and leaves. */
    public int nodeCount() {
        return nodeCount;
    }

    /** Number of (shape, primitive) entries in the leaves. */
    public int entryCount() {
        return entryShape.length;
    }

    /** Length of the longest path from the root to a leaf, in nodes. */
    public int depth() {
        return depth;
    }

    /** Wall-clock time the build took, in nanoseconds. */
    public long buildNanos() {
        return buildNanos;
    }

    /** Bytes held by the hierarchy's arrays (nodes and entries; not the shapes). */
    public long memoryBytes() {
        return 4L * box.length + 4L * link.length + 4L * count.length + 4L * entryShape.length
                + 4L * entryPrimitive.length;
    }

    @Override
    public String toString() {
        return "Bvh[" + entryCount() + " entries, " + nodeCount + " nodes, depth " + depth
                + ", " + unbounded.length + " unbounded]";
    }
}
