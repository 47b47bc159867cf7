package raytracer.geometry;

import raytracer.math.Vec3;

/**
 * An infinite plane through a point, with a unit normal. Immutable; safe to share.
 *
 * <p>A ray parallel to the plane (including one lying in it) never hits it: the test is an
 * exact comparison of {@code n.d} with zero, so no NaN or infinite parameter can come out.
 *
 * <p>As a solid (in constructive solid geometry) a plane is the half-space opposite its normal,
 * {@code (p - point).n < 0}, as in POV-Ray; its normal points out of it. A line lying in the plane
 * counts as outside.
 */
public final class Plane implements Shape {

    private final Vec3 point;
    private final Vec3 normal;
    private final double magnitude;

    /** @param normal any non-zero direction; it is normalised */
    public Plane(Vec3 point, Vec3 normal) {
        if (!point.isFinite()) {
            throw new IllegalArgumentException("plane point must be finite: " + point);
        }
        if (!GeometryRange.contains(point)) {
            throw new IllegalArgumentException("plane point must not exceed " + GeometryRange.MAX + " in magnitude");
        }
        if (!normal.isFinite() || normal.isZero()) {
            throw new IllegalArgumentException("plane normal must be a non-zero finite vector: " + normal);
        }
        this.point = point;
        this.normal = normal.normalized();
        this.magnitude = point.maxAbs();
    }

    public Vec3 point() {
        return point;
    }

    public Vec3 normal() {
        return normal;
    }

    @Override
    public double intersect(Ray ray, double tMax, int primitive) {
        double denom = normal.x() * ray.dx + normal.y() * ray.dy + normal.z() * ray.dz;
        if (denom == 0) {
            return Double.POSITIVE_INFINITY;
        }
        double num = (point.x() - ray.ox) * normal.x() + (point.y() - ray.oy) * normal.y()
                + (point.z() - ray.oz) * normal.z();
        double t = num / denom;
        return t > 0 && t < tMax ? t : Double.POSITIVE_INFINITY;
    }

    @Override
    public boolean isSolid() {
        return true;
    }

    @Override
    public boolean crossings(Ray ray, Crossings out) {
        double denom = normal.x() * ray.dx + normal.y() * ray.dy + normal.z() * ray.dz;
        double num = (point.x() - ray.ox) * normal.x() + (point.y() - ray.oy) * normal.y()
                + (point.z() - ray.oz) * normal.z();
        if (denom == 0) {
            return num > 0; // parallel: inside all along when the origin is below the plane
        }
        out.add(num == 0 ? 0 : num / denom, 0);
        return denom > 0; // moving toward +n: the line comes from inside
    }

    @Override
    public SurfacePoint surfaceAt(Ray ray, double t, int primitive) {
        Vec3 p = ray.at(t);
        // Project the point back onto the plane: removes the error that t carries along the normal.
        double h = p.minus(point).dot(normal);
        p = p.minus(normal.times(h));
        return new SurfacePoint(p, normal, magnitude);
    }

    @Override
    public Aabb bounds(int primitive) {
        return Aabb.UNBOUNDED;
    }

    @Override
    public String toString() {
        return "Plane[point=" + point + ", normal=" + normal + "]";
    }
}
