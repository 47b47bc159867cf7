package raytracer.geometry;

import java.util.List;
import raytracer.math.Vec3;

/**
 * Constructive solid geometry: the union, the intersection or the difference (the first child
 * minus all the others) of solids, itself a solid, so nested to any depth. Immutable; safe to
 * share between threads.
 *
 * <h2>Method</h2>
 * Each child reports every crossing of the ray's whole line with its surface, in order
 * ({@link Shape#crossings}); a crossing toggles that child between outside and inside. The
 * crossings of all children are merged in order of {@code t} while the inside state of each child
 * is kept, and wherever the combined state ({@code any}, {@code all}, or {@code first and none of
 * the others}) changes, that is a crossing of this solid, on the surface of the child that caused
 * the change (Roth, "Ray casting for modeling solids", 1982). The hit is the first such crossing
 * with {@code 0 < t < tMax}; crossings at {@code t <= 0} only set the state at the ray's origin,
 * so a ray starting inside the solid or on its surface is handled as the children handle it.
 *
 * <h2>Coincident surfaces</h2>
 * Crossings at exactly the same {@code t} are applied together, and the combined state is
 * compared only before and after all of them. Two children that share a face (a box minus a box
 * whose face has the same coordinate, in the same frame) give that face the same {@code t}, bit
 * for bit (see {@link Box}), so the shared face is no surface of the result: a box minus a box
 * that shares its top face is an open-topped cut, with no film and no speckles. When several
 * children cross at that {@code t} and the combined state changes, the surface is that of the
 * first child (in the order given) whose own crossing goes the same way as the result's (into the
 * solid for an entry; for a subtracted child, out of it). Surfaces that coincide only
 * geometrically, computed from different numbers, differ by rounding, and which one a ray sees is
 * decided by that rounding, deterministically.
 *
 * <h2>Normals</h2>
 * The normal of a surface that bounds a difference's hole, a subtracted child's surface, is that
 * child's normal reversed: it points into the hole, out of the resulting solid; every other
 * surface keeps its child's outward normal.
 */
public final class Csg implements Composite {

    /** The three operations. */
    public enum Operation {
        UNION, INTERSECTION, DIFFERENCE;

        /** The statement's name: {@code union}, {@code intersection}, {@code difference}. */
        public String keyword() {
            return name().toLowerCase(java.util.Locale.ROOT);
        }
    }

    private static final ThreadLocal<Crossings> BUFFER = ThreadLocal.withInitial(Crossings::new);

    private final Operation op;
    private final Shape[] children;
    private final Composite[] composites;
    private final int[] leafOffset;
    private final int leafCount;
    private final Aabb bounds;
    /** Each child's bounds as min x, y, z, max x, y, z (NaN for an unbounded child): a line that misses them misses the child. */
    private final double[] childBounds;

    /**
     * @param children at least one solid each ({@link Shape#isSolid}); for a difference, the first
     *                 is the solid the others are taken from
     * @throws IllegalArgumentException if a child is not a solid
     */
    public Csg(Operation op, List<? extends Shape> children) {
        if (children.isEmpty()) {
            throw new IllegalArgumentException("a " + op.keyword() + " needs at least one solid");
        }
        this.op = op;
        this.children = children.toArray(new Shape[0]);
        this.composites = new Composite[this.children.length];
        this.leafOffset = new int[this.children.length];
        int leaves = 0;
        for (int i = 0; i < this.children.length; i++) {
            Shape c = this.children[i];
            if (!c.isSolid()) {
                throw new IllegalArgumentException("a " + op.keyword() + " can only combine solids, and " + c
                        + " does not enclose a volume");
            }
            leafOffset[i] = leaves;
            if (c instanceof Composite k) {
                composites[i] = k;
                leaves = Math.addExact(leaves, k.leafCount());
            } else {
                leaves = Math.addExact(leaves, 1);
            }
        }
        this.leafCount = leaves;
        Aabb b = this.children[0].bounds(0);
        for (int i = 1; i < this.children.length; i++) {
            Aabb c = this.children[i].bounds(0);
            if (op == Operation.UNION) {
                b = b.union(c);
            } else if (op == Operation.INTERSECTION) {
                b = b.intersection(c);
            }
        }
        this.bounds = b;
        this.childBounds = new double[6 * this.children.length];
        for (int i = 0; i < this.children.length; i++) {
            Aabb c = this.children[i].bounds(0);
            for (int k = 0; k < 6; k++) {
                childBounds[6 * i + k] = !c.isBounded() ? Double.NaN
                        : k < 3 ? c.min().get(k) : c.max().get(k - 3);
            }
        }
    }

