package raytracer.geometry;

import raytracer.math.Transform;
import raytracer.math.Vec3;

/**
 * An axis-aligned box, a solid: the slab test (Kay and Kajiya) over the whole line, so that both
 * crossings are known for constructive solid geometry. Immutable; safe to share between threads.
 *
 * <p>The parameters are {@code (face - o) / d} per axis, divided rather than multiplied by the
 * reciprocal, so that a face through the origin gives exactly 0 whatever the direction (a
 * reciprocal of a tiny component would overflow, and 0 times infinity is NaN). The sign of
 * {@code face - o} is exact (a rounded difference of two doubles is zero only when they are
 * equal), so a ray starting exactly on a face sees that face at {@code t = 0}: leaving outward it
 * hits nothing, going inward it hits the far face. Two boxes that share a face value give that
 * face the same {@code t}, bit for bit, which is what makes coincident faces in constructive solid
 * geometry deterministic.
 *
 * <p>A ray parallel to an axis ({@code d_k = +-0}) is inside that slab when {@code min_k <= o_k
 * < max_k}: closed on the low side, open on the high side, so that a ray running exactly along
 * the face shared by two boxes side by side belongs to exactly one of them, and a ray along an edge
 * of a box is inside it when the edge lies on the box's low faces and outside when it lies on a
 * high one. No NaN can arise. A ray whose entry and exit coincide (through an edge or a corner,
 * exactly) does not hit.
 *
 * <p>The hit point lies exactly on its face (that coordinate is the face's value) and within the
 * face (the other two are clamped to it); the normal is the face's, outward.
 */
public final class Box implements Shape {

    private static final Vec3 MINUS_X = new Vec3(-1, 0, 0), MINUS_Y = new Vec3(0, -1, 0), MINUS_Z = new Vec3(0, 0, -1);

    private final double x0, y0, z0, x1, y1, z1;
    private final double magnitude;

    /** @param min the corner of the smallest coordinates; every coordinate of {@code max} must be larger */
    public Box(Vec3 min, Vec3 max) {
        if (!min.isFinite() || !max.isFinite() || !GeometryRange.contains(min) || !GeometryRange.contains(max)) {
            throw new IllegalArgumentException("box corners must be finite and not exceed " + GeometryRange.MAX
                    + " in magnitude");
        }
        if (!(min.x() < max.x() && min.y() < max.y() && min.z() < max.z())) {
            throw new IllegalArgumentException("every coordinate of the box's max must be larger than min's: min "
                    + min + ", max " + max);
        }
        x0 = min.x();
        y0 = min.y();
        z0 = min.z();
        x1 = max.x();
        y1 = max.y();
        z1 = max.z();
        magnitude = Math.max(min.maxAbs(), max.maxAbs());
    }

    /**
     * The box between {@code a} and {@code b} moved by {@code t}: moved exactly (a new axis-aligned
     * box) when {@code t} maps axes onto axes, seen through a {@link Transformed} otherwise.
     */
    public static Shape of(Vec3 min, Vec3 max, Transform t) {
        if (t.isAxisAligned()) {
            Vec3 a = t.point(min), b = t.point(max);
            return new Box(new Vec3(Math.min(a.x(), b.x()), Math.min(a.y(), b.y()), Math.min(a.z(), b.z())),
                    new Vec3(Math.max(a.x(), b.x()), Math.max(a.y(), b.y()), Math.max(a.z(), b.z())));
        }
        return new Transformed(new Box(min, max), t);
    }

    public Vec3 min() {
        return new Vec3(x0, y0, z0);
    }

    public Vec3 max() {
        return new Vec3(x1, y1, z1);
    }

    /**
     * The face of the line's entry or exit nearest {@code t}, as {@code 2 axis + (1 if the high
     * face)}, or -1 when the line misses the box or only touches it ({@code t_near >= t_far}).
     */
    private int face(Ray ray, double t) {
        double tn = Double.NEGATIVE_INFINITY, tf = Double.POSITIVE_INFINITY;
        int an = -1, af = -1;
        for (int k = 0; k < 3; k++) {
            double o = k == 0 ? ray.ox : k == 1 ? ray.oy : ray.oz;
            double d = k == 0 ? ray.dx : k == 1 ? ray.dy : ray.dz;
            double lo = k == 0 ? x0 : k == 1 ? y0 : z0;
            double hi = k == 0 ? x1 : k == 1 ? y1 : z1;
            if (d == 0) {
                if (!(o >= lo && o < hi)) {
                    return -1;
                }
                continue;
            }
            double a = (lo - o) / d, b = (hi - o) / d;
            double near = d > 0 ? a : b, far = d > 0 ? b : a;
            if (near > tn) {
                tn = near;
                an = k;
            }
            if (far < tf) {
                tf = far;
                af = k;
            }
        }
        if (!(tn < tf)) {
            return -1;
        }
        boolean entering = Math.abs(t - tn) <= Math.abs(t - tf);
        int axis = entering ? an : af;
        double d = axis == 0 ? ray.dx : axis == 1 ? ray.dy : ray.dz;
        boolean high = entering ? d < 0 : d > 0;
        return 2 * axis + (high ? 1 : 0);
    }

