package raytracer.geometry;

import raytracer.math.Vec3;

/**
 * What shading needs to know about a point where a ray met a surface. Immutable.
 *
 * @param point     the hit point, recomputed from the surface's own description (projected back
 *                  onto the sphere or plane, or interpolated from the triangle's vertices) so that
 *                  its error is a few ulps of {@code magnitude}
 * @param normal    the unit geometric normal, not yet oriented against the ray
 * @param magnitude the largest absolute coordinate that the computation of {@code point} involved;
 *                  secondary rays leave the surface at a distance scaled to it (see {@link RayOffset})
 */
public record SurfacePoint(Vec3 point, Vec3 normal, double magnitude) {
}
