package raytracer.geometry;

import raytracer.math.Vec3;

/**
 * What a {@link Cylinder} and a {@link Cone} have in common: a side that is a quadric of
 * revolution about the axis from the base point to the cap point, cut by the end planes, closed
 * by the end discs (a solid) or open (the side alone). Written once here: the ray taken into the
 * {@link AxisFrame} (base at the origin, axis along the third coordinate), the slab between the
 * end planes {@code z = 0} and {@code z = h}, the choice of the interval and its faces, the hit in
 * front of the ray's origin, and the point on an end disc. The subclass gives the side: the
 * quadric's interval along the line, and the point and normal on it. Immutable; safe to share
 * between threads.
 *
 * <h2>The interval</h2>
 * The subclass reports the quadric's interval along the ray's line (in the ray's parameters) as
 * one of six kinds: none ({@link #MISS}); inside between two roots {@code lo <= hi}
 * ({@link #BETWEEN}); inside before {@code lo} and after {@code hi}, the line passing through
 * both nappes of a cone ({@link #OUTSIDE}); inside everywhere ({@link #EVERYWHERE}); inside before
 * or after a single root {@code lo = hi} ({@link #BEFORE}, {@link #AFTER}: a ray parallel to a
 * generator of a cone). The closed shape is convex: its interval is each part of the quadric's
 * intersected with the slab, the longer if rounding at an apex leaves two. A line in an end plane's
 * direction ({@code dz = 0}) is inside the slab when {@code 0 <= z < h}, the box's rule.
 *
 * <p>The arithmetic takes no scratch array: the subclass's {@link #side} hands its interval as
 * scalars to {@link #end}, which does what the caller asked for ({@link #HIT}, {@link #CROSSINGS},
 * {@link #FACE}) with it.
 */
abstract sealed class AxialQuadric implements Shape permits Cylinder, Cone {

    /** Kinds of the quadric's interval along the line (see the class comment). */
    static final int MISS = 0, BETWEEN = 1, OUTSIDE = 2, EVERYWHERE = 3, BEFORE = 4, AFTER = 5;
    /** What {@link #end} computes: the nearest hit in {@code (0, tMax)}, the crossings, or the face at {@code t}. */
    static final int HIT = 0, CROSSINGS = 1, FACE = 2;

    final Vec3 base, cap;
    final double h;
    final boolean open;
    final AxisFrame frame;
    /** The largest coordinate the computation of a hit point involves (see {@link RayOffset}). */
    final double magnitude;

    /**
     * @param h         the distance from {@code base} to {@code cap}, already checked to be positive and finite
     * @param maxRadius the larger of the radii at the ends
     */
    AxialQuadric(Vec3 base, Vec3 cap, double h, boolean open, double maxRadius) {
        this.base = base;
        this.cap = cap;
        this.h = h;
        this.open = open;
        this.frame = new AxisFrame(base, cap.minus(base));
        // The frame's rounding (see AxisFrame) is a few ulps of |p - base| <= h + r, on top of the
        // point's own: twice the sum covers both (see RayOffset).
        this.magnitude = 2 * (Math.max(base.maxAbs(), cap.maxAbs()) + h + maxRadius);
    }

    /** The centre of the base end. */
    public Vec3 base() {
        return base;
    }

    /** The centre of the cap end. */
    public Vec3 cap() {
        return cap;
    }

    public boolean isOpen() {
        return open;
    }

    /**
     * The quadric's interval along the line {@code o + t d} of the frame, handed on as
     * {@code end(kind, lo, hi, oz, dz, mode, arg, out)}, whose result this returns.
     */
    abstract double side(double ox, double oy, double oz, double dx, double dy, double dz, int mode, double arg,
                         Crossings out);

    /** The point and outward normal on the side at the frame point {@code (x, y, z)}, {@code rho = sqrt(x^2 + y^2)}. */
    abstract SurfacePoint sidePoint(double x, double y, double z, double rho);

    /** The radius of end {@code face}: 1 the base, 2 the cap. */
    abstract double endRadius(int face);

    /** What {@link #end} returns for a line that misses the closed shape. */
    private static double miss(int mode) {
        return mode == HIT ? Double.POSITIVE_INFINITY : 0;
    }