    @Override
    public double intersect(Ray ray, double tMax, int primitive) {
        return enterExit(ray, tMax, null);
    }

    /**
     * The slab test without the faces. With {@code out}: adds the entry and the exit to it when the
     * line meets the box, and returns 0. Without: returns the first of them in {@code (0, tMax)},
     * or {@link Double#POSITIVE_INFINITY}.
     */
    private double enterExit(Ray ray, double tMax, Crossings out) {
        double tn = Double.NEGATIVE_INFINITY, tf = Double.POSITIVE_INFINITY;
        if (ray.dx == 0) {
            if (!(ray.ox >= x0 && ray.ox < x1)) {
                return Double.POSITIVE_INFINITY;
            }
        } else {
            double a = (x0 - ray.ox) / ray.dx, b = (x1 - ray.ox) / ray.dx;
            tn = Math.max(tn, ray.dx > 0 ? a : b);
            tf = Math.min(tf, ray.dx > 0 ? b : a);
        }
        if (ray.dy == 0) {
            if (!(ray.oy >= y0 && ray.oy < y1)) {
                return Double.POSITIVE_INFINITY;
            }
        } else {
            double a = (y0 - ray.oy) / ray.dy, b = (y1 - ray.oy) / ray.dy;
            tn = Math.max(tn, ray.dy > 0 ? a : b);
            tf = Math.min(tf, ray.dy > 0 ? b : a);
        }
        if (ray.dz == 0) {
            if (!(ray.oz >= z0 && ray.oz < z1)) {
                return Double.POSITIVE_INFINITY;
            }
        } else {
            double a = (z0 - ray.oz) / ray.dz, b = (z1 - ray.oz) / ray.dz;
            tn = Math.max(tn, ray.dz > 0 ? a : b);
            tf = Math.min(tf, ray.dz > 0 ? b : a);
        }
        if (!(tn < tf)) {
            return Double.POSITIVE_INFINITY;
        }
        if (out != null) {
            out.add(tn, 0);
            out.add(tf, 0);
            return 0;
        }
        if (tn > 0) {
            return tn < tMax ? tn : Double.POSITIVE_INFINITY;
        }
        return tf > 0 && tf < tMax ? tf : Double.POSITIVE_INFINITY;
    }

    @Override
    public boolean isSolid() {
        return true;
    }

    @Override
    public boolean crossings(Ray ray, Crossings out) {
        enterExit(ray, Double.POSITIVE_INFINITY, out);
        return false;
    }

    @Override
    public SurfacePoint surfaceAt(Ray ray, double t, int primitive) {
        double px = ray.ox + t * ray.dx, py = ray.oy + t * ray.dy, pz = ray.oz + t * ray.dz;
        int axis;
        boolean high;
        int f = face(ray, t);
        if (f >= 0) {
            axis = f >> 1;
            high = (f & 1) != 0;
        } else { // not reached for a reported hit; the face nearest the point
            double gx = Math.min(px - x0, x1 - px), gy = Math.min(py - y0, y1 - py), gz = Math.min(pz - z0, z1 - pz);
            axis = gx <= gy && gx <= gz ? 0 : gy <= gz ? 1 : 2;
            high = axis == 0 ? x1 - px < px - x0 : axis == 1 ? y1 - py < py - y0 : z1 - pz < pz - z0;
        }
        px = clamp(px, x0, x1);
        py = clamp(py, y0, y1);
        pz = clamp(pz, z0, z1);
        Vec3 n;
        if (axis == 0) {
            px = high ? x1 : x0;
            n = high ? Vec3.X : MINUS_X;
        } else if (axis == 1) {
            py = high ? y1 : y0;
            n = high ? Vec3.Y : MINUS_Y;
        } else {
            pz = high ? z1 : z0;
            n = high ? Vec3.Z : MINUS_Z;
        }
        return new SurfacePoint(new Vec3(px, py, pz), n, magnitude);
    }

    private static double clamp(double v, double lo, double hi) {
        return v < lo ? lo : v > hi ? hi : v;
    }

    @Override
    public Aabb bounds(int primitive) {
        return new Aabb(new Vec3(x0, y0, z0), new Vec3(x1, y1, z1));
    }

    @Override
    public String toString() {
        return "Box[" + min() + ", " + max() + "]";
    }
}
