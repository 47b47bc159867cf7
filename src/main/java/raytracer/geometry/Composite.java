package raytracer.geometry;

/**
 * A shape made of other shapes, whose hits say which of them was hit: a constructive solid
 * geometry node ({@link Csg}), a shape seen through a transform ({@link Transformed}), or an
 * acceleration structure over a group of shapes (the BVH), which an instance places in the scene
 * through a transform. A composite is one primitive of an enclosing structure; the simple shapes
 * it is made of are its <em>leaves</em>, numbered {@code 0 .. leafCount() - 1} in a fixed order
 * (depth first, children in their given order), and a hit names its leaf and the primitive of
 * that leaf, so that {@link #surfaceAt(Ray, double, int, int)} finds the surface without
 * intersecting again.
 *
 * <p>Implementations are immutable and safe to share between threads; a composite may be shared
 * by several enclosing shapes (instances share one group).
 */
public interface Composite extends Shape {

    /** Number of leaves; at least 1. */
    int leafCount();

    /**
     * The smallest {@code t} with {@code 0 < t < tMax} at which the ray meets the composite, or
     * {@link Double#POSITIVE_INFINITY}; when there is one, {@code where} is set to its leaf and
     * primitive (and is left in an unspecified state otherwise). Never NaN.
     */
    double intersect(Ray ray, double tMax, LeafHit where);

    /** Whether anything of the composite lies on the ray with {@code 0 < t < tMax}. */
    default boolean occluded(Ray ray, double tMax) {
        return intersect(ray, tMax, 0) < tMax;
    }

    /** The surface at a hit that {@link #intersect(Ray, double, LeafHit)} reported on leaf {@code leaf}. */
    SurfacePoint surfaceAt(Ray ray, double t, int leaf, int primitive);

    /** A composite is a single primitive of whatever holds it. */
    @Override
    default int primitiveCount() {
        return 1;
    }

    @Override
    default double intersect(Ray ray, double tMax, int primitive) {
        return intersect(ray, tMax, new LeafHit());
    }

    /**
     * The surface at {@code t} without the leaf: found by intersecting again. Correct but slower
     * than {@link #surfaceAt(Ray, double, int, int)}, which the renderer uses.
     */
    @Override
    default SurfacePoint surfaceAt(Ray ray, double t, int primitive) {
        LeafHit where = new LeafHit();
        // A little beyond t: a composite behind a transform finds t again only to its rounding.
        double found = intersect(ray, t + 64 * Math.ulp(t), where);
        if (found == Double.POSITIVE_INFINITY) {
            throw new IllegalArgumentException("no hit at t = " + t + " on " + this);
        }
        return surfaceAt(ray, t, where.leaf, where.primitive);
    }
}
