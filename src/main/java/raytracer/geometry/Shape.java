package raytracer.geometry;

/**
 * A surface that rays can hit. A shape is made of one or more primitives: a sphere, a plane or a
 * triangle is a single primitive (index 0); a triangle mesh has one primitive per triangle, so
 * that an acceleration structure can hold the triangles of a mesh individually while the mesh
 * keeps its data in flat arrays.
 *
 * <p>A shape that encloses a volume is a <em>solid</em> ({@link #isSolid}): a sphere, a box, a
 * closed cylinder or cone, a torus, a plane (the half-space opposite its normal), and any
 * constructive solid geometry of solids. Solids report every crossing of a line with their
 * surface ({@link #crossings}), which is what constructive solid geometry combines. The geometric
 * normal of a solid ({@link SurfacePoint#normal()}) points out of it.
 *
 * <p>Implementations are immutable, validated at construction, and safe to share between threads.
 */
public interface Shape {

    /** Number of primitives; at least 1. */
    default int primitiveCount() {
        return 1;
    }

    /**
     * The smallest {@code t} with {@code 0 < t < tMax} at which the ray meets primitive
     * {@code primitive}, or {@link Double#POSITIVE_INFINITY} when there is none. Never NaN.
     */
    double intersect(Ray ray, double tMax, int primitive);

    /** The surface at a hit that {@link #intersect} reported. */
    SurfacePoint surfaceAt(Ray ray, double t, int primitive);

    /** Bounds of one primitive; {@link Aabb#UNBOUNDED} for an infinite surface. */
    Aabb bounds(int primitive);

    /** Whether the shape encloses a volume, so that {@link #crossings} is defined. */
    default boolean isSolid() {
        return false;
    }

    /**
     * For a solid: appends to {@code out}, in increasing order, every {@code t} (of the whole line
     * {@code o + t d}, negative ones included) at which the line crosses the surface, with the leaf
     * crossed (0 for a single shape; a leaf of a {@link Composite} otherwise), and returns whether
     * the line is inside the solid before its first crossing ({@code t -> -infinity}: only for
     * unbounded solids). Each crossing toggles inside and outside; a tangent line crosses twice
     * at one {@code t}. A crossing at the ray's origin (an origin on the surface, to within the
     * rounding of the test) is reported at {@code t = 0} exactly.
     *
     * @throws UnsupportedOperationException if the shape is not a solid
     */
    default boolean crossings(Ray ray, Crossings out) {
        throw new UnsupportedOperationException(this + " is not a solid");
    }
}