    /**
     * The quadric's interval ({@code kind}, {@code lo}, {@code hi}) and the slab, for a line whose
     * frame height is {@code oz + t dz}. {@link #HIT}: the nearest {@code t} in {@code (0, arg)} on
     * the shape, or {@link Double#POSITIVE_INFINITY}. {@link #CROSSINGS}: adds the closed shape's
     * entry and exit to {@code out}, and returns 0. {@link #FACE}: the face of the entry or the exit
     * nearest {@code t = arg} (0 side, 1 base end, 2 cap end), 0 when the line misses.
     */
    final double end(int kind, double lo, double hi, double oz, double dz, int mode, double arg, Crossings out) {
        if (open && mode == HIT) {
            if (kind == MISS || kind == EVERYWHERE) {
                return Double.POSITIVE_INFINITY;
            }
            double z = oz + lo * dz;
            if (lo > 0 && lo < arg && z >= 0 && z <= h) {
                return lo;
            }
            z = oz + hi * dz;
            if (hi > 0 && hi < arg && z >= 0 && z <= h) {
                return hi;
            }
            return Double.POSITIVE_INFINITY;
        }
        if (kind == MISS) {
            return miss(mode);
        }
        double sn = Double.NEGATIVE_INFINITY, sf = Double.POSITIVE_INFINITY;
        int fsn = 0, fsf = 0;
        if (dz == 0) {
            if (!(oz >= 0 && oz < h)) {
                return miss(mode);
            }
        } else {
            double ta = -oz / dz, tb = (h - oz) / dz;
            sn = dz > 0 ? ta : tb;
            sf = dz > 0 ? tb : ta;
            fsn = dz > 0 ? 1 : 2;
            fsf = dz > 0 ? 2 : 1;
        }
        // The quadric's part(s), each intersected with the slab; the shape is convex, so at most one
        // is not empty (both only through rounding at an apex: then the longer).
        double bestN = 0, bestF = 0;
        int bestFn = 0, bestFf = 0;
        boolean found = false;
        int parts = kind == OUTSIDE ? 2 : 1;
        for (int part = 0; part < parts; part++) {
            double qn, qf;
            if (kind == BETWEEN) {
                qn = lo;
                qf = hi;
            } else if (kind == OUTSIDE) {
                qn = part == 0 ? Double.NEGATIVE_INFINITY : hi;
                qf = part == 0 ? lo : Double.POSITIVE_INFINITY;
            } else if (kind == EVERYWHERE) {
                qn = Double.NEGATIVE_INFINITY;
                qf = Double.POSITIVE_INFINITY;
            } else {
                qn = kind == BEFORE ? Double.NEGATIVE_INFINITY : lo;
                qf = kind == BEFORE ? lo : Double.POSITIVE_INFINITY;
            }
            double tn = qn, tf = qf;
            int fn = 0, ff = 0;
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
            return miss(mode);
        }
        if (mode == HIT) {
            if (bestN > 0) {
                return bestN < arg ? bestN : Double.POSITIVE_INFINITY;
            }
            return bestF > 0 && bestF < arg ? bestF : Double.POSITIVE_INFINITY;
        }
        if (mode == CROSSINGS) {
            out.add(bestN, 0);
            out.add(bestF, 0);
            return 0;
        }
        return Math.abs(arg - bestN) <= Math.abs(arg - bestF) ? bestFn : bestFf;
    }

    /** The ray in the frame, handed to {@link #side}. */
    private double query(Ray ray, int mode, double arg, Crossings out) {
        AxisFrame f = frame;
        double fx = ray.ox - f.bx, fy = ray.oy - f.by, fz = ray.oz - f.bz;
        double ox = f.u(fx, fy, fz), oy = f.v(fx, fy, fz), oz = f.a(fx, fy, fz);
        double dx = f.u(ray.dx, ray.dy, ray.dz), dy = f.v(ray.dx, ray.dy, ray.dz), dz = f.a(ray.dx, ray.dy, ray.dz);
        return side(ox, oy, oz, dx, dy, dz, mode, arg, out);
    }

    @Override
    public final double intersect(Ray ray, double tMax, int primitive) {
        return query(ray, HIT, tMax, null);
    }

    @Override
    public final boolean isSolid() {
        return !open;
    }

    @Override
    public final boolean crossings(Ray ray, Crossings out) {
        if (open) {
            throw new UnsupportedOperationException("an open " + getClass().getSimpleName().toLowerCase(
                    java.util.Locale.ROOT) + " is not a solid");
        }
        query(ray, CROSSINGS, 0, out);
        return false;
    }

    @Override
    public final SurfacePoint surfaceAt(Ray ray, double t, int primitive) {
        AxisFrame f = frame;
        double fx = ray.ox - f.bx, fy = ray.oy - f.by, fz = ray.oz - f.bz;
        double ox = f.u(fx, fy, fz), oy = f.v(fx, fy, fz), oz = f.a(fx, fy, fz);
        double dx = f.u(ray.dx, ray.dy, ray.dz), dy = f.v(ray.dx, ray.dy, ray.dz), dz = f.a(ray.dx, ray.dy, ray.dz);
        int face = open ? 0 : (int) side(ox, oy, oz, dx, dy, dz, FACE, t, null);
        double x = ox + t * dx, y = oy + t * dy, z = oz + t * dz;
        double rho = Math.sqrt(x * x + y * y);
        if (face == 0) {
            return sidePoint(x, y, z, rho);
        }
        double radius = endRadius(face);
        if (rho > radius) {
            x *= radius / rho;
            y *= radius / rho;
        }
        return new SurfacePoint(frame.pointOut(x, y, face == 1 ? 0 : h), face == 1 ? frame.minusAxis : frame.axis,
                magnitude);
    }

    @Override
    public final Aabb bounds(int primitive) {
        // Each end disc spans r sqrt(1 - a_i^2) along axis i.
        Vec3 a = frame.axis;
        double ex = Math.sqrt(Math.max(0, 1 - a.x() * a.x())), ey = Math.sqrt(Math.max(0, 1 - a.y() * a.y())),
                ez = Math.sqrt(Math.max(0, 1 - a.z() * a.z()));
        double r0 = endRadius(1), r1 = endRadius(2);
        Vec3 e0 = new Vec3(r0 * ex, r0 * ey, r0 * ez), e1 = new Vec3(r1 * ex, r1 * ey, r1 * ez);
        Aabb ends = Aabb.of(base.minus(e0), base.plus(e0), cap.minus(e1), cap.plus(e1));
        double pad = 0x1p-40 * ends.magnitude();
        Vec3 p = new Vec3(pad, pad, pad);
        return new Aabb(ends.min().minus(p), ends.max().plus(p));
    }
}
