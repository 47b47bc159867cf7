package raytracer.geometry;

import java.util.Arrays;

/**
 * The points where a line crosses the surface of a solid, as {@link Shape#crossings} reports
 * them: the parameter {@code t} of each crossing (along the whole line, negative values included)
 * in increasing order, and the leaf of the solid whose surface is crossed there. Each crossing
 * toggles between inside and outside; constructive solid geometry combines the crossings of its
 * children into its own.
 *
 * <p>A growable buffer used as a stack: a solid appends its crossings after what is already
 * there, and a CSG node works in the space above its children's crossings and leaves only its own
 * result. Mutable; one per thread, never shared.
 */
public final class Crossings {

    private double[] t = new double[16];
    private int[] leaf = new int[16];
    private int size;
    /** Integer scratch space for the CSG nodes being evaluated, used as a stack ({@link #reserve}). */
    int[] scratch = new int[64];
    private int scratchTop;

    /** Number of crossings held. */
    public int size() {
        return size;
    }

    /** The parameter of crossing {@code i}. */
    public double t(int i) {
        return t[i];
    }

    /** The leaf crossed at crossing {@code i}. */
    public int leaf(int i) {
        return leaf[i];
    }

    /** Appends a crossing; the caller keeps the order (increasing {@code t}). */
    public void add(double at, int leafIndex) {
        if (size == t.length) {
            t = Arrays.copyOf(t, 2 * size);
            leaf = Arrays.copyOf(leaf, 2 * size);
        }
        t[size] = at;
        leaf[size] = leafIndex;
        size++;
    }

    /** Drops every crossing from index {@code n} on. */
    public void truncate(int n) {
        size = n;
    }

    /** Divides the parameters of crossings {@code from ..} by {@code factor > 0} (a change of units keeps the order). */
    void divide(int from, double factor) {
        for (int i = from; i < size; i++) {
            t[i] /= factor;
        }
    }

    /** Sets the parameter of crossing {@code i}. */
    void set(int i, double at) {
        t[i] = at;
    }

    /** Sorts the parameters of crossings {@code from ..} (their leaves stay where they are: for crossings of one leaf). */
    void sortParameters(int from) {
        Arrays.sort(t, from, size);
    }

    /** Multiplies the parameters of crossings {@code from ..} by {@code factor > 0}. */
    void multiply(int from, double factor) {
        for (int i = from; i < size; i++) {
            t[i] *= factor;
        }
    }

    /** Adds {@code offset} to the leaves of crossings {@code from ..}. */
    void offsetLeaves(int from, int offset) {
        if (offset != 0) {
            for (int i = from; i < size; i++) {
                leaf[i] += offset;
            }
        }
    }

    /**
     * Reserves {@code n} ints of {@link #scratch} and returns the index of the first; they stay
     * reserved until {@link #release} with that index. (The array may be replaced while reserved:
     * read it again after any call that may reserve.)
     */
    int reserve(int n) {
        int at = scratchTop;
        if (at + n > scratch.length) {
            scratch = Arrays.copyOf(scratch, Math.max(2 * scratch.length, at + n));
        }
        scratchTop = at + n;
        return at;
    }

    /** Releases the scratch reserved at {@code at} and everything reserved after it. */
    void release(int at) {
        scratchTop = at;
    }

    /** Moves crossings {@code [from, size)} down to start at {@code to}, dropping what lay between. */
    void moveDown(int from, int to) {
        int n = size - from;
        System.arraycopy(t, from, t, to, n);
        System.arraycopy(leaf, from, leaf, to, n);
        size = to + n;
    }
}
