package raytracer.geometry;

import raytracer.math.Vec3;

/**
 * Where a secondary ray (shadow or reflection) starts, so that it cannot hit the surface it
 * leaves by rounding error alone (Ray Tracing Gems, chapter 6; pbrt-v4, section 6.8.6).
 *
 * <p>The hit point of {@link SurfacePoint} is recomputed from the surface (projected back onto
 * the sphere or plane, interpolated from the triangle's vertices), so its distance from the true
 * surface is a few ulps of the largest coordinate involved ({@code magnitude}): at most about 3
 * by the rounding analysis (a sphere: the sum {@code c + r n}; a triangle: the barycentric
 * weights, whose sum is 1 to 3 ulps), and at most 1.8 over the property tests of
 * {@code SelfIntersectionProperties}. The new origin is pushed along the normal, to the side the
 * secondary ray leaves by, by {@link #OFFSET_ULPS} ulps of that scale: four times the worst
 * case plus the rounding of the new origin itself, so that the origin lies strictly on the side
 * it leaves by. Beyond that the intersection tests take over: the sphere treats an origin within
 * the rounding of {@code |f|^2 - r^2} as lying on it, the triangle test keeps a hit only beyond
 * its error bound on {@code t}, and the plane's {@code (p - o).n} has an error below one ulp, so
 * a ray that starts above a surface cannot hit it at any angle. Secondary rays then accept every
 * hit with {@code t > 0}: there is no absolute epsilon anywhere, and the method works at any
 * scale and any distance from the origin.
 *
 * <p>The margin is a relative distance of about 3.6e-15 of the magnitude: invisible at any scale
 * a scene can show (4e-3 units for a scene 1e12 from the origin), while a fixed epsilon is too
 * large for small scenes and too small for large ones.
 *
 * <p>Stateless; safe to share between threads.
 */
public final class RayOffset {

    /** Distance of the offset, in ulps of the point's magnitude (see the class comment). */
    public static final double OFFSET_ULPS = 16;

    private RayOffset() {
    }

    /**
     * The origin of a ray leaving {@code surface} on the side that {@code side} (a unit normal)
     * points to.
     */
    public static Vec3 origin(SurfacePoint surface, Vec3 side) {
        Vec3 p = surface.point();
        double eps = distance(surface);
        return new Vec3(p.x() + eps * side.x(), p.y() + eps * side.y(), p.z() + eps * side.z());
    }

    /**
     * The length of the offset at {@code surface}: {@link #origin} is the point plus this times
     * the unit normal, component by component (for callers that keep the normal in local
     * variables).
     */
    public static double distance(SurfacePoint surface) {
        double scale = Math.max(surface.point().maxAbs(), surface.magnitude());
        return OFFSET_ULPS * Math.ulp(Math.max(scale, Double.MIN_NORMAL));
    }
}