    /**
     * Whether the ray's line (every t) may meet the box of child {@code i}: false only when it
     * certainly misses it. NaN (a line in a slab's plane, or an unbounded child) counts as a meeting.
     */
    private boolean mayMeet(Ray ray, int i) {
        int o = 6 * i;
        double[] b = childBounds;
        if (Double.isNaN(b[o])) {
            return true;
        }
        double tx0 = (b[o] - ray.ox) * ray.invDx, tx1 = (b[o + 3] - ray.ox) * ray.invDx;
        double ty0 = (b[o + 1] - ray.oy) * ray.invDy, ty1 = (b[o + 4] - ray.oy) * ray.invDy;
        double tz0 = (b[o + 2] - ray.oz) * ray.invDz, tz1 = (b[o + 5] - ray.oz) * ray.invDz;
        double near = Math.max(Math.max(Math.min(tx0, tx1), Math.min(ty0, ty1)), Math.min(tz0, tz1));
        double far = Math.min(Math.min(Math.max(tx0, tx1), Math.max(ty0, ty1)), Math.max(tz0, tz1));
        // Math.max and min pass NaN on, and the comparison is then false: conservative. The slack
        // keeps a line that touches the box to within rounding.
        return !(near - far > 0x1p-40 * (Math.abs(near) + Math.abs(far)));
    }

    public Operation operation() {
        return op;
    }

    public List<Shape> children() {
        return List.of(children);
    }

    @Override
    public int leafCount() {
        return leafCount;
    }

    @Override
    public boolean isSolid() {
        return true;
    }

    /**
     * The combined state from the inside state of the first child ({@code firstIn}) and the number
     * of children inside ({@code count}): of all the children for a union or an intersection, of
     * all but the first for a difference. The same function of the children's states as "any",
     * "all", "the first and none of the others", kept as a count so that a crossing updates it in
     * constant time.
     */
    private boolean combined(boolean firstIn, int count) {
        switch (op) {
            case UNION:
                return count > 0;
            case INTERSECTION:
                return count == children.length;
            default:
                return firstIn && count == 0;
        }
    }

    @Override
    public boolean crossings(Ray ray, Crossings out) {
        return merge(ray, out, false, Double.POSITIVE_INFINITY);
    }

    /**
     * The solid's crossings along the ray's line appended to {@code out} (see {@link #crossings});
     * with {@code ahead}, only those up to the first with {@code t > 0}, and none at or beyond
     * {@code tMax}: what {@link #intersect} needs, the same values as far as they go.
     *
     * <p>Only the children whose crossings are not yet used up take part in the merge: the others
     * keep their state, which enters the combined state through the count of children inside.
     */
    private boolean merge(Ray ray, Crossings out, boolean ahead, double tMax) {
        int n = children.length;
        int base = out.size();
        // Scratch: start[0..n] of each child's crossings, next[0..n-1], inside[0..n-1] (0 or 1),
        // active[0..n-1]: the children with crossings left, in their order.
        int s0 = out.reserve(4 * n + 1);
        int st = s0, nx = s0 + n + 1, in = nx + n, act = in + n;
        for (int i = 0; i < n; i++) {
            int from = out.size();
            boolean inside = false;
            if (mayMeet(ray, i)) {
                inside = children[i].crossings(ray, out);
                out.offsetLeaves(from, leafOffset[i]);
            }
            out.scratch[st + i] = from;
            out.scratch[in + i] = inside ? 1 : 0;
            if (i == 0 && op != Operation.UNION && !inside && out.size() == from) {
                // The first child is empty along this line: so are its intersection and difference.
                out.truncate(base);
                out.release(s0);
                return false;
            }
        }
        int[] sc = out.scratch;
        int end = out.size();
        sc[st + n] = end;
        boolean difference = op == Operation.DIFFERENCE;
        int active = 0, count = 0;
        for (int i = 0; i < n; i++) {
            sc[nx + i] = sc[st + i];
            if (sc[st + i] < sc[st + i + 1]) {
                sc[act + active++] = i;
            }
            if (sc[in + i] != 0 && !(difference && i == 0)) {
                count++;
            }
        }
        boolean state = combined(sc[in] != 0, count);
        boolean initial = state;
        while (active > 0) {
            // The smallest pending t over the children (the first child's on a tie).
            double t = out.t(sc[nx + sc[act]]);
            for (int j = 1; j < active; j++) {
                double ti = out.t(sc[nx + sc[act + j]]);
                if (ti < t) {
                    t = ti;
                }
            }
            if (ahead && t >= tMax) {
                break; // nothing from here on is a hit before tMax
            }
            // Apply every crossing at exactly t, remembering the first that goes each way; drop the
            // children whose crossings are used up.
            int inLeaf = -1, outLeaf = -1;
            int kept = 0;
            for (int j = 0; j < active; j++) {
                int i = sc[act + j];
                int k = sc[nx + i], e = sc[st + i + 1];
                while (k < e && out.t(k) == t) {
                    int now = sc[in + i] ^ 1;
                    sc[in + i] = now;
                    if (!(difference && i == 0)) {
                        count += now == 1 ? 1 : -1;
                    }
                    boolean entersResult = (difference && i > 0) != (now == 1);
                    if (entersResult && inLeaf < 0) {
                        inLeaf = out.leaf(k);
                    } else if (!entersResult && outLeaf < 0) {
                        outLeaf = out.leaf(k);
                    }
                    k++;
                }
                sc[nx + i] = k;
                if (k < e) {
                    sc[act + kept++] = i;
                }
            }
            active = kept;
            boolean now = combined(sc[in] != 0, count);
            if (now != state) {
                int leaf = now ? inLeaf : outLeaf;
                if (leaf < 0) { // cannot happen for a consistent solid; keep the state change anyway
                    leaf = inLeaf >= 0 ? inLeaf : outLeaf;
                }
                out.add(t, leaf);
                state = now;
                if (ahead && t > 0) {
                    break; // the first crossing in front of the origin: the hit
                }
            }
        }
        out.moveDown(end, base);
        out.release(s0);
        return initial;
    }

