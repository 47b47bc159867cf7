package raytracer.geometry;

import raytracer.math.Vec3;

/**
 * A single triangle. Immutable; safe to share between threads.
 *
 * <p>The intersection is the watertight test of Woop, Benthin and Wald (JCGT 2(1), 2013): the
 * vertices are translated to the ray origin and sheared so that the ray runs along +z, then the
 * three 2D edge functions decide inside or outside. An edge shared by two triangles is evaluated
 * from the same transformed vertices in both, so its edge function is exactly negated in the
 * other triangle: no ray slips between them, whatever the rounding.
 */
public final class Triangle implements Shape {

    /**
     * Smallest accepted ratio {@code |e1 x e2| / (|e1| |e2|)}, the sine of the triangle's smallest
     * angle at vertex 0. Below it the three points are collinear to within rounding and the
     * triangle has no well-defined normal. A needle of aspect ratio 1e6 has a sine near 1e-6.
     */
    public static final double MIN_SINE = 0x1p-40;

    private final Vec3 v0, v1, v2, normal;
    private final double magnitude;

    public Triangle(Vec3 v0, Vec3 v1, Vec3 v2) {
        if (!v0.isFinite() || !v1.isFinite() || !v2.isFinite()) {
            throw new IllegalArgumentException("triangle vertices must be finite");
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
     * The unit normal {@code (v1 - v0) x (v2 - v0)} normalised, or {@code null} when the triangle is
     * degenerate (see {@link #MIN_SINE}).
     */
    public static Vec3 checkedNormal(Vec3 v0, Vec3 v1, Vec3 v2) {
        Vec3 e1 = v1.minus(v0), e2 = v2.minus(v0);
        double l1 = e1.length(), l2 = e2.length();
        if (!(l1 > 0) || !(l2 > 0) || !Double.isFinite(l1) || !Double.isFinite(l2)) {
            return null;
        }
        // Cross product of the unit edges: no overflow or underflow whatever the triangle's size.
        Vec3 c = e1.times(1 / l1).cross(e2.times(1 / l2));
        double s = c.length();
        if (!(s > MIN_SINE)) {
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
