package raytracer.geometry;

import raytracer.math.Vec3;

/**
 * A single triangle. Immutable; safe to share between threads.
 *
 * <p>The intersection is the watertight test of Woop, Benthin and Wald (JCGT 2(1), 2013): the
 * vertices are translated to the ray origin and sheared so that the ray runs along +z, then the
 * three 2D edge functions decide inside or outside, with exact signs and a consistent rule for
 * rays exactly on an edge: a ray never slips between two triangles that share an edge or a
 * vertex, and never hits both (see {@link Watertight}).
 *
 * <p>The hit point is interpolated from the vertices rather than taken as {@code o + t d}, so
 * that its error is a few ulps of the vertices' magnitude whatever the ray's length.
 */
public final class Triangle implements Shape {

    /**
     * Smallest accepted sine of the triangle's largest angle. The normal is computed as the cross
     * product of the two unit edges that meet at that angle, whose rounding error is a few ulps;
     * the normal's direction is then known to {@code u / sine} radians ({@code u = 2^-53}). Below
     * {@code 2^-40} (a direction error above {@code 2^-13} rad) the three points are collinear to
     * within rounding and the triangle is rejected as degenerate. The test is the same whatever
     * the order of the vertices, and needles pass easily: an isosceles needle of aspect ratio
     * 1e6 has a largest angle near 90 degrees, a flat sliver of the same aspect ratio a sine near
     * 4e-6.
     */
    public static final double MIN_SINE = 0x1p-40;

    private final Vec3 v0, v1, v2, normal;
    private final double magnitude;

    public Triangle(Vec3 v0, Vec3 v1, Vec3 v2) {
        if (!v0.isFinite() || !v1.isFinite() || !v2.isFinite()) {
            throw new IllegalArgumentException("triangle vertices must be finite");
        }
        if (!GeometryRange.contains(v0) || !GeometryRange.contains(v1) || !GeometryRange.contains(v2)) {
            throw new IllegalArgumentException("triangle vertices must not exceed " + GeometryRange.MAX
                    + " in magnitude");
        }
        Vec3 n = checkedNormal(v0, v1, v2);
        if (n == null) {
            throw new IllegalArgumentException("degenerate triangle: its vertices are collinear or coincide");
        }
        this.v0 = v0;
        this.v1 = v1;
        this.v2 = v2;
        this.normal = n;
        this.magnitude = Math.max(v0.maxAbs(), Math.max(v1.maxAbs(), v2.maxAbs()));
    }

    /**
     * The unit normal, oriented as {@code (v1 - v0) x (v2 - v0)}, or {@code null} when the
     * triangle is degenerate: a vertex is not finite, two coincide, or the sine of the largest
     * angle is not above {@link #MIN_SINE}.
     */
    public static Vec3 checkedNormal(Vec3 v0, Vec3 v1, Vec3 v2) {
        // The edges in cyclic order; the cross product of two consecutive ones has the orientation
        // of (v1 - v0) x (v2 - v0).
        Vec3 e0 = v1.minus(v0), e1 = v2.minus(v1), e2 = v0.minus(v2);
        double l0 = e0.length(), l1 = e1.length(), l2 = e2.length();
        if (!(l0 > 0 && l1 > 0 && l2 > 0) || !Double.isFinite(l0) || !Double.isFinite(l1) || !Double.isFinite(l2)) {
            return null;
        }
        // The largest angle lies between the two edges other than the longest one.
        Vec3 p, q;
        double lp, lq;
        if (l0 >= l1 && l0 >= l2) {
            p = e1; lp = l1; q = e2; lq = l2;
        } else if (l1 >= l2) {
            p = e2; lp = l2; q = e0; lq = l0;
        } else {
            p = e0; lp = l0; q = e1; lq = l1;
        }
        // Cross product of the unit edges: no overflow or underflow whatever the triangle's size.
        Vec3 c = p.times(1 / lp).cross(q.times(1 / lq));
        if (!(c.length() > MIN_SINE)) {
            return null;
        }
        return c.normalized();
    }

    public Vec3 v0() {
        return v0;
    }

    public Vec3 v1() {
        return v1;
    }

    public Vec3 v2() {
        return v2;
    }

    public Vec3 normal() {
        return normal;
    }

    @Override
    public double intersect(Ray ray, double tMax, int primitive) {
        return Watertight.intersect(ray, tMax,
                v0.x(), v0.y(), v0.z(), v1.x(), v1.y(), v1.z(), v2.x(), v2.y(), v2.z());
    }

    @Override
    public SurfacePoint surfaceAt(Ray ray, double t, int primitive) {
        double[] b = Watertight.barycentrics(ray,
                v0.x(), v0.y(), v0.z(), v1.x(), v1.y(), v1.z(), v2.x(), v2.y(), v2.z());
        Vec3 p = new Vec3(
                b[0] * v0.x() + b[1] * v1.x() + b[2] * v2.x(),
                b[0] * v0.y() + b[1] * v1.y() + b[2] * v2.y(),
                b[0] * v0.z() + b[1] * v1.z() + b[2] * v2.z());
        return new SurfacePoint(p, normal, magnitude);
    }

    @Override
    public Aabb bounds(int primitive) {
        return Aabb.of(v0, v1, v2);
    }

    @Override
    public String toString() {
        return "Triangle[" + v0 + ", " + v1 + ", " + v2 + "]";
    }
}
