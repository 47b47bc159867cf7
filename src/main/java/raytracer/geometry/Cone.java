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
 * <p>At the apex the side's normal is undefined: a hit there takes the axis, outward. Hit points
 * are projected onto the side (in the plane through the axis, onto the generating segment) or
 * onto an end disc; normals point out.
 */
public final class Cone implements Shape {

    static final double C_ROUNDING = 0x1p-49;

    private final Vec3 base, cap;
    private final double r0, r1, h, k;
    private final boolean open;
    private final AxisFrame frame;
    private final double magnitude;
    /** Unit normal of the side in the frame's (radial, axial) plane: {@code (1, -k) / sqrt(1 + k^2)}. */
    private final double nr, nz;

    public Cone(Vec3 base, double baseRadius, Vec3 cap, double capRadius, boolean open) {
        if (!base.isFinite() || !cap.isFinite() || !GeometryRange.contains(base) || !GeometryRange.contains(cap)) {
            throw new IllegalArgumentException("cone base and cap must be finite and not exceed "
                    + GeometryRange.MAX + " in magnitude");
        }
        if (!(baseRadius >= 0) || !(capRadius >= 0) || !GeometryRange.contains(baseRadius)
                || !GeometryRange.contains(capRadius) || !(baseRadius > 0 || capRadius > 0)) {
            throw new IllegalArgumentException("cone radii must not be negative, nor both 0, nor exceed "
                    + GeometryRange.MAX + ": " + baseRadius + ", " + capRadius);
        }
        Vec3 axis = cap.minus(base);
        double length = axis.length();
        if (!(length > 0) || !Double.isFinite(length)) {
            throw new IllegalArgumentException("cone base and cap must be distinct points");
        }
        this.base = base;
        this.cap = cap;
        this.r0 = baseRadius;
        this.r1 = capRadius;
        this.h = length;
        this.k = (capRadius - baseRadius) / length;
        if (!Double.isFinite(k) || !GeometryRange.contains(k)) {
            throw new IllegalArgumentException("cone too steep: its radii differ by more than 1e100 times its length");
        }
        this.open = open;
        this.frame = new AxisFrame(base, axis);
        double l = Math.sqrt(1 + k * k);
        this.nr = 1 / l;
        this.nz = -k / l;
        this.magnitude = 2 * (Math.max(base.maxAbs(), cap.maxAbs()) + h + Math.max(r0, r1));
    }

    /** The cone moved by {@code t}: exactly when {@code t} is a similarity, through a {@link Transformed} otherwise. */
    public static Shape of(Vec3 base, double baseRadius, Vec3 cap, double capRadius, boolean open, Transform t) {
        double s = t.uniformScale();
        if (Double.isNaN(s)) {
            return new Transformed(new Cone(base, baseRadius, cap, capRadius, open), t);
        }
        return new Cone(t.point(base), baseRadius * s, t.point(cap), capRadius * s, open);
    }

    /** The centre of the base end. */
    public Vec3 base() {
        return base;
    }

    /** The centre of the cap end. */
    public Vec3 cap() {
        return cap;
    }

    /** The radius at the base end (0: an apex there). */
    public double baseRadius() {
        return r0;
    }

    /** The radius at the cap end (0: an apex there). */
    public double capRadius() {
        return r1;
    }

    public boolean isOpen() {
        return open;
    }

