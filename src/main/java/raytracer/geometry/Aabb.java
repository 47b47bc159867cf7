package raytracer.geometry;

import raytracer.math.Vec3;

/**
 * An axis-aligned bounding box. Immutable. A shape without bounds (an infinite plane) reports
 * {@link #UNBOUNDED}, whose corners are infinite.
 */
public record Aabb(Vec3 min, Vec3 max) {

    public static final Aabb UNBOUNDED = new Aabb(
            new Vec3(Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY),
            new Vec3(Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY));

    public boolean isBounded() {
        return min.isFinite() && max.isFinite();
    }

    public static Aabb of(Vec3... points) {
        double x0 = Double.POSITIVE_INFINITY, y0 = x0, z0 = x0;
        double x1 = Double.NEGATIVE_INFINITY, y1 = x1, z1 = x1;
        for (Vec3 p : points) {
            x0 = Math.min(x0, p.x());
            y0 = Math.min(y0, p.y());
            z0 = Math.min(z0, p.z());
            x1 = Math.max(x1, p.x());
            y1 = Math.max(y1, p.y());
            z1 = Math.max(z1, p.z());
        }
        return new Aabb(new Vec3(x0, y0, z0), new Vec3(x1, y1, z1));
    }

    /**
     * The common part of two boxes; when they do not overlap, the empty box at the point
     * {@code min} of this one (a box of zero size that no ray can enter beyond that point).
     */
    public Aabb intersection(Aabb o) {
        Vec3 lo = new Vec3(Math.max(min.x(), o.min.x()), Math.max(min.y(), o.min.y()), Math.max(min.z(), o.min.z()));
        Vec3 hi = new Vec3(Math.min(max.x(), o.max.x()), Math.min(max.y(), o.max.y()), Math.min(max.z(), o.max.z()));
        if (!(lo.x() <= hi.x() && lo.y() <= hi.y() && lo.z() <= hi.z())) {
            return new Aabb(isBounded() ? min : o.min, isBounded() ? min : o.min);
        }
        return new Aabb(lo, hi);
    }

    /** The largest absolute coordinate of the corners. */
    public double magnitude() {
        return Math.max(min.maxAbs(), max.maxAbs());
    }

    public Aabb union(Aabb o) {
        return new Aabb(
                new Vec3(Math.min(min.x(), o.min.x()), Math.min(min.y(), o.min.y()), Math.min(min.z(), o.min.z())),
                new Vec3(Math.max(max.x(), o.max.x()), Math.max(max.y(), o.max.y()), Math.max(max.z(), o.max.z())));
    }
}
