package raytracer.geometry;

import raytracer.math.Transform;
import raytracer.math.Vec3;

/**
 * A truncated circular cone (a frustum) between two points, with a radius at each end (one of
 * them may be 0: an apex), closed by its end discs (a solid) or open (the side alone). Immutable;
 * safe to share between threads.
 *
 * <h2>Method</h2>
 * In the cone's frame ({@link AxisFrame}: base at the origin, axis along the third coordinate)
 * the side lies on the quadric {@code x^2 + y^2 = (r0 + k z)^2}, {@code k = (r1 - r0) / h},
 * between {@code z = 0} and {@code z = h}. Before the quadratic {@code A t^2 + 2 B t + C} is
 * formed, the ray's origin is moved along the ray to the point nearest the cone's middle (its
 * parameter added back to the roots afterwards): otherwise {@code B^2} and {@code AC} of a distant
 * cone are both of the size of the squared distance and their difference, of the size of the
 * cone, is lost. The discriminant {@code B^2 - AC} is then computed with Kahan's fused
 * multiply-add difference ({@link Watertight#exactDifference}), exact to 2 ulps of its computed
 * coefficients, and the roots are the stable pair {@code q / A, C / q}, which also stays right as
 * {@code A} goes to 0 (a ray parallel to a generator: one root, {@code -C / 2B}).
 *
 * <p>An origin on the side to within the rounding of {@code C} (evaluated at the real origin)
 * gives the root 0, as for the sphere. The closed cone is convex: the line's interval is the
 * quadric's interval (between the roots when {@code A > 0}; the part of the two outer rays that
 * meets the slab when {@code A < 0}, the line then passing through both nappes) intersected with
 * the slab between the end planes, as for the cylinder.
 *
 * <p>The slab, the choice of faces and the end discs are those of every {@link AxialQuadric}.
 *
 * <p>At the apex the side's normal is undefined: a hit there takes the axis, outward. Hit points
 * are projected onto the side (in the plane through the axis, onto the generating segment) or
 * onto an end disc; normals point out.
 */
public final class Cone extends AxialQuadric {

    static final double C_ROUNDING = 0x1p-49;

    private final double r0, r1, k;
    /** Unit normal of the side in the frame's (radial, axial) plane: {@code (1, -k) / sqrt(1 + k^2)}. */
    private final double nr, nz;

    public Cone(Vec3 base, double baseRadius, Vec3 cap, double capRadius, boolean open) {
        super(base, cap, checkedLength(base, baseRadius, cap, capRadius), open, Math.max(baseRadius, capRadius));
        this.r0 = baseRadius;
        this.r1 = capRadius;
        this.k = (capRadius - baseRadius) / h;
        double l = Math.sqrt(1 + k * k);
        this.nr = 1 / l;
        this.nz = -k / l;
    }

    /** The distance from base to cap, after the checks of the arguments; throws on a bad one. */
    private static double checkedLength(Vec3 base, double baseRadius, Vec3 cap, double capRadius) {
        if (!base.isFinite() || !cap.isFinite() || !GeometryRange.contains(base) || !GeometryRange.contains(cap)) {
            throw new IllegalArgumentException("cone base and cap must be finite and not exceed "
                    + GeometryRange.MAX + " in magnitude");
        }
        if (!(baseRadius >= 0) || !(capRadius >= 0) || !GeometryRange.contains(baseRadius)
                || !GeometryRange.contains(capRadius) || !(baseRadius > 0 || capRadius > 0)) {
            throw new IllegalArgumentException("cone radii must not be negative, nor both 0, nor exceed "
                    + GeometryRange.MAX + ": " + baseRadius + ", " + capRadius);
        }
        double length = cap.minus(base).length();
        if (!(length > 0) || !Double.isFinite(length)) {
            throw new IllegalArgumentException("cone base and cap must be distinct points");
        }
        double k = (capRadius - baseRadius) / length;
        if (!Double.isFinite(k) || !GeometryRange.contains(k)) {
            throw new IllegalArgumentException("cone too steep: its radii differ by more than 1e100 times its length");
        }
        return length;
    }

    /** The cone moved by {@code t}: exactly when {@code t} is a similarity, through a {@link Transformed} otherwise. */
    public static Shape of(Vec3 base, double baseRadius, Vec3 cap, double capRadius, boolean open, Transform t) {
        double s = t.uniformScale();
        if (Double.isNaN(s)) {
            return new Transformed(new Cone(base, baseRadius, cap, capRadius, open), t);
        }
        return new Cone(t.point(base), baseRadius * s, t.point(cap), capRadius * s, open);
    }

