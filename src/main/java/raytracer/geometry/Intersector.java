package raytracer.geometry;

/**
 * Finds what a ray hits among a scene's shapes. This is the one interface between shading and
 * geometry: the plain {@link ShapeList} and an acceleration structure are interchangeable
 * behind it. Implementations are immutable and safe to share between threads.
 */
public interface Intersector {

    /** The nearest hit with {@code 0 < t < tMax}, or {@code null} when the ray hits nothing. */
    Hit closestHit(Ray ray, double tMax);

    /** Whether anything lies on the ray with {@code 0 < t < tMax}; may stop at the first hit found. */
    boolean occluded(Ray ray, double tMax);
}