    @Override
    public double intersect(Ray ray, double tMax, LeafHit where) {
        Crossings buffer = where.crossings();
        int base = buffer.size();
        int i = firstAhead(ray, buffer, base, tMax);
        double found = Double.POSITIVE_INFINITY;
        if (i >= 0 && buffer.t(i) < tMax) {
            found = buffer.t(i);
            where.set(buffer.leaf(i), 0);
        }
        buffer.truncate(base);
        return found;
    }

    @Override
    public double intersect(Ray ray, double tMax, int primitive) {
        Crossings buffer = BUFFER.get();
        int base = buffer.size();
        int i = firstAhead(ray, buffer, base, tMax);
        double found = i >= 0 && buffer.t(i) < tMax ? buffer.t(i) : Double.POSITIVE_INFINITY;
        buffer.truncate(base);
        return found;
    }

    /**
     * Adds the solid's crossings along {@code ray} to {@code buffer} from {@code base} on, as far
     * as the first one in front of the ray's origin ({@code t > 0}) and below {@code tMax}, and
     * gives its index, or -1.
     */
    private int firstAhead(Ray ray, Crossings buffer, int base, double tMax) {
        merge(ray, buffer, true, tMax);
        for (int i = base; i < buffer.size(); i++) {
            if (buffer.t(i) > 0) {
                return i;
            }
        }
        return -1;
    }

    @Override
    public SurfacePoint surfaceAt(Ray ray, double t, int leaf, int primitive) {
        int i = childOf(leaf);
        Shape c = children[i];
        SurfacePoint s = composites[i] != null ? composites[i].surfaceAt(ray, t, leaf - leafOffset[i], primitive)
                : c.surfaceAt(ray, t, primitive);
        if (op == Operation.DIFFERENCE && i > 0) {
            Vec3 n = s.normal().negate();
            return s.isSmooth() ? new SurfacePoint(s.point(), n, s.magnitude(), s.shadingNormal().negate())
                    : new SurfacePoint(s.point(), n, s.magnitude());
        }
        return s;
    }

    /** The child whose leaves include {@code leaf}. */
    private int childOf(int leaf) {
        if (leaf < 0 || leaf >= leafCount) {
            throw new IllegalArgumentException("no leaf " + leaf + " in " + this);
        }
        int i = java.util.Arrays.binarySearch(leafOffset, leaf);
        if (i < 0) {
            return -i - 2;
        }
        // Several children cannot start at one leaf (each has at least one), so i is the child.
        return i;
    }

    @Override
    public Aabb bounds(int primitive) {
        return bounds;
    }

    @Override
    public String toString() {
        return "Csg[" + op.keyword() + " of " + children.length + "]";
    }
}
