package raytracer.geometry;

import raytracer.math.Transform;
import raytracer.math.Vec3;

/**
 * A circular cylinder between two points, closed by its end discs (a solid) or open (the side
 * alone, not a solid). Immutable; safe to share between threads.
 *
 * <h2>Method</h2>
 * The ray is taken into the cylinder's frame ({@link AxisFrame}: base at the origin, axis along
 * the third coordinate), where the side is {@code x^2 + y^2 = r^2} and the ends are the planes
 * {@code z = 0} and {@code z = h}. The side's quadratic {@code A t^2 + 2 B t + C} is solved as the
 * sphere's is: the discriminant {@code A (r^2 - |O - (B/A) D|^2)} from the distance of the line to
 * the axis (no cancellation for a thin or distant cylinder), {@code C = (|O| - r)(|O| + r)}, and
 * the stable pair of roots {@code q / A, C / q}. An origin within the rounding of {@code C} lies on
 * the side, and the root at the origin is 0.
 *
 * <p>The closed cylinder is the intersection of two convex sets, the infinite cylinder and the
 * slab between the end planes: the line's interval is the intersection of their two intervals,
 * whose ends are the crossings; no per-hit test decides inside or outside, so a ray through the
 * rim enters through the side or the end, never through neither. A ray parallel to the axis
 * ({@code A = 0}) is inside the infinite cylinder when {@code |O| < r} and inside the slab when
 * {@code 0 <= z < h} (the box's rule); no NaN can arise. The open cylinder reports each root of
 * the side whose height lies in {@code [0, h]}.
 *
 * <p>The slab, the choice of faces and the end discs are those of every {@link AxialQuadric}.
 *
 * <p>Hit points are projected back onto the surface (radially onto the side, along the axis onto
 * an end, then clamped to it); normals point out (the end discs along {@code -+ axis}).
 */
public final class Cylinder extends AxialQuadric {

    /** Bound on the rounding of {@code C}, relative to {@code |f| (|O| + r)}: see the sphere's {@link Sphere#C_ROUNDING}. */
    static final double C_ROUNDING = 0x1p-49;

    private final double radius, r2;

    public Cylinder(Vec3 base, Vec3 cap, double radius, boolean open) {
        super(base, cap, checkedLength(base, cap, radius), open, radius);
        this.radius = radius;
        this.r2 = radius * radius;
    }

    /** The distance from base to cap, after the checks of the arguments; throws on a bad one. */
    private static double checkedLength(Vec3 base, Vec3 cap, double radius) {
        if (!base.isFinite() || !cap.isFinite() || !GeometryRange.contains(base) || !GeometryRange.contains(cap)) {
            throw new IllegalArgumentException("cylinder base and cap must be finite and not exceed "
                    + GeometryRange.MAX + " in magnitude");
        }
        if (!(radius > 0) || !GeometryRange.contains(radius)) {
            throw new IllegalArgumentException("cylinder radius must be positive and not exceed " + GeometryRange.MAX
                    + ": " + radius);
        }
        double length = cap.minus(base).length();
        if (!(length > 0) || !Double.isFinite(length)) {
            throw new IllegalArgumentException("cylinder base and cap must be distinct points");
        }
        return length;
    }

    /**
     * The cylinder moved by {@code t}: exactly (its points mapped, its radius scaled) when
     * {@code t} is a similarity, through a {@link Transformed} otherwise.
     */
    public static Shape of(Vec3 base, Vec3 cap, double radius, boolean open, Transform t) {
        double k = t.uniformScale();
        if (Double.isNaN(k)) {
            return new Transformed(new Cylinder(base, cap, radius, open), t);
        }
        return new Cylinder(t.point(base), t.point(cap), radius * k, open);
    }

    public double radius() {
        return radius;
    }

    /**
     * The side's two roots, in order: {@link #MISS} when the line misses the infinite cylinder,
     * {@link #EVERYWHERE} when it is parallel to the axis and inside it (no roots), else
     * {@link #BETWEEN}.
     */
    @Override
    double side(double ox, double oy, double oz, double dx, double dy, double dz, int mode, double arg,
                Crossings out) {
        double a = dx * dx + dy * dy;
        double olen = Math.sqrt(ox * ox + oy * oy);
        if (a == 0) {
            return end(olen < radius ? EVERYWHERE : MISS, 0, 0, oz, dz, mode, arg, out);
        }
        double b = ox * dx + oy * dy;
        double k = b / a;
        double lx = ox - k * dx, ly = oy - k * dy;
        double disc = r2 - (lx * lx + ly * ly);
        if (Double.isNaN(disc)) { // a direction within underflow of the axis: parallel
            return end(olen < radius ? EVERYWHERE : MISS, 0, 0, oz, dz, mode, arg, out);
        }
        if (!(disc >= 0)) {
            return end(MISS, 0, 0, oz, dz, mode, arg, out);
        }
        double c = (olen - radius) * (olen + radius);
        double q = -(b + Math.copySign(Math.sqrt(a * disc), b));
        double f = Math.sqrt(ox * ox + oy * oy + oz * oz);
        double t0 = Math.abs(c) <= C_ROUNDING * f * (olen + radius) || q == 0 ? 0 : c / q;
        double t1 = q / a;
        if (!Double.isFinite(t1)) { // nearly parallel: the far root lies beyond any double
            return end(olen < radius ? EVERYWHERE : MISS, 0, 0, oz, dz, mode, arg, out);
        }
        return end(BETWEEN, Math.min(t0, t1), Math.max(t0, t1), oz, dz, mode, arg, out);
    }

    @Override
    SurfacePoint sidePoint(double x, double y, double z, double rho) {
        double nx = rho > 0 ? x / rho : 1, ny = rho > 0 ? y / rho : 0;
        double zc = z < 0 ? 0 : z > h ? h : z;
        return new SurfacePoint(frame.pointOut(radius * nx, radius * ny, zc), frame.directionOut(nx, ny, 0),
                magnitude);
    }

    @Override
    double endRadius(int face) {
        return radius;
    }

    @Override
    public String toString() {
        return "Cylinder[base=" + base + ", cap=" + cap + ", radius=" + radius + (open ? ", open" : "") + "]";
    }
}
