package raytracer.geometry;

import raytracer.math.Vec3;

/**
 * A sphere. Immutable; safe to share between threads.
 *
 * <p>The intersection is the numerically careful form of Ray Tracing Gems, chapter 7: the
 * discriminant is computed from the ray's distance to the centre ({@code r^2 - |f - (f.d)d|^2})
 * rather than as {@code b^2 - 4ac}, which cancels catastrophically for small or distant spheres;
 * {@code c = |f|^2 - r^2} is computed as {@code (|f| - r)(|f| + r)}; and the two roots come from
 * the stable pair {@code q}, {@code c/q}, so that neither is the difference of nearly equal
 * numbers.
 *
 * <p>A ray whose origin lies on the surface (to within the rounding error of {@code c}) has the
 * origin itself as one root; that root is never reported, so a ray leaving the surface outward
 * hits nothing and one leaving it inward hits the far side. A ray starting inside hits the far
 * side; a tangent ray hits at the tangent point or misses, and no input gives NaN.
 */
public final class Sphere implements Shape {

    /**
     * Bound on the rounding error of {@code c = (|f| - r)(|f| + r)}, relative to
     * {@code |f| (|f| + r)}: the computed {@code |f|} carries at most 3.5 ulps (the subtraction
     * {@code f = o - centre}, the squares, the sum and the square root), which gives an error of
     * {@code c} below {@code 3.5 u |f| (|f| + r) + 6.5 u |c|} with {@code u = 2^-53}; 16 u covers
     * both terms with room to spare. A ray origin within about {@code 16 u r} (8 ulps of the
     * radius) of the surface is therefore treated as lying on it.
     */
    static final double C_ROUNDING = 0x1p-49;

    private final Vec3 center;
    private final double radius;
    private final double cx, cy, cz, r2, magnitude;

    public Sphere(Vec3 center, double radius) {
        if (!center.isFinite()) {
            throw new IllegalArgumentException("sphere centre must be finite: " + center);
        }
        if (!(radius > 0) || !Double.isFinite(radius)) {
            throw new IllegalArgumentException("sphere radius must be a positive finite number: " + radius);
        }
        if (!GeometryRange.contains(center) || !GeometryRange.contains(radius)) {
            throw new IllegalArgumentException("sphere centre and radius must not exceed " + GeometryRange.MAX
                    + " in magnitude");
        }
        this.center = center;
        this.radius = radius;
        this.cx = center.x();
        this.cy = center.y();
        this.cz = center.z();
        this.r2 = radius * radius;
        this.magnitude = center.maxAbs() + radius;
    }

    public Vec3 center() {
        return center;
    }

    public double radius() {
        return radius;
    }

    @Override
    public double intersect(Ray ray, double tMax, int primitive) {
        double fx = ray.ox - cx, fy = ray.oy - cy, fz = ray.oz - cz;
        double b = fx * ray.dx + fy * ray.dy + fz * ray.dz; // f.d, half the textbook b
        double lx = fx - b * ray.dx, ly = fy - b * ray.dy, lz = fz - b * ray.dz;
        double disc = r2 - (lx * lx + ly * ly + lz * lz); // r^2 - (distance from centre to line)^2
        if (!(disc >= 0)) {
            return Double.POSITIVE_INFINITY;
        }
        double flen = Math.sqrt(fx * fx + fy * fy + fz * fz);
        double c = (flen - radius) * (flen + radius);
        // q is the root of larger magnitude, -b - sign(b) sqrt(disc): a sum of two terms of one sign.
        double q = -(b + Math.copySign(Math.sqrt(disc), b));
        if (Math.abs(c) <= C_ROUNDING * flen * (flen + radius)) {
            // The origin lies on the surface as far as rounding can tell (|c| is within its error
            // bound). The small root c/q is then the origin itself, whatever sign rounding gave
            // it: a ray leaving the surface outward has no hit, one leaving it inward meets the
            // far side at q.
            return q > 0 && q < tMax ? q : Double.POSITIVE_INFINITY;
        }
        double t0 = c / q, t1 = q;
        double near = Math.min(t0, t1), far = Math.max(t0, t1);
        if (near > 0 && near < tMax) {
            return near;
        }
        if (far > 0 && far < tMax) {
            return far;
        }
        return Double.POSITIVE_INFINITY; // also for NaN, should an origin far out of range overflow
    }

    @Override
    public boolean isSolid() {
        return true;
    }

    /**
     * Both roots of the quadratic, by the same computation as {@link #intersect}; an origin on the
     * surface (the same test) gives the root 0 exactly, and the far side.
     */
    @Override
    public boolean crossings(Ray ray, Crossings out) {
        double fx = ray.ox - cx, fy = ray.oy - cy, fz = ray.oz - cz;
        double b = fx * ray.dx + fy * ray.dy + fz * ray.dz;
        double lx = fx - b * ray.dx, ly = fy - b * ray.dy, lz = fz - b * ray.dz;
        double disc = r2 - (lx * lx + ly * ly + lz * lz);
        if (!(disc >= 0)) {
            return false;
        }
        double flen = Math.sqrt(fx * fx + fy * fy + fz * fz);
        double c = (flen - radius) * (flen + radius);
        double q = -(b + Math.copySign(Math.sqrt(disc), b));
        double t0 = Math.abs(c) <= C_ROUNDING * flen * (flen + radius) ? 0 : c / q;
        if (!Double.isFinite(t0) || !Double.isFinite(q)) {
            return false;
        }
        out.add(Math.min(t0, q), 0);
        out.add(Math.max(t0, q), 0);
        return false;
    }

    @Override
    public SurfacePoint surfaceAt(Ray ray, double t, int primitive) {
        // Offset from the centre computed directly, then projected back onto the sphere.
        Vec3 n = new Vec3(ray.ox - cx + t * ray.dx, ray.oy - cy + t * ray.dy, ray.oz - cz + t * ray.dz).normalized();
        Vec3 p = new Vec3(cx + radius * n.x(), cy + radius * n.y(), cz + radius * n.z());
        return new SurfacePoint(p, n, magnitude);
    }

    @Override
    public Aabb bounds(int primitive) {
        Vec3 r = new Vec3(radius, radius, radius);
        return new Aabb(center.minus(r), center.plus(r));
    }

    @Override
    public String toString() {
        return "Sphere[center=" + center + ", radius=" + radius + "]";
    }
}
