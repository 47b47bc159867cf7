package raytracer.geometry;

/**
 * A surface that rays can hit. A shape is made of one or more primitives: a sphere, a plane or a
 * triangle is a single primitive (index 0); a triangle mesh has one primitive per triangle, so
 * that an acceleration structure can hold the triangles of a mesh individually while the mesh
 * keeps its data in flat arrays.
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
}
