package raytracer.geometry;

/**
 * Where on a {@link Composite} the hit that its {@link Composite#intersect(Ray, double, LeafHit)}
 * reported lies: the leaf (the simple shape within the composite, in its own numbering) and the
 * primitive of that leaf. A scratch record that the caller owns and the composite fills, so that
 * finding a hit allocates nothing. Mutable; one per thread and per level of nesting (the
 * intersectors keep one in their per-thread traversal state), never shared.
 */
public final class LeafHit {

    /** The leaf hit, in the composite's numbering {@code 0 .. leafCount() - 1}. */
    public int leaf;
    /** The primitive of that leaf (a triangle of a mesh; 0 for single shapes). */
    public int primitive;
    /**
     * Scratch space for the crossings of a {@link Csg} found through this record, made on first
     * use: the caller's per-thread record carries it, so that no per-thread lookup is needed on
     * each intersection.
     */
    private Crossings crossings;

    /** Sets both fields. */
    public void set(int leaf, int primitive) {
        this.leaf = leaf;
        this.primitive = primitive;
    }

    /** The scratch crossings that go with this record (see {@link Crossings}). */
    Crossings crossings() {
        Crossings c = crossings;
        if (c == null) {
            c = new Crossings();
            crossings = c;
        }
        return c;
    }
}