    /**
     * The ray in the frame, in {@code w[0..5]}, and the quadric's interval: returns 0 when the line
     * is outside the quadric everywhere; 1 when inside between {@code w[6] <= w[7]}; 2 when inside
     * before {@code w[6]} and after {@code w[7]}; 3 when inside everywhere.
     */
    private int quadric(Ray ray, double[] w) {
        frame.pointIn(ray.ox, ray.oy, ray.oz, w);
        double ox = w[0], oy = w[1], oz = w[2];
        frame.directionIn(ray.dx, ray.dy, ray.dz, w);
        double dx = w[0], dy = w[1], dz = w[2];
        w[0] = ox;
        w[1] = oy;
        w[2] = oz;
        w[3] = dx;
        w[4] = dy;
        w[5] = dz;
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
            return a < 0 || (a == 0 && c < 0) ? 3 : 0;
        }
        double q = -(b + Math.copySign(Math.sqrt(disc), b));
        double t0, t1;
        if (q == 0) { // b = 0 and disc = 0: a double root at the moved origin, or a degenerate line
            if (a == 0) {
                return c < 0 ? 3 : 0;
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
            w[6] = w[7] = t;
            return b > 0 ? 4 : 5;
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
        w[6] = lo;
        w[7] = hi;
        return a > 0 ? 1 : 2;
    }

    /** The interval of the closed cone in {@code w[8], w[9]}, its faces in {@code w[10], w[11]}; false on a miss. */
    private boolean span(Ray ray, double[] w) {
        int kind = quadric(ray, w);
        if (kind == 0) {
            return false;
        }
        double oz = w[2], dz = w[5];
        double sn = Double.NEGATIVE_INFINITY, sf = Double.POSITIVE_INFINITY;
        double fsn = 0, fsf = 0;
        if (dz == 0) {
            if (!(oz >= 0 && oz < h)) {
                return false;
            }
        } else {
            double ta = -oz / dz, tb = (h - oz) / dz;
            sn = dz > 0 ? ta : tb;
            sf = dz > 0 ? tb : ta;
            fsn = dz > 0 ? 1 : 2;
            fsf = dz > 0 ? 2 : 1;
        }
        // The quadric's part(s), each intersected with the slab; the cone is convex, so at most one
        // is not empty (both only through rounding at an apex: then the longer).
        double bestN = 0, bestF = 0, bestFn = 0, bestFf = 0;
        boolean found = false;
        for (int part = 0; part < 2; part++) {
            double qn, qf;
            if (kind == 1) {
                if (part == 1) {
                    break;
                }
                qn = w[6];
                qf = w[7];
            } else if (kind == 2) {
                qn = part == 0 ? Double.NEGATIVE_INFINITY : w[7];
                qf = part == 0 ? w[6] : Double.POSITIVE_INFINITY;
            } else if (kind == 3) {
                if (part == 1) {
                    break;
                }
                qn = Double.NEGATIVE_INFINITY;
                qf = Double.POSITIVE_INFINITY;
            } else { // 4: inside before the root; 5: after it
                if (part == 1) {
                    break;
                }
                qn = kind == 4 ? Double.NEGATIVE_INFINITY : w[6];
                qf = kind == 4 ? w[6] : Double.POSITIVE_INFINITY;
            }
            double tn = qn, tf = qf, fn = 0, ff = 0;
            if (sn > tn) {
                tn = sn;
                fn = fsn;
            }
            if (sf < tf) {
                tf = sf;
                ff = fsf;
            }
            if (tn < tf && (!found || tf - tn > bestF - bestN)) {
                found = true;
                bestN = tn;
                bestF = tf;
                bestFn = fn;
                bestFf = ff;
            }
        }
        if (!found) {
            return false;
        }
        w[8] = bestN;
        w[9] = bestF;
        w[10] = bestFn;
        w[11] = bestFf;
        return true;
    }

    @Override
    public double intersect(Ray ray, double tMax, int primitive) {
        double[] w = new double[12];
        if (open) {
            int kind = quadric(ray, w);
            if (kind == 0 || kind == 3) {
                return Double.POSITIVE_INFINITY;
            }
            for (int i = 6; i <= 7; i++) {
                double t = w[i];
                double z = w[2] + t * w[5];
                if (t > 0 && t < tMax && z >= 0 && z <= h) {
                    return t;
                }
            }
            return Double.POSITIVE_INFINITY;
        }
        if (!span(ray, w)) {
            return Double.POSITIVE_INFINITY;
        }
        if (w[8] > 0) {
            return w[8] < tMax ? w[8] : Double.POSITIVE_INFINITY;
        }
        return w[9] > 0 && w[9] < tMax ? w[9] : Double.POSITIVE_INFINITY;
    }

    @Override
    public boolean isSolid() {
        return !open;
    }

    @Override
    public boolean crossings(Ray ray, Crossings out) {
        if (open) {
            throw new UnsupportedOperationException("an open cone is not a solid");
        }
        double[] w = new double[12];
        if (span(ray, w)) {
            out.add(w[8], 0);
            out.add(w[9], 0);
        }
        return false;
    }

    @Override
    public SurfacePoint surfaceAt(Ray ray, double t, int primitive) {
        double[] w = new double[12];
        int face = 0;
        if (!open && span(ray, w)) {
            face = (int) (Math.abs(t - w[8]) <= Math.abs(t - w[9]) ? w[10] : w[11]);
        } else {
            quadric(ray, w);
        }
        double x = w[0] + t * w[3], y = w[1] + t * w[4], z = w[2] + t * w[5];
        double rho = Math.sqrt(x * x + y * y);
        if (face == 0) {
            // Onto the generating segment from (r0, 0) to (r1, h) in the (radius, height) plane.
            double er = r1 - r0;
            double s = ((rho - r0) * er + z * h) / (er * er + h * h);
            s = s < 0 ? 0 : s > 1 ? 1 : s;
            double pr = r0 + s * er, pz = s * h;
            if (!(rho > 0) || pr == 0) { // the apex (or the axis): the normal along the axis, outward
                Vec3 n = r1 == 0 && s > 0.5 ? frame.axis() : frame.axis().negate();
                return new SurfacePoint(frame.pointOut(0, 0, pz), n, magnitude);
            }
            double cx = x / rho, cy = y / rho;
            return new SurfacePoint(frame.pointOut(pr * cx, pr * cy, pz), frame.directionOut(nr * cx, nr * cy, nz),
                    magnitude);
        }
        double radius = face == 1 ? r0 : r1;
        if (rho > radius) {
            x = rho > 0 ? x * (radius / rho) : 0;
            y = rho > 0 ? y * (radius / rho) : 0;
        }
        Vec3 n = face == 1 ? frame.axis().negate() : frame.axis();
        return new SurfacePoint(frame.pointOut(x, y, face == 1 ? 0 : h), n, magnitude);
    }

    @Override
    public Aabb bounds(int primitive) {
        Vec3 a = frame.axis();
        Vec3 e0 = new Vec3(Math.sqrt(Math.max(0, 1 - a.x() * a.x())), Math.sqrt(Math.max(0, 1 - a.y() * a.y())),
                Math.sqrt(Math.max(0, 1 - a.z() * a.z())));
        Aabb ends = Aabb.of(base.minus(e0.times(r0)), base.plus(e0.times(r0)), cap.minus(e0.times(r1)),
                cap.plus(e0.times(r1)));
        double pad = 0x1p-40 * ends.magnitude();
        Vec3 p = new Vec3(pad, pad, pad);
        return new Aabb(ends.min().minus(p), ends.max().plus(p));
    }

    @Override
    public String toString() {
        return "Cone[base=" + base + " r " + r0 + ", cap=" + cap + " r " + r1 + (open ? ", open" : "") + "]";
    }
}
