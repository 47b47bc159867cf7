package raytracer.math;

/**
 * An invertible affine map {@code p -> M p + t} of space, with {@code M} a 3x3 matrix. Immutable;
 * safe to share between threads.
 *
 * <p>The scene language builds one from {@code scale}, {@code rotate} and {@code translate}, which
 * apply in that order whatever order they are written in: first the scale (about the origin),
 * then the rotation (about the x axis, then y, then z, each by the right-hand rule, in degrees),
 * then the translation. {@link #of} is that composition.
 *
 * <p>Points map by {@code M p + t}; directions by {@code M d}; normals by the inverse transpose
 * of {@code M}, so that they stay perpendicular to the mapped surface.
 */
public final class Transform {

    public static final Transform IDENTITY = new Transform(new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1},
            new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1}, 0, 0, 0);

    /**
     * Row-major linear part, its inverse transpose (the cofactor matrix over the determinant: the
     * map of normals of baked shapes), and the translation.
     */
    private final double[] m;
    private final double[] n;
    /**
     * The inverse of the linear part, row-major, composed from the inverses of the factors (the
     * reciprocal scales and the transposed rotations) rather than computed from {@code m}: each
     * entry is then accurate to a few ulps of its own size however different the scales on the
     * axes are, which the mapping of rays into a shape's frame needs (see {@link #inverseX}).
     */
    private final double[] inv;
    private final double tx, ty, tz;

    private Transform(double[] m, double[] inv, double tx, double ty, double tz) {
        for (double v : m) {
            if (!Double.isFinite(v)) {
                throw new IllegalArgumentException("transform must be finite");
            }
        }
        for (double v : inv) {
            if (!Double.isFinite(v)) {
                throw new IllegalArgumentException("transform must be invertible (a scale this small has no finite inverse)");
            }
        }
        if (!Double.isFinite(tx) || !Double.isFinite(ty) || !Double.isFinite(tz)) {
            throw new IllegalArgumentException("translation must be finite");
        }
        double det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6])
                + m[2] * (m[3] * m[7] - m[4] * m[6]);
        if (!(Math.abs(det) > 0) || !Double.isFinite(det)) {
            throw new IllegalArgumentException("transform must be invertible (a scale of zero flattens space)");
        }
        this.m = m;
        this.inv = inv;
        this.tx = tx;
        this.ty = ty;
        this.tz = tz;
        // Inverse transpose = cofactor matrix / det.
        this.n = new double[] {
            (m[4] * m[8] - m[5] * m[7]) / det, -(m[3] * m[8] - m[5] * m[6]) / det, (m[3] * m[7] - m[4] * m[6]) / det,
            -(m[1] * m[8] - m[2] * m[7]) / det, (m[0] * m[8] - m[2] * m[6]) / det, -(m[0] * m[7] - m[1] * m[6]) / det,
            (m[1] * m[5] - m[2] * m[4]) / det, -(m[0] * m[5] - m[2] * m[3]) / det, (m[0] * m[4] - m[1] * m[3]) / det,
        };
    }

    public static Transform scale(double sx, double sy, double sz) {
        return new Transform(new double[] {sx, 0, 0, 0, sy, 0, 0, 0, sz},
                new double[] {1 / sx, 0, 0, 0, 1 / sy, 0, 0, 0, 1 / sz}, 0, 0, 0);
    }

    public static Transform translate(Vec3 t) {
        return new Transform(IDENTITY.m.clone(), IDENTITY.m.clone(), t.x(), t.y(), t.z());
    }

    /** Rotation about x by {@code r.x()} degrees, then about y by {@code r.y()}, then about z by {@code r.z()}. */
    public static Transform rotateDegrees(Vec3 r) {
        return rotation(0, r.x()).then(rotation(1, r.y())).then(rotation(2, r.z()));
    }

    private static Transform rotation(int axis, double degrees) {
        if (degrees == 0) {
            return IDENTITY;
        }
        double a = Math.toRadians(degrees);
        double c = Math.cos(a), s = Math.sin(a);
        // Exact values at multiples of 90 degrees, so that a quarter turn maps axes onto axes.
        double q = degrees / 90;
        if (q == Math.rint(q)) {
            int k = Math.floorMod((int) q, 4);
            c = k == 0 ? 1 : k == 2 ? -1 : 0;
            s = k == 1 ? 1 : k == 3 ? -1 : 0;
        }
        double[] m = switch (axis) {
            case 0 -> new double[] {1, 0, 0, 0, c, -s, 0, s, c};
            case 1 -> new double[] {c, 0, s, 0, 1, 0, -s, 0, c};
            default -> new double[] {c, -s, 0, s, c, 0, 0, 0, 1};
        };
        return new Transform(m, transpose(m), 0, 0, 0);
    }

    /** Scale, then rotation, then translation (see the class comment). */
    public static Transform of(Vec3 scale, Vec3 rotateDegrees, Vec3 translate) {
        return scale(scale.x(), scale.y(), scale.z()).then(rotateDegrees(rotateDegrees)).then(translate(translate));
    }

    private static double[] transpose(double[] a) {
        return new double[] {a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8]};
    }

    /** The row-major product {@code a b}. */
    private static double[] product(double[] a, double[] b) {
        double[] c = new double[9];
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                c[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
            }
        }
        return c;
    }

    /** This map followed by {@code next}: {@code p -> next(this(p))}. */
    public Transform then(Transform next) {
        double[] a = next.m;
        double[] c = product(a, m);
        // (A B)^-1 = B^-1 A^-1, from the factors' own inverses.
        double[] ci = product(inv, next.inv);
        double x = a[0] * tx + a[1] * ty + a[2] * tz + next.tx;
        double y = a[3] * tx + a[4] * ty + a[5] * tz + next.ty;
        double z = a[6] * tx + a[7] * ty + a[8] * tz + next.tz;
        return new Transform(c, ci, x, y, z);
    }

    public boolean isIdentity() {
        return equalsMatrix(IDENTITY.m) && tx == 0 && ty == 0 && tz == 0;
    }

    private boolean equalsMatrix(double[] o) {
        for (int i = 0; i < 9; i++) {
            if (m[i] != o[i]) {
                return false;
            }
        }
        return true;
    }

    /**
     * The factor {@code s} when the linear part is {@code s} times a rotation (a similarity, which
     * maps spheres to spheres), to within a relative 1e-12 that absorbs the rounding of sines and
     * cosines; {@code NaN} otherwise.
     */
    public double uniformScale() {
        // M^T M must be s^2 I.
        double s2 = 0;
        double[] g = new double[9];
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                g[3 * i + j] = m[i] * m[j] + m[3 + i] * m[3 + j] + m[6 + i] * m[6 + j];
            }
            s2 += g[4 * i];
        }
        s2 /= 3;
        double tol = 1e-12 * s2;
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                double expected = i == j ? s2 : 0;
                if (!(Math.abs(g[3 * i + j] - expected) <= tol)) {
                    return Double.NaN;
                }
            }
        }
        return Math.sqrt(s2);
    }

    public Vec3 point(Vec3 p) {
        return new Vec3(px(p.x(), p.y(), p.z()), py(p.x(), p.y(), p.z()), pz(p.x(), p.y(), p.z()));
    }

    public double px(double x, double y, double z) {
        return m[0] * x + m[1] * y + m[2] * z + tx;
    }

    public double py(double x, double y, double z) {
        return m[3] * x + m[4] * y + m[5] * z + ty;
    }

    public double pz(double x, double y, double z) {
        return m[6] * x + m[7] * y + m[8] * z + tz;
    }

    public Vec3 direction(Vec3 d) {
        return new Vec3(m[0] * d.x() + m[1] * d.y() + m[2] * d.z(),
                m[3] * d.x() + m[4] * d.y() + m[5] * d.z(),
                m[6] * d.x() + m[7] * d.y() + m[8] * d.z());
    }

    /** A normal mapped by the inverse transpose; not normalised. */
    public Vec3 normal(Vec3 v) {
        return new Vec3(nx(v.x(), v.y(), v.z()), ny(v.x(), v.y(), v.z()), nz(v.x(), v.y(), v.z()));
    }

    public double nx(double x, double y, double z) {
        return n[0] * x + n[1] * y + n[2] * z;
    }

    public double ny(double x, double y, double z) {
        return n[3] * x + n[4] * y + n[5] * z;
    }

    public double nz(double x, double y, double z) {
        return n[6] * x + n[7] * y + n[8] * z;
    }

    /**
     * Whether the linear part maps every axis onto an axis (a scale, possibly negative, and quarter
     * turns): each row and each column has exactly one non-zero entry. Such a map takes an
     * axis-aligned box to an axis-aligned box, so a box can be moved by it exactly.
     */
    public boolean isAxisAligned() {
        for (int i = 0; i < 3; i++) {
            int row = 0, col = 0;
            for (int j = 0; j < 3; j++) {
                row += m[3 * i + j] != 0 ? 1 : 0;
                col += m[3 * j + i] != 0 ? 1 : 0;
            }
            if (row != 1 || col != 1) {
                return false;
            }
        }
        return true;
    }

    /** Whether the linear part is the identity (the map is a translation, or the identity). */
    public boolean isTranslation() {
        return equalsMatrix(IDENTITY.m);
    }

    /** The largest absolute row sum of the linear part: {@code max_i sum_j |M_ij|}, the norm {@code ||M||_inf}. */
    public double norm() {
        double best = 0;
        for (int i = 0; i < 3; i++) {
            best = Math.max(best, Math.abs(m[3 * i]) + Math.abs(m[3 * i + 1]) + Math.abs(m[3 * i + 2]));
        }
        return best;
    }

    /**
     * {@code max_i (sum_j |M_ij| |p_j| + |t_i|)}: the size of the terms that {@link #point} adds up
     * for {@code p}, which bounds its rounding error (a few ulps of this).
     */
    public double pointMagnitude(double x, double y, double z) {
        double ax = Math.abs(x), ay = Math.abs(y), az = Math.abs(z);
        double r0 = Math.abs(m[0]) * ax + Math.abs(m[1]) * ay + Math.abs(m[2]) * az + Math.abs(tx);
        double r1 = Math.abs(m[3]) * ax + Math.abs(m[4]) * ay + Math.abs(m[5]) * az + Math.abs(ty);
        double r2 = Math.abs(m[6]) * ax + Math.abs(m[7]) * ay + Math.abs(m[8]) * az + Math.abs(tz);
        return Math.max(r0, Math.max(r1, r2));
    }

    /** The translation {@code t}. */
    public Vec3 translation() {
        return new Vec3(tx, ty, tz);
    }

    /** The largest absolute component of the translation. */
    public double translationMagnitude() {
        return Math.max(Math.abs(tx), Math.max(Math.abs(ty), Math.abs(tz)));
    }

    /**
     * The inverse map of a point, {@code M^-1 (p - t)}, x component. The translation is removed
     * first, so that a point near a shape far from the origin keeps its digits; the inverse of the
     * linear part is composed from the factors' inverses (see {@link #inv}). With a world point
     * known to {@code e}, the error that this adds along any direction of the shape's frame is a
     * few ulps of {@code |p - t|} mapped by that same inverse: the mapping into the frame and back
     * loses no more than rounding the point once in each frame, whatever the scales.
     */
    public double inverseX(double x, double y, double z) {
        double px = x - tx, py = y - ty, pz = z - tz;
        return inv[0] * px + inv[1] * py + inv[2] * pz;
    }

    public double inverseY(double x, double y, double z) {
        double px = x - tx, py = y - ty, pz = z - tz;
        return inv[3] * px + inv[4] * py + inv[5] * pz;
    }

    public double inverseZ(double x, double y, double z) {
        double px = x - tx, py = y - ty, pz = z - tz;
        return inv[6] * px + inv[7] * py + inv[8] * pz;
    }

    /** The inverse map of a direction, {@code M^-1 d}, x component. */
    public double inverseDx(double x, double y, double z) {
        return inv[0] * x + inv[1] * y + inv[2] * z;
    }

    public double inverseDy(double x, double y, double z) {
        return inv[3] * x + inv[4] * y + inv[5] * z;
    }

    public double inverseDz(double x, double y, double z) {
        return inv[6] * x + inv[7] * y + inv[8] * z;
    }

    /**
     * A normal of the shape's frame mapped to world space by the inverse transpose, taken from the
     * composed inverse (so accurate to a few ulps whatever the scales); not normalised.
     */
    public Vec3 normalOut(double x, double y, double z) {
        return new Vec3(inv[0] * x + inv[3] * y + inv[6] * z,
                inv[1] * x + inv[4] * y + inv[7] * z,
                inv[2] * x + inv[5] * y + inv[8] * z);
    }

    /** Direction x component, {@code M d}. */
    public double dx(double x, double y, double z) {
        return m[0] * x + m[1] * y + m[2] * z;
    }

    public double dy(double x, double y, double z) {
        return m[3] * x + m[4] * y + m[5] * z;
    }

    public double dz(double x, double y, double z) {
        return m[6] * x + m[7] * y + m[8] * z;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Transform t && java.util.Arrays.equals(m, t.m) && java.util.Arrays.equals(inv, t.inv)
                && Double.compare(tx, t.tx) == 0 && Double.compare(ty, t.ty) == 0 && Double.compare(tz, t.tz) == 0;
    }

    @Override
    public int hashCode() {
        return java.util.Arrays.hashCode(m) * 31 + Double.hashCode(tx + 3 * ty + 7 * tz);
    }

    @Override
    public String toString() {
        return String.format("Transform[%s %s %s | %s %s %s | %s %s %s ; %s %s %s]",
                m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], tx, ty, tz);
    }
}
