package raytracer.accel;

import java.util.ArrayList;
import java.util.List;
import raytracer.geometry.Aabb;
import raytracer.geometry.Composite;
import raytracer.geometry.Hit;
import raytracer.geometry.Intersector;
import raytracer.geometry.LeafHit;
import raytracer.geometry.Ray;
import raytracer.geometry.Shape;
import raytracer.geometry.ShapeList;
import raytracer.geometry.SurfacePoint;
import raytracer.geometry.TriangleMesh;
import raytracer.geometry.Watertight;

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
 * ({@code 0} for an interior node). Entries are (shape, primitive) pairs in leaf order; for a
 * mesh triangle the entry also has a copy of its nine vertex coordinates, so that a leaf reads
 * its triangles in sequence (72 bytes a triangle: see docs/performance.md for what it buys).
 *
 * <h2>Build</h2>
 * Three passes over the entries, each shared by both cores: their boxes (rounded outward to
 * float) into build records; the tree over the records ({@link BvhBuilder}: top-down, with the
 * surface area heuristic evaluated over {@value BvhBuilder#BINS} bins of the centroids along the
 * axis where they spread most, Wald 2007; nodes of more than {@value BvhBuilder#SAMPLE_ABOVE}
 * entries choose their split on an even sample of them; a node becomes a leaf when no split is
 * cheaper than testing its entries, up to {@value BvhBuilder#MAX_LEAF} of them; subtrees of
 * {@value BvhBuilder#PARALLEL_MIN} entries or more are fork-join tasks, and the root is
 * partitioned by two threads); then the entries in leaf order, with the triangles' vertices. The
 * tree depends only on the entries, not on the threads: the sequential build gives the same one.
 *
 * <h2>Traversal</h2>
 * At an interior node both children's boxes are tested and the nearer one (by entry distance) is
 * visited first, the other pushed on a small stack; a box is skipped when its entry lies beyond
 * the nearest hit so far. Shadow rays ({@link #occluded}) stop at the first hit. The box test
 * follows pbrt (section 6.8.2): the far slab distance is enlarged by {@code 1 + 2 gamma(3)} so that
 * rounding never makes a ray miss a box it enters.
 *
 * <h2>Same answer as the plain list</h2>
 * Every primitive test is the shape's own {@link Shape#intersect} with the arguments that
 * {@link raytracer.geometry.ShapeList} would give it, or, for a mesh triangle, the
 * {@link Watertight#intersect} that the mesh's own method calls, on the same coordinates: so
 * distances agree bit for bit. Where two
 * primitives are hit at exactly the same distance, the list keeps the first in (shape, primitive)
 * order; so does this hierarchy, by comparing those indices on ties. Hence {@link #closestHit}
 * returns exactly what the plain list returns.
 *
 * <h2>Two levels: the hierarchy as a shape</h2>
 * A hierarchy is also a {@link Composite} shape: the group of its shapes, one primitive, whose
 * leaves are its shapes' leaves in order (a shape that is not itself a composite is one leaf; a
 * mesh is one leaf whose primitives are its triangles). A group built once (a {@code define} of
 * the scene language) is placed any number of times by {@link raytracer.geometry.Transformed}
 * instances, which map the ray into the group's frame; the scene's own hierarchy then holds the
 * instances as single entries, and a ray that enters an instance's box descends into the shared
 * hierarchy of its group. The instances share the group's nodes, entries and the mesh's
 * triangles: each costs its transform and one entry above. A composite entry (an instance, a CSG
 * solid) is tested through {@link Composite#intersect(Ray, double, LeafHit)}, which names the
 * leaf and primitive hit, so that the surface is found without intersecting again. Each hierarchy
 * keeps its own traversal stack per thread, so that the traversal of a group can run inside the
 * traversal of the scene.
 */
public final class Bvh implements Intersector, Composite {

    private static final double GAMMA3 = 3 * 0x1p-53 / (1 - 3 * 0x1p-53);
    private static final double FAR_SCALE = 1 + 2 * GAMMA3;

    private final Shape[] shapes;
    /** Unbounded shapes, by index into {@link #shapes}. */
    private final int[] unbounded;
    /**
     * {@value #NODE} floats per node: min x, y, z, max x, y, z, then two ints stored as float bits:
     * the first child (interior) or first entry (leaf), and the entry count (0 for interior).
     */
    private final float[] nodes;
    private final int nodeCount;
    private final int[] entryShape;
    private final int[] entryPrimitive;
    /**
     * For each entry that is a mesh triangle, its nine vertex coordinates, in leaf order: the leaf
     * loop reads them in sequence instead of chasing the mesh's indices to scattered vertices,
     * which is what a ray's time goes to in a mesh of a million triangles. The values are those
     * the mesh itself passes to {@link Watertight#intersect}, so hits are the same bit for bit.
     */
    private final double[] entryVertices;
    /** Meshes by shape index (null for other shapes), for a direct call in the leaf loop. */
    private final TriangleMesh[] meshes;
    /** Composites by shape index (null for other shapes): their hits name a leaf. */
    private final Composite[] composites;
    /** The first leaf of each shape, in this hierarchy's numbering of its leaves (see the class comment). */
    private final int[] leafOffset;
    private final int leafCount;
    /** The bounds of all the shapes, in doubles; unbounded when one is. */
    private final Aabb totalBounds;
    /** The traversal stack of each thread, one per hierarchy so that a group's traversal can nest in the scene's. */
    private final ThreadLocal<Stack> stacks = ThreadLocal.withInitial(Stack::new);
    private final int depth;
    private final long buildNanos;

    /**
     * Largest number of bounded primitives for which the plain list is used: below it, testing
     * every primitive costs less than traversing a hierarchy (measured, see docs/performance.md).
     */
    public static final int LIST_MAX_PRIMITIVES = 8;

    /**
     * The plain {@link ShapeList} when the scene has at most {@link #LIST_MAX_PRIMITIVES} bounded
     * primitives, a hierarchy otherwise. Both give the same hits.
     */
    public static Intersector orPlainList(List<? extends Shape> shapes) {
        long bounded = 0;
        for (Shape s : shapes) {
            if (s instanceof TriangleMesh || s.bounds(0).isBounded() || s.primitiveCount() > 1) {
                bounded += s.primitiveCount();
            }
        }
        return bounded <= LIST_MAX_PRIMITIVES ? new ShapeList(shapes) : build(shapes);
    }

    /** Builds the hierarchy over {@code shapes} (indices of hits are positions in this list). */
    public static Bvh build(List<? extends Shape> shapes) {
        return new Bvh(shapes, BvhBuilder.PARALLEL_MIN, BvhBuilder.PARALLEL_SPLIT_MIN);
    }

    /**
     * The hierarchy built with other thresholds of the parallel build (for tests): subtrees of at
     * least {@code parallelMin} entries are forked, a root of more than {@code parallelSplitMin}
     * (binned on a sample) is partitioned by two threads; {@code Integer.MAX_VALUE} for
     * both builds the tree on the calling thread alone.
     */
    static Bvh build(List<? extends Shape> shapes, int parallelMin, int parallelSplitMin) {
        return new Bvh(shapes, parallelMin, parallelSplitMin);
    }

    private Bvh(List<? extends Shape> list, int parallelMin, int parallelSplitMin) {
        long t0 = System.nanoTime();
        this.shapes = list.toArray(new Shape[0]);
        this.meshes = new TriangleMesh[shapes.length];
        this.composites = new Composite[shapes.length];
        this.leafOffset = new int[shapes.length];
        int leaves = 0;
        Aabb all = null;
        for (int s = 0; s < shapes.length; s++) {
            leafOffset[s] = leaves;
            if (shapes[s] instanceof Composite c) {
                composites[s] = c;
                leaves = Math.addExact(leaves, c.leafCount());
            } else {
                leaves = Math.addExact(leaves, 1);
            }
            for (int p = 0; p < shapes[s].primitiveCount() && (all == null || all.isBounded()); p++) {
                Aabb b = shapes[s] instanceof TriangleMesh m ? meshBounds(m) : shapes[s].bounds(p);
                all = all == null ? b : all.union(b);
                if (shapes[s] instanceof TriangleMesh) {
                    break;
                }
            }
        }
        this.leafCount = Math.max(leaves, 1);
        this.totalBounds = all == null ? new Aabb(raytracer.math.Vec3.ZERO, raytracer.math.Vec3.ZERO) : all;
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

        // Entries: for the build one record of STRIDE floats each: the box rounded outward to
        // float, then the shape and the primitive (as float bits), which the build moves with it.
        int n = total;
        float[] rec = new float[STRIDE * n];
        boolean[] isUnbounded = new boolean[shapes.length];
        for (int s : unbounded) {
            isUnbounded[s] = true;
        }
        fillEntries(firstEntry, isUnbounded, rec);

        BvhBuilder b = new BvhBuilder(rec, n, parallelMin, parallelSplitMin);
        this.nodeCount = b.run();
        this.nodes = java.util.Arrays.copyOf(b.node, NODE * nodeCount);
        this.entryShape = new int[n];
        this.entryPrimitive = new int[n];
        this.entryVertices = new double[9 * n];
        int chunks = (n + FILL_CHUNK - 1) / FILL_CHUNK;
        java.util.stream.IntStream range = java.util.stream.IntStream.range(0, chunks);
        (chunks > 1 ? range.parallel() : range).forEach(c -> {
            for (int i = c * FILL_CHUNK; i < Math.min(n, (c + 1) * FILL_CHUNK); i++) {
                orderEntry(i, rec);
            }
        });
        this.depth = b.depth();
        this.buildNanos = System.nanoTime() - t0;
    }

    private static Aabb meshBounds(TriangleMesh m) {
        double[] b = m.vertexBounds();
        return new Aabb(new raytracer.math.Vec3(b[0], b[1], b[2]), new raytracer.math.Vec3(b[3], b[4], b[5]));
    }

    /** Puts the entry of build record {@code i} at leaf position {@code i}. */
    private void orderEntry(int i, float[] rec) {
        int s = Float.floatToRawIntBits(rec[STRIDE * i + 6]), p = Float.floatToRawIntBits(rec[STRIDE * i + 7]);
        entryShape[i] = s;
        entryPrimitive[i] = p;
        if (meshes[s] != null) {
            meshes[s].vertices(p, entryVertices, 9 * i);
        }
    }

    /** Floats per build record: min x, y, z, max x, y, z, shape and primitive (as float bits). */
    private static final int STRIDE = BvhBuilder.STRIDE;
    /** Floats per node. */
    private static final int NODE = BvhBuilder.NODE;

    private void fillEntries(int[] firstEntry, boolean[] isUnbounded, float[] rec) {
        // Chunks of entries, filled in parallel; the work of one entry is a method of its own so
        // that it is compiled after a few hundred calls rather than interpreted for a whole chunk.
        List<int[]> chunks = new ArrayList<>();
        for (int s = 0; s < shapes.length; s++) {
            if (isUnbounded[s]) {
                continue;
            }
            int from = firstEntry[s], prims = firstEntry[s + 1] - from;
            for (int p0 = 0; p0 < prims; p0 += FILL_CHUNK) {
                chunks.add(new int[] {s, from, p0, Math.min(prims, p0 + FILL_CHUNK)});
            }
        }
        (chunks.size() > 1 ? chunks.parallelStream() : chunks.stream()).forEach(c -> {
            double[] bb = new double[6];
            for (int p = c[2]; p < c[3]; p++) {
                fillEntry(c[0], c[1] + p, p, rec, bb);
            }
        });
    }

    private static final int FILL_CHUNK = 8192;

    private void fillEntry(int shapeIndex, int e, int p, float[] rec, double[] bb) {
        TriangleMesh mesh = meshes[shapeIndex];
        if (mesh != null) {
            mesh.bounds(p, bb, 0);
        } else {
            Aabb a = shapes[shapeIndex].bounds(p);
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
        int o = STRIDE * e;
        for (int d = 0; d < 3; d++) {
            rec[o + d] = down(bb[d]);
            rec[o + 3 + d] = up(bb[3 + d]);
        }
        rec[o + 6] = Float.intBitsToFloat(shapeIndex);
        rec[o + 7] = Float.intBitsToFloat(p);
    }

    /** The largest float not above {@code v}. */
    static float down(double v) {
        float f = (float) v;
        // When the conversion rounded up, the next float down: one step of the bits toward -inf
        // (f is then neither NaN nor -inf, and not +0: a negative v rounds to -0 at most). No
        // branch: the rounding goes either way as often, which a branch would mispredict.
        int b = Float.floatToRawIntBits(f);
        return Float.intBitsToFloat(b - (f > v ? (b >> 31) | 1 : 0));
    }

    /** The smallest float not below {@code v}. */
    static float up(double v) {
        float f = (float) v;
        // The mirror image: f is not NaN, +inf or -0 when it lies below v.
        int b = Float.floatToRawIntBits(f);
        return Float.intBitsToFloat(b + (f < v ? (b >> 31) | 1 : 0));
    }

    // ---------------------------------------------------------------- traversal

    /**
     * Entry distance of the ray into the box of {@code node}, or {@code +inf} when it misses the
     * box or enters it only beyond {@code tMax}. {@code px, py, pz} tell where the direction
     * component is positive or +0 (the near slab is then the box's minimum, else its maximum).
     */
    private double enter(int node, double ox, double oy, double oz, double ix, double iy, double iz,
                         boolean px, boolean py, boolean pz, double tMax) {
        int o = NODE * node;
        float[] bx = nodes;
        // Six loads at fixed offsets (one bounds check), then a select per axis.
        double x0 = bx[o], y0 = bx[o + 1], z0 = bx[o + 2], x1 = bx[o + 3], y1 = bx[o + 4], z1 = bx[o + 5];
        double nx = ((px ? x0 : x1) - ox) * ix, fx = ((px ? x1 : x0) - ox) * ix * FAR_SCALE;
        double ny = ((py ? y0 : y1) - oy) * iy, fy = ((py ? y1 : y0) - oy) * iy * FAR_SCALE;
        double nz = ((pz ? z0 : z1) - oz) * iz, fz = ((pz ? z1 : z0) - oz) * iz * FAR_SCALE;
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

    /** The mesh triangle of entry {@code i}, tested on the hierarchy's copy of its vertices. */
    private double triangle(Ray ray, double tMax, int i) {
        return Watertight.intersect(ray, tMax, entryVertices, 9 * i);
    }

    /**
     * A traversal stack per thread: nodes to visit and the distances at which the ray enters them;
     * the scratch record that composite entries fill; and the result of {@link #closest}.
     */
    private static final class Stack {
        int[] node = new int[64];
        double[] entry = new double[64];
        final LeafHit where = new LeafHit();
        int shape, primitive, leaf;

        Stack ensure(int depth) {
            if (node.length < depth + 1) {
                node = new int[depth + 1];
                entry = new double[depth + 1];
            }
            return this;
        }
    }

    @Override
    public Hit closestHit(Ray ray, double tMax) {
        Stack st = stacks.get().ensure(depth);
        double t = closest(ray, tMax, st);
        return st.shape < 0 ? null : new Hit(t, st.shape, st.primitive, st.leaf);
    }

    /**
     * The nearest hit: its distance returned, and in {@code st.shape}, {@code st.primitive},
     * {@code st.leaf} the shape, the primitive (of the shape; of the leaf for a composite) and the
     * composite's leaf (0 for other shapes); {@code st.shape} is -1 when nothing is hit.
     */
    private double closest(Ray ray, double tMax, Stack st) {
        // best: nearest distance so far; lim: the bound handed to tests, one ulp beyond best once
        // a hit is known, so that a tie at exactly best is still seen (and settled by index).
        double best = tMax, lim = tMax;
        int bestShape = -1, bestPrim = -1, bestLeaf = 0;
        LeafHit where = st.where;
        for (int s : unbounded) {
            Composite c = composites[s];
            double t = c == null ? shapes[s].intersect(ray, lim, 0) : c.intersect(ray, lim, where);
            if (t < best || (t == best && bestShape >= 0 && s < bestShape)) {
                best = t;
                lim = Math.nextUp(t);
                bestShape = s;
                bestPrim = c == null ? 0 : where.primitive;
                bestLeaf = c == null ? 0 : where.leaf;
            }
        }
        if (nodeCount == 0) {
            st.shape = bestShape;
            st.primitive = bestPrim;
            st.leaf = bestLeaf;
            return best;
        }
        double ox = ray.ox, oy = ray.oy, oz = ray.oz, ix = ray.invDx, iy = ray.invDy, iz = ray.invDz;
        boolean px = ix >= 0, py = iy >= 0, pz = iz >= 0;
        int[] stack = st.node;
        double[] entry = st.entry;
        float[] nd = nodes;
        // The root goes on the stack like any other node, so that a ray missing the whole tree
        // takes the same path as one whose last pushed node lies beyond its hit: one branch,
        // which the JIT sees taken both ways from the first rays on.
        stack[0] = 0;
        entry[0] = enter(0, ox, oy, oz, ix, iy, iz, px, py, pz, lim);
        int sp = 1;
        while (sp > 0) {
            // Pop the next node that the ray still enters before the nearest hit.
            int node = stack[--sp];
            if (!(entry[sp] < lim)) {
                continue;
            }
            while (true) {
                int c = Float.floatToRawIntBits(nd[NODE * node + 7]);
                int l = Float.floatToRawIntBits(nd[NODE * node + 6]);
                if (c > 0) {
                    for (int i = l; i < l + c; i++) {
                        int s = entryShape[i], p = entryPrimitive[i];
                        Composite k = null;
                        double t = meshes[s] != null ? triangle(ray, lim, i)
                                : (k = composites[s]) == null ? shapes[s].intersect(ray, lim, p)
                                : k.intersect(ray, lim, where);
                        // A composite is one entry, so a tie within one shape compares primitives of a mesh only.
                        if (t < best || (t == best && bestShape >= 0 && (s < bestShape || (s == bestShape && p < bestPrim)))) {
                            best = t;
                            lim = Math.nextUp(t);
                            bestShape = s;
                            bestPrim = k == null ? p : where.primitive;
                            bestLeaf = k == null ? 0 : where.leaf;
                        }
                    }
                    break;
                }
                double tl = enter(l, ox, oy, oz, ix, iy, iz, px, py, pz, lim);
                double tr = enter(l + 1, ox, oy, oz, ix, iy, iz, px, py, pz, lim);
                if (tl != Double.POSITIVE_INFINITY) {
                    if (tr != Double.POSITIVE_INFINITY) {
                        // Both: the nearer now, the farther later (unless a hit comes before it).
                        if (tl <= tr) {
                            stack[sp] = l + 1;
                            entry[sp++] = tr;
                            node = l;
                        } else {
                            stack[sp] = l;
                            entry[sp++] = tl;
                            node = l + 1;
                        }
                    } else {
                        node = l;
                    }
                } else if (tr != Double.POSITIVE_INFINITY) {
                    node = l + 1;
                } else {
                    break;
                }
            }
        }
        st.shape = bestShape;
        st.primitive = bestPrim;
        st.leaf = bestLeaf;
        return best;
    }

    @Override
    public boolean occluded(Ray ray, double tMax) {
        for (int s : unbounded) {
            if (composites[s] != null ? composites[s].occluded(ray, tMax) : shapes[s].intersect(ray, tMax, 0) < tMax) {
                return true;
            }
        }
        if (nodeCount == 0) {
            return false;
        }
        double ox = ray.ox, oy = ray.oy, oz = ray.oz, ix = ray.invDx, iy = ray.invDy, iz = ray.invDz;
        boolean px = ix >= 0, py = iy >= 0, pz = iz >= 0;
        int[] stack = stacks.get().ensure(depth).node;
        float[] nd = nodes;
        // As in closestHit, the root is the first node popped; nodes are pushed only when entered.
        if (enter(0, ox, oy, oz, ix, iy, iz, px, py, pz, tMax) == Double.POSITIVE_INFINITY) {
            return false;
        }
        stack[0] = 0;
        int sp = 1;
        while (sp > 0) {
            int node = stack[--sp];
            while (true) {
                int c = Float.floatToRawIntBits(nd[NODE * node + 7]);
                int l = Float.floatToRawIntBits(nd[NODE * node + 6]);
                if (c > 0) {
                    for (int i = l; i < l + c; i++) {
                        int s = entryShape[i];
                        Composite k = null;
                        if (meshes[s] != null ? triangle(ray, tMax, i) < tMax
                                : (k = composites[s]) == null ? shapes[s].intersect(ray, tMax, entryPrimitive[i]) < tMax
                                : k.occluded(ray, tMax)) {
                            return true;
                        }
                    }
                    break;
                }
                boolean hl = enter(l, ox, oy, oz, ix, iy, iz, px, py, pz, tMax) != Double.POSITIVE_INFINITY;
                boolean hr = enter(l + 1, ox, oy, oz, ix, iy, iz, px, py, pz, tMax) != Double.POSITIVE_INFINITY;
                if (hl) {
                    if (hr) {
                        stack[sp++] = l + 1;
                    }
                    node = l;
                } else if (hr) {
                    node = l + 1;
                } else {
                    break;
                }
            }
        }
        return false;
    }

    // ---------------------------------------------------------------- figures

    /** Number of node slots used, interior nodes and leaves (and the few left unused at the ends of blocks). */
    public int nodeCount() {
        return nodeCount;
    }

    /** The node array (for tests, which must not change it): see {@link #nodes}. */
    float[] nodeArray() {
        return nodes;
    }

    /** The shape of the entry at each leaf position (for tests, which must not change it). */
    int[] entryShapes() {
        return entryShape;
    }

    /** The primitive of the entry at each leaf position (for tests, which must not change it). */
    int[] entryPrimitives() {
        return entryPrimitive;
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
        return 4L * nodes.length + 4L * entryShape.length
                + 4L * entryPrimitive.length + 8L * entryVertices.length;
    }

    // ---------------------------------------------------------------- the hierarchy as a shape

    @Override
    public int leafCount() {
        return leafCount;
    }

    @Override
    public double intersect(Ray ray, double tMax, LeafHit where) {
        Stack st = stacks.get().ensure(depth);
        double t = closest(ray, tMax, st);
        if (st.shape >= 0) {
            where.set(leafOffset[st.shape] + st.leaf, st.primitive);
        }
        return st.shape < 0 ? Double.POSITIVE_INFINITY : t;
    }

    @Override
    public double intersect(Ray ray, double tMax, int primitive) {
        Stack st = stacks.get().ensure(depth);
        double t = closest(ray, tMax, st);
        return st.shape < 0 ? Double.POSITIVE_INFINITY : t;
    }

    @Override
    public SurfacePoint surfaceAt(Ray ray, double t, int leaf, int primitive) {
        int s = shapeOfLeaf(leaf);
        Composite c = composites[s];
        return c != null ? c.surfaceAt(ray, t, leaf - leafOffset[s], primitive) : shapes[s].surfaceAt(ray, t, primitive);
    }

    /** The shape whose leaves include {@code leaf}. */
    private int shapeOfLeaf(int leaf) {
        if (leaf < 0 || leaf >= leafCount || shapes.length == 0) {
            throw new IllegalArgumentException("no leaf " + leaf + " in " + this);
        }
        int i = java.util.Arrays.binarySearch(leafOffset, leaf);
        return i < 0 ? -i - 2 : i;
    }

    /** The bounds of all its shapes. */
    @Override
    public Aabb bounds(int primitive) {
        return totalBounds;
    }

    /** The shapes, in order (hits name them by their position in this list). */
    public List<Shape> shapes() {
        return List.of(shapes);
    }

    @Override
    public String toString() {
        return "Bvh[" + entryCount() + " entries, " + nodeCount + " nodes, depth " + depth
                + ", " + unbounded.length + " unbounded]";
    }
}
