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
 * <p>Hit points are projected back onto the surface (radially onto the side, along the axis onto
 * an end, then clamped to it); normals point out (the end discs along {@code -+ axis}).
 */
public final class Cylinder implements Shape {

    /** Bound on the rounding of {@code C}, relative to {@code |f| (|O| + r)}: see the sphere's {@link Sphere#C_ROUNDING}. */
    static final double C_ROUNDING = 0x1p-49;

    private final Vec3 base, cap;
    private final double radius, r2, h;
    private final boolean open;
    private final AxisFrame frame;
    private final double magnitude;

    public Cylinder(Vec3 base, Vec3 cap, double radius, boolean open) {
        if (!base.isFinite() || !cap.isFinite() || !GeometryRange.contains(base) || !GeometryRange.contains(cap)) {
            throw new IllegalArgumentException("cylinder base and cap must be finite and not exceed "
                    + GeometryRange.MAX + " in magnitude");
        }
        if (!(radius > 0) || !GeometryRange.contains(radius)) {
            throw new IllegalArgumentException("cylinder radius must be positive and not exceed " + GeometryRange.MAX
                    + ": " + radius);
        }
        Vec3 axis = cap.minus(base);
        double length = axis.length();
        if (!(length > 0) || !Double.isFinite(length)) {
            throw new IllegalArgumentException("cylinder base and cap must be distinct points");
        }
        this.base = base;
        this.cap = cap;
        this.radius = radius;
        this.r2 = radius * radius;
        this.h = length;
        this.open = open;
        this.frame = new AxisFrame(base, axis);
        // The frame's rounding (see AxisFrame) is a few ulps of |p - base| <= h + r, on top of the
        // point's own: twice the sum covers both (see RayOffset).
        this.magnitude = 2 * (Math.max(base.maxAbs(), cap.maxAbs()) + h + radius);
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

    public Vec3 base() {
        return base;
    }

    public Vec3 cap() {
        return cap;
    }

    public double radius() {
        return radius;
    }

    public boolean isOpen() {
        return open;
    }

    /**
     * The ray in the frame and the side's two roots: {@code w[0..2]} origin, {@code w[3..5]}
     * direction, {@code w[6], w[7]} the roots in order; returns 0 when the line misses the
     * infinite cylinder, 1 when it is parallel to the axis and inside it (no roots), 2 with roots.
     */
    private int side(Ray ray, double[] w) {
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
        double a = dx * dx + dy * dy;
        double olen = Math.sqrt(ox * ox + oy * oy);
        if (a == 0) {
            return olen < radius ? 1 : 0;
        }
        double b = ox * dx + oy * dy;
        double k = b / a;
        double lx = ox - k * dx, ly = oy - k * dy;
        double disc = r2 - (lx * lx + ly * ly);
        if (Double.isNaN(disc)) { // a direction within underflow of the axis: parallel
            return olen < radius ? 1 : 0;
        }
        if (!(disc >= 0)) {
            return 0;
        }
        double c = (olen - radius) * (olen + radius);
        double q = -(b + Math.copySign(Math.sqrt(a * disc), b));
        double f = Math.sqrt(ox * ox + oy * oy + oz * oz);
        double t0 = Math.abs(c) <= C_ROUNDING * f * (olen + radius) || q == 0 ? 0 : c / q;
        double t1 = q / a;
        if (!Double.isFinite(t1)) { // nearly parallel: the far root lies beyond any double
            return olen < radius ? 1 : 0;
        }
        w[6] = Math.min(t0, t1);
        w[7] = Math.max(t0, t1);
        return 2;
    }

    /**
     * The interval of the closed cylinder: {@code w[8], w[9]} the entry and exit, {@code w[10],
     * w[11]} their faces (0 side, 1 base end, 2 cap end); false when the line misses it.
     */
    private boolean span(Ray ray, double[] w) {
        int s = side(ray, w);
        if (s == 0) {
            return false;
        }
        double oz = w[2], dz = w[5];
        double tn = s == 2 ? w[6] : Double.NEGATIVE_INFINITY, tf = s == 2 ? w[7] : Double.POSITIVE_INFINITY;
        double fn = 0, ff = 0;
        if (dz == 0) {
            if (!(oz >= 0 && oz < h)) {
                return false;
            }
        } else {
            double ta = -oz / dz, tb = (h - oz) / dz;
            double near = dz > 0 ? ta : tb, far = dz > 0 ? tb : ta;
            if (near > tn) {
                tn = near;
                fn = dz > 0 ? 1 : 2;
            }
            if (far < tf) {
                tf = far;
                ff = dz > 0 ? 2 : 1;
            }
        }
        if (!(tn < tf)) {
            return false;
        }
        w[8] = tn;
        w[9] = tf;
        w[10] = fn;
        w[11] = ff;
        return true;
    }

    @Override
    public double intersect(Ray ray, double tMax, int primitive) {
        double[] w = new double[12];
        if (open) {
            if (side(ray, w) != 2) {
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
            throw new UnsupportedOperationException("an open cylinder is not a solid");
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
            side(ray, w);
        }
        double x = w[0] + t * w[3], y = w[1] + t * w[4], z = w[2] + t * w[5];
        double rho = Math.sqrt(x * x + y * y);
        if (face == 0) {
            double nx = rho > 0 ? x / rho : 1, ny = rho > 0 ? y / rho : 0;
            double zc = z < 0 ? 0 : z > h ? h : z;
            return new SurfacePoint(frame.pointOut(radius * nx, radius * ny, zc), frame.directionOut(nx, ny, 0),
                    magnitude);
        }
        if (rho > radius) {
            x *= radius / rho;
            y *= radius / rho;
        }
        Vec3 n = face == 1 ? frame.axis().negate() : frame.axis();
        return new SurfacePoint(frame.pointOut(x, y, face == 1 ? 0 : h), n, magnitude);
    }

    @Override
    public Aabb bounds(int primitive) {
        // Each end disc spans r sqrt(1 - a_i^2) along axis i.
        Vec3 a = frame.axis();
        Vec3 e = new Vec3(radius * Math.sqrt(Math.max(0, 1 - a.x() * a.x())),
                radius * Math.sqrt(Math.max(0, 1 - a.y() * a.y())), radius * Math.sqrt(Math.max(0, 1 - a.z() * a.z())));
        Aabb ends = Aabb.of(base.minus(e), base.plus(e), cap.minus(e), cap.plus(e));
        double pad = 0x1p-40 * ends.magnitude();
        Vec3 p = new Vec3(pad, pad, pad);
        return new Aabb(ends.min().minus(p), ends.max().plus(p));
    }

    @Override
    public String toString() {
        return "Cylinder[base=" + base + ", cap=" + cap + ", radius=" + radius + (open ? ", open" : "") + "]";
    }
}
