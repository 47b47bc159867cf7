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

    public static final Transform IDENTITY = new Transform(new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1}, 0, 0, 0);

    /** Row-major linear part, its inverse transpose, and the translation. */
    private final double[] m;
    private final double[] n;
    private final double tx, ty, tz;

    private Transform(double[] m, double tx, double ty, double tz) {
        for (double v : m) {
            if (!Double.isFinite(v)) {
                throw new IllegalArgumentException("transform must be finite");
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
        return new Transform(new double[] {sx, 0, 0, 0, sy, 0, 0, 0, sz}, 0, 0, 0);
    }

    public static Transform translate(Vec3 t) {
        return new Transform(IDENTITY.m.clone(), t.x(), t.y(), t.z());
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
        return new Transform(m, 0, 0, 0);
    }

    /** Scale, then rotation, then translation (see the class comment). */
    public static Transform of(Vec3 scale, Vec3 rotateDegrees, Vec3 translate) {
        return scale(scale.x(), scale.y(), scale.z()).then(rotateDegrees(rotateDegrees)).then(translate(translate));
    }

    /** This map followed by {@code next}: {@code p -> next(this(p))}. */
    public Transform then(Transform next) {
        double[] a = next.m, b = m;
        double[] c = new double[9];
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                c[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
            }
        }
        double x = a[0] * tx + a[1] * ty + a[2] * tz + next.tx;
        double y = a[3] * tx + a[4] * ty + a[5] * tz + next.ty;
        double z = a[6] * tx + a[7] * ty + a[8] * tz + next.tz;
        return new Transform(c, x, y, z);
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

    @Override
    public String toString() {
        return String.format("Transform[%s %s %s | %s %s %s | %s %s %s ; %s %s %s]",
                m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], tx, ty, tz);
    }
}
