package raytracer.geometry;

import raytracer.math.Vec3;

/**
 * What shading needs to know about a point where a ray met a surface. Immutable.
 *
 * @param point         the hit point, recomputed from the surface's own description (projected
 *                      back onto the sphere or plane, or interpolated from the triangle's vertices)
 *                      so that its error is a few ulps of {@code magnitude}
 * @param normal        the unit geometric normal, not yet oriented against the ray; secondary rays
 *                      leave the surface on one of its sides (see {@link RayOffset})
 * @param magnitude     the largest absolute coordinate that the computation of {@code point}
 *                      involved; secondary rays leave the surface at a distance scaled to it
 * @param shadingNormal the unit normal the shading formula uses: the geometric normal itself for
 *                      every shape except a mesh with smooth (interpolated vertex) normals; not
 *                      oriented either, and not necessarily on the same side as {@code normal}
 */
public record SurfacePoint(Vec3 point, Vec3 normal, double magnitude, Vec3 shadingNormal) {

    /** A point whose shading normal is its geometric normal. */
    public SurfacePoint(Vec3 point, Vec3 normal, double magnitude) {
        this(point, normal, magnitude, normal);
    }

    /**
     * Whether the shading normal was given apart from the geometric one (smooth normals): a test
     * of identity, which the three-argument constructor makes false.
     */
    public boolean isSmooth() {
        return shadingNormal != normal;
    }
}
