package raytracer.geometry;

import raytracer.math.Vec3;

/**
 * Where a secondary ray (shadow or reflection) starts, so that it cannot hit the surface it
 * leaves by rounding error alone (Ray Tracing Gems, chapter 6; pbrt-v4, section 6.8.6).
 *
 * <p>The hit point of {@link SurfacePoint} is recomputed from the surface (projected back onto
 * the sphere or plane, interpolated from the triangle's vertices), so its distance from the true
 * surface is a few ulps of the largest coordinate involved ({@code magnitude}): at most 2 ulps
 * over the property tests of {@code SelfIntersectionProperties}. The new origin is pushed along
 * the normal, to the side the secondary ray leaves by, by {@link #OFFSET_ULPS} ulps of that
 * scale. Behind that margin the intersection tests themselves take over: the sphere treats an
 * origin within the rounding of {@code |f|^2 - r^2} as lying on it, and the triangle test keeps a
 * hit only beyond its error bound on {@code t}, so a ray that starts truly above a surface cannot
 * hit it at any angle. Secondary rays then accept every hit with {@code t > 0}: there is no
 * absolute epsilon anywhere, and the method works at any scale and any distance from the origin.
 *
 * <p>The margin is a relative distance of about 1.4e-14 of the magnitude: invisible at any scale
 * a scene can show (0.016 units on a sphere of radius 1e12), while a fixed epsilon is too large
 * for small scenes and too small for large ones.
 *
 * <p>Stateless; safe to share between threads.
 */
public final class RayOffset {

    /**
     * Distance of the offset, in ulps of the point's magnitude: 32 times the largest error of a
     * hit point measured by the property tests.
     */
    public static final double OFFSET_ULPS = 64;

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
