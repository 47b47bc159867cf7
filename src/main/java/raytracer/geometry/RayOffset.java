package raytracer.geometry;

import raytracer.math.Vec3;

/**
 * Where a secondary ray (shadow or reflection) starts, so that it cannot hit the surface it
 * leaves by rounding error alone.
 *
 * <p>The hit point of {@link SurfacePoint} is within a few ulps of the true surface, measured at
 * the scale of the largest coordinate involved ({@code magnitude}). The new origin is pushed
 * along the normal, to the side the secondary ray leaves by, by {@link #OFFSET_ULPS} ulps of that
 * scale: well beyond the error of the point and of the intersection tests that start there
 * (each under ten ulps), and yet a relative distance of about 2e-13, far below any feature a
 * scene can show. Secondary rays then accept every hit with {@code t > 0}: there is no
 * absolute epsilon anywhere, so the method works at any scale and any distance from the origin
 * (Ray Tracing Gems, chapter 6; pbrt-v4, section 6.8.6).
 *
 * <p>Stateless; safe to share between threads.
 */
public final class RayOffset {

    /** Distance of the offset, in ulps of the point's magnitude. */
    public static final double OFFSET_ULPS = 1024;

    private RayOffset() {
    }

    /**
     * The origin of a ray leaving {@code surface} on the side that {@code side} (a unit normal)
     * points to.
     */
    public static Vec3 origin(SurfacePoint surface, Vec3 side) {
        Vec3 p = surface.point();
        double scale = Math.max(p.maxAbs(), surface.magnitude());
        double eps = OFFSET_ULPS * Math.ulp(Math.max(scale, Double.MIN_NORMAL));
        return new Vec3(p.x() + eps * side.x(), p.y() + eps * side.y(), p.z() + eps * side.z());
    }
}
