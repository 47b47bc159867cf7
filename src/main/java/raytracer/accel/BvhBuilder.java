package raytracer.accel;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.RecursiveAction;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * The top-down binned SAH build of a {@link Bvh}'s tree over build records: per entry
 * {@value #STRIDE} floats, its box rounded outward to float (min x, y, z, max x, y, z) and two
 * more (the entry's shape and primitive, as float bits, which the build only moves). The records are moved as they are partitioned, so that every pass
 * over a node's entries reads memory in order; after the build record {@code i} is the entry at
 * leaf position {@code i}.
 *
 * <h2>The splits</h2>
 * The surface area heuristic over {@value #BINS} bins of the (doubled) centroids along the axis
 * where they spread most (Wald 2007); a node of more than {@value #SAMPLE_ABOVE} entries bins an
 * even sample of them. A node becomes a leaf when no split is cheaper than testing its entries, up
 * to {@value #MAX_LEAF} of them; when no plane separates its centroids, it is halved.
 *
 * <h2>One pass per level</h2>
 * Below the sampled nodes, a child's bins depend only on what its parent's bins already tell: its
 * box (the union of its side's bins), its centroid range (taken as twice that box) and its number
 * of entries. So the partition of a node sorts each record to its side and at once adds it to the
 * bins of that side's own split: each level of the tree costs one pass over its records, not a
 * binning pass and a partition pass. Bins are unions and counts, which do not depend on the order
 * in which records are added: the tree is the one that binning each node separately gives.
 *
 * <h2>Threads</h2>
 * The root, when it has more than {@value #PARALLEL_SPLIT_MIN} entries, is partitioned by both
 * cores together (see {@link #parallelPartition}); subtrees of more than
 * {@value #PARALLEL_MIN} entries are fork-join tasks on the common pool. Each task takes node
 * slots from a shared counter in blocks, so a few slots at the ends of blocks stay unused. Writes
 * into the shared arrays never overlap: each node and each range of records belongs to one task.
 * Nothing is allocated per node: each task keeps its working arrays, three node descriptions per
 * level of its recursion (which goes only into the smaller side of each split, so it is at most
 * about log2 of the entries deep).
 */
final class BvhBuilder {

    static final int BINS = 16;
    static final int MAX_LEAF = 8;
    /** Cost of visiting a node (two box tests), relative to one primitive test; chosen by measurement. */
    static final double TRAVERSAL_COST = 2;
    /** Nodes of more entries than this choose their split on a sample of {@value #SAMPLES} entries. */
    static final int SAMPLE_ABOVE = 1 << 15;
    static final int SAMPLES = 1 << 13;
    /** Subtrees larger than this are built as separate fork-join tasks. */
    static final int PARALLEL_MIN = 4096;
    /** A root larger than this is partitioned by two threads. */
    static final int PARALLEL_SPLIT_MIN = 1 << 18;
    /** Floats per build record: min x, y, z, max x, y, z, then two the caller's (moved with the record). */
    static final int STRIDE = 8;
    /** Floats per node: the box, then first child or entry and entry count as int bits. */
    static final int NODE = 8;
    /** Sibling pairs a build task reserves at a time (a shared counter per pair would be contended). */
    static final int PAIRS_PER_BLOCK = 32;

    final float[] rec;
    final float[] node;
    final AtomicInteger nodes = new AtomicInteger(1);
    final AtomicInteger maxDepth = new AtomicInteger();
    final int n;
    /** Subtrees of at least this many entries are forked; {@code Integer.MAX_VALUE} builds on the calling thread alone. */
    final int parallelMin;
    final int parallelSplitMin;

    /**
     * A builder over the first {@code n} records of {@code rec}: subtrees of at least
     * {@code parallelMin} records are forked, a sampled root of more than {@code parallelSplitMin}
     * is partitioned by two threads ({@code Integer.MAX_VALUE}: neither).
     */
    BvhBuilder(float[] rec, int n, int parallelMin, int parallelSplitMin) {
        this.rec = rec;
        this.n = n;
        this.parallelMin = parallelMin;
        this.parallelSplitMin = parallelSplitMin;
        // A tree of n leaves has 2n - 1 nodes; each task may leave part of its last block unused.
        int capacity = Math.max(1, 2 * n - 1) + 2 * PAIRS_PER_BLOCK * (n / PARALLEL_MIN + 2);
        this.node = new float[NODE * capacity];
    }

    /** Builds the tree; returns the number of node slots used. */
    int run() {
        if (n == 0) {
            return 0;
        }
        Info root = new Info();
        float[] b = root.bounds;
        initBounds(b);
        int parts = n >= 2 * PCHUNK && parallelSplitMin < Integer.MAX_VALUE ? 4 : 1;
        float[][] part = new float[parts][12];
        java.util.stream.IntStream range = java.util.stream.IntStream.range(0, parts);
        (parts > 1 ? range.parallel() : range).forEach(q -> {
            initBounds(part[q]);
            for (int i = (int) ((long) n * q / parts), e = (int) ((long) n * (q + 1) / parts); i < e; i++) {
                grow(part[q], i);
            }
        });
        for (float[] p : part) {
            mergeBounds(b, p);
        }
        System.arraycopy(b, 0, node, 0, 6);
        // Run by this thread, which builds one side of each split while the common pool takes
        // the forked other sides.
        new Task(this, 0, 0, n, root, 1).invoke();
        return nodes.get();
    }

    int depth() {
        return maxDepth.get();
    }

    // ---------------------------------------------------------------- node descriptions

    /**
     * What a node's split needs to know before looking at its records: its box and its centroids'
     * box ({@code bounds}, twelve floats), and, when its parent's partition has already binned its
     * records ({@code binned}), the counts and boxes of its bins.
     */
    static final class Info {
        final float[] bounds = new float[12];
        /** Per bin: min x, y, z, max x, y, z (set by the bin's first record). */
        final float[] bin = new float[6 * BINS];
        final int[] count = new int[BINS];
        boolean binned;
        /** The binning of the node, when {@code binned}: its axis, first centroid, scale and number of bins. */
        int axis, nb;
        float cmin, scale;

        Info copy() {
            Info c = new Info();
            System.arraycopy(bounds, 0, c.bounds, 0, 12);
            System.arraycopy(bin, 0, c.bin, 0, 6 * BINS);
            System.arraycopy(count, 0, c.count, 0, BINS);
            c.binned = binned;
            c.axis = axis;
            c.nb = nb;
            c.cmin = cmin;
            c.scale = scale;
            return c;
        }

        /** Empties the first {@code nb} bins: their counts (a bin's box means something only once it counts a record). */
        void clearBins(int nb) {
            for (int j = 0; j < nb; j++) {
                count[j] = 0;
            }
        }
    }

    /** Per-task working arrays, reused from node to node. */
    static final class Scratch {
        /** Node slots reserved by this task and not used yet, taken from the shared counter in blocks. */
        int next, limit;
        /** Three node descriptions per level of recursion. */
        final List<Info[]> levels = new ArrayList<>();
        final double[] rightCost = new double[BINS];
        final float[] acc = new float[6];

        /** The index of a fresh pair of sibling slots. */
        int pair(BvhBuilder b) {
            if (next == limit) {
                next = b.nodes.getAndAdd(2 * PAIRS_PER_BLOCK);
                limit = next + 2 * PAIRS_PER_BLOCK;
            }
            int c = next;
            next += 2;
            return c;
        }

        Info[] level(int r) {
            while (levels.size() <= r) {
                levels.add(new Info[] {new Info(), new Info(), new Info()});
            }
            return levels.get(r);
        }
    }

    /** One subtree built as a fork-join task; it joins the subtrees it forks itself. */
    static final class Task extends RecursiveAction {
        private final BvhBuilder b;
        private final int node, start, end, depth;
        private final Info info;

        Task(BvhBuilder b, int node, int start, int end, Info info, int depth) {
            this.b = b;
            this.node = node;
            this.start = start;
            this.end = end;
            this.info = info;
            this.depth = depth;
        }

        @Override
        protected void compute() {
            List<Task> forked = new ArrayList<>();
            b.build(node, start, end, info, depth, new Scratch(), 0, forked);
            for (int i = forked.size() - 1; i >= 0; i--) {
                forked.get(i).join();
            }
        }
    }

    // ---------------------------------------------------------------- boxes

    static void initBounds(float[] b) {
        for (int d = 0; d < 3; d++) {
            b[d] = Float.POSITIVE_INFINITY;
            b[3 + d] = Float.NEGATIVE_INFINITY;
            b[6 + d] = Float.POSITIVE_INFINITY;
            b[9 + d] = Float.NEGATIVE_INFINITY;
        }
    }

    /**
     * Grows box {@code b[0..5]} and centroid box {@code b[6..11]} by record {@code i}. Centroids
     * are kept doubled ({@code min + max}), which orders and bins them the same way.
     */
    void grow(float[] b, int i) {
        int k = STRIDE * i;
        float[] r = rec;
        for (int d = 0; d < 3; d++) {
            float l = r[k + d], h = r[k + 3 + d], c = l + h;
            b[d] = Math.min(l, b[d]);
            b[3 + d] = Math.max(h, b[3 + d]);
            b[6 + d] = Math.min(c, b[6 + d]);
            b[9 + d] = Math.max(c, b[9 + d]);
        }
    }

    /** Splits {@code [start, end)} at its middle, with the boxes of each half; returns the middle. */
    int halve(int start, int end, float[] left, float[] right) {
        int mid = start + (end - start) / 2;
        initBounds(left);
        initBounds(right);
        for (int i = start; i < mid; i++) {
            grow(left, i);
        }
        for (int i = mid; i < end; i++) {
            grow(right, i);
        }
        return mid;
    }

    void leaf(int node, int start, int end, int depth) {
        this.node[NODE * node + 6] = Float.intBitsToFloat(start);
        this.node[NODE * node + 7] = Float.intBitsToFloat(end - start);
        if (depth > maxDepth.get()) {
            maxDepth.accumulateAndGet(depth, Math::max);
        }
    }

    /** The axis along which centroid box {@code b[6..11]} is widest (the first of equals). */
    static int widest(float[] b) {
        int axis = 0;
        float ext = b[9] - b[6];
        for (int d = 1; d < 3; d++) {
            float e = b[9 + d] - b[6 + d];
            if (e > ext) {
                ext = e;
                axis = d;
            }
        }
        return axis;
    }

    static int binCount(int size) {
        return size < BINS / 2 ? 2 * size : BINS;
    }

    // ---------------------------------------------------------------- the build

    /**
     * Builds the subtree of {@code node} over records {@code [start, end)}, described by
     * {@code info} (which this call only reads); forks the larger subtrees into {@code forked}.
     * {@code r} is the level of recursion, which names this call's node descriptions in
     * {@code s}.
     */
    void build(int node, int start, int end, Info info, int depth, Scratch s, int r, List<Task> forked) {
        Info[] own = s.level(r);
        Info cur = info;
        while (true) {
            int size = end - start;
            if (size <= 1) {
                leaf(node, start, end, depth);
                return;
            }
            float[] bounds = cur.bounds;
            int axis = widest(bounds);
            float ext = bounds[9 + axis] - bounds[6 + axis];
            // The children's descriptions: the two of this level's three that cur is not.
            Info left = own[0] == cur ? own[1] : own[0];
            Info right = own[2] == cur || own[2] == left ? own[1] == cur || own[1] == left ? own[0] : own[1] : own[2];
            int mid;
            if (!(ext > 0)) {
                // Every centroid in one point: no plane separates them.
                if (size <= MAX_LEAF) {
                    leaf(node, start, end, depth);
                    return;
                }
                mid = halve(start, end, left.bounds, right.bounds);
                left.binned = right.binned = false;
            } else {
                mid = split(start, end, cur, axis, ext, left, right, s);
                if (mid < 0 && size <= MAX_LEAF) {
                    leaf(node, start, end, depth);
                    return;
                }
                if (mid < 0) { // no split found among the bins (rounding): halve the range
                    mid = halve(start, end, left.bounds, right.bounds);
                    left.binned = right.binned = false;
                }
            }
            int c = s.pair(this);
            this.node[NODE * node + 6] = Float.intBitsToFloat(c);
            this.node[NODE * node + 7] = 0;
            System.arraycopy(left.bounds, 0, this.node, NODE * c, 6);
            System.arraycopy(right.bounds, 0, this.node, NODE * (c + 1), 6);
            // Continue with the larger side here; fork or recurse into the smaller one.
            boolean leftLarger = mid - start >= end - mid;
            int oStart = leftLarger ? mid : start, oEnd = leftLarger ? end : mid;
            int oNode = leftLarger ? c + 1 : c;
            Info oInfo = leftLarger ? right : left;
            if (oEnd - oStart >= parallelMin) {
                Task t = new Task(this, oNode, oStart, oEnd, oInfo.copy(), depth + 1);
                t.fork();
                forked.add(t);
            } else {
                build(oNode, oStart, oEnd, oInfo, depth + 1, s, r + 1, forked);
            }
            node = leftLarger ? c : c + 1;
            start = leftLarger ? start : mid;
            end = leftLarger ? mid : end;
            cur = leftLarger ? left : right;
            depth++;
        }
    }

    /**
     * Picks the cheapest split of records {@code [start, end)} by the SAH over the bins of
     * {@code cur} along {@code axis} (binning the records first unless its parent's partition has
     * done it), partitions the records around it and returns the first of the right side, with
     * both sides described in {@code left} and {@code right}; or returns -1 when a leaf is
     * cheaper.
     */
    int split(int start, int end, Info cur, int axis, float ext, Info left, Info right, Scratch s) {
        int size = end - start;
        int nb = binCount(size);
        float cmin = cur.bounds[6 + axis];
        float scale = nb * (1 - 0x1p-20f) / ext;
        int[] count = cur.count;
        float[] bin = cur.bin;
        boolean sampled = size > SAMPLE_ABOVE;
        int binned;
        if (cur.binned) {
            assert cur.axis == axis && cur.nb == nb && cur.cmin == cmin && cur.scale == scale;
            binned = size;
        } else {
            cur.clearBins(nb);
            // A large node is binned on an even sample of its entries: the plane the SAH picks
            // hardly changes, and the one full pass left is the partition, which computes the
            // exact bounds of both sides itself.
            int step = sampled ? size / SAMPLES : 1;
            binned = binEntries(start, end, step, axis, cmin, scale, nb, count, bin);
        }
        // Sweep from the right: count times area of bins j..nb-1.
        double[] rightCost = s.rightCost;
        float[] acc = s.acc;
        clearBox(acc);
        int cnt = 0;
        double rc = 0;
        for (int j = nb - 1; j > 0; j--) {
            // An empty bin leaves box and count, so the cost, as they were.
            if (count[j] != 0) {
                mergeBox(acc, bin, 6 * j);
                cnt += count[j];
                rc = cnt * area(acc);
            }
            rightCost[j] = rc;
        }
        clearBox(acc);
        cnt = 0;
        double best = Double.POSITIVE_INFINITY;
        int bestSplit = -1;
        for (int j = 1; j < nb; j++) {
            // Behind an empty bin the split costs what the one before it cost: it cannot be
            // cheaper (nor, when that one was skipped, be allowed).
            if (count[j - 1] == 0) {
                continue;
            }
            mergeBox(acc, bin, 6 * (j - 1));
            cnt += count[j - 1];
            if (cnt == 0 || cnt == binned) {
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
        double splitCost = TRAVERSAL_COST + best / area(cur.bounds);
        if (size <= MAX_LEAF && splitCost >= size) {
            return -1;
        }
        float[] lb = left.bounds, rb = right.bounds;
        initBounds(lb);
        initBounds(rb);
        if (sampled) {
            left.binned = right.binned = false;
            // Only the root: below it both threads have a subtree of their own, and the
            // two-thread partition makes more passes over the records than one thread's.
            if (size > parallelSplitMin && size == n) {
                return parallelPartition(start, end, axis, cmin, scale, nb, bestSplit, lb, rb);
            }
            return partitionWithBounds(start, end, axis, cmin, scale, nb, bestSplit, lb, rb);
        }
        int nl = 0;
        for (int j = 0; j < nb; j++) {
            if (count[j] == 0) {
                continue;
            }
            if (j < bestSplit) {
                mergeBox(lb, bin, 6 * j);
                nl += count[j];
            } else {
                mergeBox(rb, bin, 6 * j);
            }
        }
        // A side's doubled centroids (min + max) lie within twice its box: bounds for choosing
        // the next axis and binning range, a little looser than the exact centroid bounds.
        for (int d = 0; d < 3; d++) {
            lb[6 + d] = 2 * lb[d];
            lb[9 + d] = 2 * lb[3 + d];
            rb[6 + d] = 2 * rb[d];
            rb[9 + d] = 2 * rb[3 + d];
        }
        // Each side's own binning, known now: the partition fills its bins as it goes.
        prepareBins(left, nl);
        prepareBins(right, size - nl);
        return partitionAndBin(start, end, axis, cmin, scale, nb, bestSplit, left, right);
    }

    /**
     * Sets up the binning that the split of a node of {@code size} records described by
     * {@code info} will use, as {@link #split} would compute it, and empties its bins; marks the
     * node as not to be binned when it will not be split by bins (one record, or all its
     * centroids in one point).
     */
    private static void prepareBins(Info info, int size) {
        float[] b = info.bounds;
        int axis = widest(b);
        float ext = b[9 + axis] - b[6 + axis];
        if (size <= 1 || !(ext > 0)) {
            info.binned = false;
            info.nb = 0;
            return;
        }
        int nb = binCount(size);
        info.binned = true;
        info.axis = axis;
        info.nb = nb;
        info.cmin = b[6 + axis];
        info.scale = nb * (1 - 0x1p-20f) / ext;
        info.clearBins(nb);
    }

    // The loops over a node's records are methods of their own: the JIT compiles a long
    // running loop on the spot (on-stack replacement) together with the whole method around
    // it, so small methods keep those compilations small.

    /** Adds every {@code step}-th record of {@code [start, end)} to its bin; returns how many. */
    private int binEntries(int start, int end, int step, int axis, float cmin, float scale, int nb,
                           int[] count, float[] bin) {
        int binned = 0;
        for (int i = start; i < end; i += step) {
            addToBin(i, axis, cmin, scale, nb, count, bin);
            binned++;
        }
        return binned;
    }

    /**
     * Partitions records {@code [start, end)} by bin, swapping whole records, and adds each record
     * to the bins of its side (when that side is binned); returns the first of the right side.
     */
    private int partitionAndBin(int start, int end, int axis, float cmin, float scale, int nb, int split,
                                Info left, Info right) {
        float[] r = rec;
        // A side that is not binned bins into a scratch range it never reads: one loop for all cases.
        boolean bl = left.binned, br = right.binned;
        int la = bl ? left.axis : 0, ra = br ? right.axis : 0;
        int lnb = bl ? left.nb : 1, rnb = br ? right.nb : 1;
        float lmin = bl ? left.cmin : 0, rmin = br ? right.cmin : 0;
        float lsc = bl ? left.scale : 0, rsc = br ? right.scale : 0;
        int[] lc = left.count, rc = right.count;
        float[] lbin = left.bin, rbin = right.bin;
        int i = start, k = end - 1;
        while (true) {
            while (i <= k && goesLeft(r[STRIDE * i + axis] + r[STRIDE * i + 3 + axis], cmin, scale, split)) {
                addToBin(i, la, lmin, lsc, lnb, lc, lbin);
                i++;
            }
            while (i <= k && !goesLeft(r[STRIDE * k + axis] + r[STRIDE * k + 3 + axis], cmin, scale, split)) {
                addToBin(k, ra, rmin, rsc, rnb, rc, rbin);
                k--;
            }
            if (i >= k) {
                return i;
            }
            swap(i, k);
            addToBin(i, la, lmin, lsc, lnb, lc, lbin);
            addToBin(k, ra, rmin, rsc, rnb, rc, rbin);
            i++;
            k--;
        }
    }

    private void swap(int i, int k) {
        float[] r = rec;
        int a = STRIDE * i, b = STRIDE * k;
        for (int q = 0; q < STRIDE; q++) {
            float t = r[a + q];
            r[a + q] = r[b + q];
            r[b + q] = t;
        }
    }

    /**
     * Partitions records {@code [start, end)} around bin {@code split}, growing {@code left} and
     * {@code right} by every record that goes to each side; returns the first of the right side.
     */
    int partitionWithBounds(int start, int end, int axis, float cmin, float scale, int nb, int split,
                                    float[] left, float[] right) {
        float[] r = rec;
        int i = start, k = end - 1;
        while (true) {
            while (i <= k && goesLeft(r[STRIDE * i + axis] + r[STRIDE * i + 3 + axis], cmin, scale, split)) {
                grow(left, i);
                i++;
            }
            while (i <= k && !goesLeft(r[STRIDE * k + axis] + r[STRIDE * k + 3 + axis], cmin, scale, split)) {
                grow(right, k);
                k--;
            }
            if (i >= k) {
                return i;
            }
            swap(i, k);
            grow(left, i);
            grow(right, k);
            i++;
            k--;
        }
    }

    /**
     * The partition of {@link #partitionWithBounds} (the same records on each side, in the same
     * order) by two threads. The scan from the left and the scan from the right pair the
     * {@code q}-th record that is out of place on the left with the {@code q}-th one out of place
     * on the right, counted from the right end, and swap them; the pairs are independent of one
     * another, so the swaps can be shared out once it is known where each side's out-of-place
     * records are. First pass (both threads, a half each): per chunk of records, how many go left.
     * That gives the boundary and, per chunk, how many out-of-place records come before it. Second
     * pass: the out-of-place pairs, split in two halves by their number, each thread swapping its
     * half and growing the boxes of both sides by the records of its range of chunks.
     */
    int parallelPartition(int start, int end, int axis, float cmin, float scale, int nb, int split,
                                  float[] left, float[] right) {
        int size = end - start;
        int chunks = (size + PCHUNK - 1) / PCHUNK;
        int[] lefts = new int[chunks];
        java.util.stream.IntStream.range(0, 2).parallel().forEach(h -> {
            for (int c = h * chunks / 2; c < (h + 1) * chunks / 2; c++) {
                lefts[c] = countLeft(start + c * PCHUNK, Math.min(end, start + (c + 1) * PCHUNK),
                        axis, cmin, scale, nb, split);
            }
        });
        int nl = 0;
        for (int c = 0; c < chunks; c++) {
            nl += lefts[c];
        }
        int mid = start + nl;
        // The records out of place: those in [start, mid) that go right, and those in [mid, end)
        // that go left; as many of each. Swap pair q is the q-th of the first kind from start and
        // the q-th of the second kind from end - 1.
        // Per chunk, the out-of-place records it holds: prefix counts from the left for the left
        // region, and from the right for the right region.
        int[] wrongBefore = new int[chunks + 1]; // out-of-place rights in chunks before c (left region)
        int[] wrongAfter = new int[chunks + 1]; // out-of-place lefts in chunks after c (right region)
        for (int c = 0; c < chunks; c++) {
            int a = start + c * PCHUNK, b = Math.min(end, a + PCHUNK);
            int inLeft = Math.max(0, Math.min(b, mid) - a); // records of the chunk in the left region
            // Of the chunk's lefts, how many lie in the right region is not known per position:
            // count exactly for the one chunk that straddles the boundary.
            int rightsInLeftRegion;
            if (b <= mid) {
                rightsInLeftRegion = (b - a) - lefts[c];
            } else if (a >= mid) {
                rightsInLeftRegion = 0;
            } else {
                rightsInLeftRegion = inLeft - countLeft(a, mid, axis, cmin, scale, nb, split);
            }
            wrongBefore[c + 1] = wrongBefore[c] + rightsInLeftRegion;
        }
        for (int c = chunks - 1; c >= 0; c--) {
            int a = start + c * PCHUNK, b = Math.min(end, a + PCHUNK);
            int leftsInRightRegion;
            if (a >= mid) {
                leftsInRightRegion = lefts[c];
            } else if (b <= mid) {
                leftsInRightRegion = 0;
            } else {
                leftsInRightRegion = countLeft(mid, b, axis, cmin, scale, nb, split);
            }
            wrongAfter[c] = wrongAfter[c + 1] + leftsInRightRegion;
        }
        int pairs = wrongBefore[chunks];
        // Half the pairs to each thread: thread h swaps pairs [q0, q1).
        float[][] boxes = new float[4][12];
        for (float[] b : boxes) {
            initBounds(b);
        }
        // Where each half's first pair lies, found before any record moves (the scans count records
        // out of place, which the other half's swaps would change).
        int[] at = new int[4];
        for (int h = 0; h < 2; h++) {
            int q0 = h == 0 ? 0 : pairs / 2;
            if (q0 < pairs) {
                firstPair(start, end, q0, wrongBefore, wrongAfter, chunks, axis, cmin, scale, nb, split, at, 2 * h);
            }
        }
        java.util.stream.IntStream.range(0, 2).parallel().forEach(h -> {
            int q0 = h == 0 ? 0 : pairs / 2, q1 = h == 0 ? pairs / 2 : pairs;
            if (q0 < q1) {
                swapPairs(at[2 * h], at[2 * h + 1], q1 - q0, axis, cmin, scale, nb, split);
            }
        });
        // The boxes of both sides, a half of each side per thread.
        java.util.stream.IntStream.range(0, 4).parallel().forEach(q -> {
            int a = q < 2 ? start : mid, b = q < 2 ? mid : end;
            int m = a + (b - a) / 2;
            int from = q % 2 == 0 ? a : m, to = q % 2 == 0 ? m : b;
            float[] box = boxes[q];
            for (int i = from; i < to; i++) {
                grow(box, i);
            }
        });
        for (int q = 0; q < 4; q++) {
            mergeBounds(q < 2 ? left : right, boxes[q]);
        }
        return mid;
    }

    private static final int PCHUNK = 1 << 14;

    /** Grows box and centroid box {@code acc} by those of {@code b}. */
    private static void mergeBounds(float[] acc, float[] b) {
        for (int q = 0; q < 12; q += 6) {
            for (int d = 0; d < 3; d++) {
                acc[q + d] = b[q + d] < acc[q + d] ? b[q + d] : acc[q + d];
                acc[q + 3 + d] = b[q + 3 + d] > acc[q + 3 + d] ? b[q + 3 + d] : acc[q + 3 + d];
            }
        }
    }

    /** How many records of {@code [a, b)} go left of bin {@code split}. */
    private int countLeft(int a, int b, int axis, float cmin, float scale, int nb, int split) {
        float[] r = rec;
        int c = 0;
        for (int i = a; i < b; i++) {
            c += goesLeft(r[STRIDE * i + axis] + r[STRIDE * i + 3 + axis], cmin, scale, split) ? 1 : 0;
        }
        return c;
    }

    /**
     * Finds the records of out-of-place pair {@code q} (see {@link #parallelPartition}): the one on
     * the left in {@code at[o]}, its partner on the right in {@code at[o + 1]}.
     */
    private void firstPair(int start, int end, int q, int[] wrongBefore, int[] wrongAfter, int chunks,
                           int axis, float cmin, float scale, int nb, int split, int[] at, int o) {
        float[] r = rec;
        // The chunk holding it, then a scan of that chunk.
        int c = 0;
        while (wrongBefore[c + 1] <= q) {
            c++;
        }
        int i = start + c * PCHUNK;
        int skip = q - wrongBefore[c];
        while (true) {
            if (!goesLeft(r[STRIDE * i + axis] + r[STRIDE * i + 3 + axis], cmin, scale, split)) {
                if (skip == 0) {
                    break;
                }
                skip--;
            }
            i++;
        }
        // Its partner on the right, counted from the right end.
        c = chunks - 1;
        while (wrongAfter[c] <= q) {
            c--;
        }
        int k = Math.min(end, start + (c + 1) * PCHUNK) - 1;
        skip = q - wrongAfter[c + 1];
        while (true) {
            if (goesLeft(r[STRIDE * k + axis] + r[STRIDE * k + 3 + axis], cmin, scale, split)) {
                if (skip == 0) {
                    break;
                }
                skip--;
            }
            k--;
        }
        at[o] = i;
        at[o + 1] = k;
    }

    /** Swaps {@code pairs} out-of-place pairs, the first at records {@code i} and {@code k} (see {@link #parallelPartition}). */
    private void swapPairs(int i, int k, int pairs, int axis, float cmin, float scale, int nb, int split) {
        float[] r = rec;
        for (int q = 0; ; ) {
            swap(i, k);
            if (++q == pairs) {
                return;
            }
            do {
                i++;
            } while (goesLeft(r[STRIDE * i + axis] + r[STRIDE * i + 3 + axis], cmin, scale, split));
            do {
                k--;
            } while (!goesLeft(r[STRIDE * k + axis] + r[STRIDE * k + 3 + axis], cmin, scale, split));
        }
    }

    /**
     * Adds record {@code i} to its bin: count and box. A method of its own so that
     * it is compiled early: the first nodes, the largest, would otherwise run interpreted.
     */
    private void addToBin(int i, int axis, float cmin, float scale, int nb, int[] count, float[] bin) {
        float[] r = rec;
        int k = STRIDE * i;
        int j = binOf(r[k + axis] + r[k + 3 + axis], cmin, scale, nb);
        int o = 6 * j;
        if (count[j]++ == 0) {
            System.arraycopy(r, k, bin, o, 6);
            return;
        }
        // Math.min and max compile to one instruction each, without a branch (and no NaN occurs
        // in boxes); the comparisons written out would branch, on a coin toss for the first
        // records of a bin.
        for (int d = 0; d < 3; d++) {
            bin[o + d] = Math.min(r[k + d], bin[o + d]);
            bin[o + 3 + d] = Math.max(r[k + 3 + d], bin[o + 3 + d]);
        }
    }

    /**
     * Whether doubled centroid {@code c} lies in a bin below {@code split}: {@code binOf(c, cmin,
     * scale, nb) < split} for any {@code split} from 1 to {@code nb - 1}, without the clamps (a
     * bin below 0 is bin 0, left; one from {@code nb} up is the last, right).
     */
    static boolean goesLeft(float c, float cmin, float scale, int split) {
        return (int) ((c - cmin) * scale) < split;
    }

    static int binOf(float c, float cmin, float scale, int nb) {
        int j = (int) ((c - cmin) * scale);
        return j < 0 ? 0 : j >= nb ? nb - 1 : j;
    }

    private static void clearBox(float[] b) {
        for (int d = 0; d < 3; d++) {
            b[d] = Float.POSITIVE_INFINITY;
            b[3 + d] = Float.NEGATIVE_INFINITY;
        }
    }

    /** Grows box {@code acc[0..5]} by that of bin {@code bin[o..o+5]} (no NaN occurs in boxes). */
    private static void mergeBox(float[] acc, float[] bin, int o) {
        for (int d = 0; d < 3; d++) {
            acc[d] = Math.min(bin[o + d], acc[d]);
            acc[3 + d] = Math.max(bin[o + 3 + d], acc[3 + d]);
        }
    }

    static double area(float[] b) {
        double x = (double) b[3] - b[0], y = (double) b[4] - b[1], z = (double) b[5] - b[2];
        return x * y + y * z + z * x;
    }
}