    /** The radius at the base end (0: an apex there). */
    public double baseRadius() {
        return r0;
    }

    /** The radius at the cap end (0: an apex there). */
    public double capRadius() {
        return r1;
    }

    /** The quadric's interval along the line (see {@link AxialQuadric} for its kinds). */
    @Override
    double side(double ox, double oy, double oz, double dx, double dy, double dz, int mode, double arg,
                Crossings out) {
        // The origin moved to the point of the line nearest the middle of the axis.
        double ts = -(ox * dx + oy * dy + (oz - 0.5 * h) * dz);
        double sx = ox + ts * dx, sy = oy + ts * dy, sz = oz + ts * dz;
        double a = dx * dx + dy * dy - k * k * dz * dz;
        double ws = r0 + k * sz;
        double b = sx * dx + sy * dy - k * dz * ws;
        double rs = Math.sqrt(sx * sx + sy * sy);
        double c = (rs - ws) * (rs + ws);
        double disc = Watertight.exactDifference(b, b, a, c);
        if (!(disc >= 0)) {
            // No real root: the sign of the quadric is that of A everywhere (or of C when A = 0 = B).
            return end(a < 0 || (a == 0 && c < 0) ? EVERYWHERE : MISS, 0, 0, oz, dz, mode, arg, out);
        }
        double q = -(b + Math.copySign(Math.sqrt(disc), b));
        double t0, t1;
        if (q == 0) { // b = 0 and disc = 0: a double root at the moved origin, or a degenerate line
            if (a == 0) {
                return end(c < 0 ? EVERYWHERE : MISS, 0, 0, oz, dz, mode, arg, out);
            }
            t0 = t1 = 0;
        } else {
            t0 = q / a;
            t1 = c / q;
        }
        // An origin on the side (C at the real origin within its rounding) is the root 0.
        double w0 = r0 + k * oz, ro = Math.sqrt(ox * ox + oy * oy);
        double co = (ro - w0) * (ro + w0);
        double f = Math.sqrt(ox * ox + oy * oy + oz * oz);
        boolean onSide = Math.abs(co) <= C_ROUNDING * (1 + Math.abs(k)) * f * (ro + Math.abs(w0));
        if (a == 0 || !Double.isFinite(t0)) {
            // Parallel to a generator: one root; inside on the side where the linear quadric is negative.
            double t = onSide ? 0 : ts + t1;
            return end(b > 0 ? BEFORE : AFTER, t, t, oz, dz, mode, arg, out);
        }
        double lo = ts + Math.min(t0, t1), hi = ts + Math.max(t0, t1);
        if (onSide) {
            if (Math.abs(lo) <= Math.abs(hi)) {
                lo = 0;
            } else {
                hi = 0;
            }
            if (lo > hi) {
                double x = lo;
                lo = hi;
                hi = x;
            }
        }
        return end(a > 0 ? BETWEEN : OUTSIDE, lo, hi, oz, dz, mode, arg, out);
    }

    @Override
    SurfacePoint sidePoint(double x, double y, double z, double rho) {
        // Onto the generating segment from (r0, 0) to (r1, h) in the (radius, height) plane.
        double er = r1 - r0;
        double s = ((rho - r0) * er + z * h) / (er * er + h * h);
        s = s < 0 ? 0 : s > 1 ? 1 : s;
        double pr = r0 + s * er, pz = s * h;
        if (!(rho > 0) || pr == 0) { // the apex (or the axis): the normal along the axis, outward
            Vec3 n = r1 == 0 && s > 0.5 ? frame.axis : frame.minusAxis;
            return new SurfacePoint(frame.pointOut(0, 0, pz), n, magnitude);
        }
        double cx = x / rho, cy = y / rho;
        return new SurfacePoint(frame.pointOut(pr * cx, pr * cy, pz), frame.directionOut(nr * cx, nr * cy, nz),
                magnitude);
    }

    @Override
    double endRadius(int face) {
        return face == 1 ? r0 : r1;
    }

    @Override
    public String toString() {
        return "Cone[base=" + base + " r " + r0 + ", cap=" + cap + " r " + r1 + (open ? ", open" : "") + "]";
    }
}
