package raytracer.math;

/**
 * A point or direction in three-dimensional space. Immutable; safe to share between threads.
 *
 * <p>The components may be any finite double; validation of finiteness belongs to the
 * constructors of the values that use vectors (shapes, lights, cameras), which know what a
 * meaningful vector is for them.
 */
public record Vec3(double x, double y, double z) {

    public static final Vec3 ZERO = new Vec3(0, 0, 0);
    public static final Vec3 X = new Vec3(1, 0, 0);
    public static final Vec3 Y = new Vec3(0, 1, 0);
    public static final Vec3 Z = new Vec3(0, 0, 1);

    public Vec3 plus(Vec3 o) {
        return new Vec3(x + o.x, y + o.y, z + o.z);
    }

    public Vec3 minus(Vec3 o) {
        return new Vec3(x - o.x, y - o.y, z - o.z);
    }

    public Vec3 times(double s) {
        return new Vec3(x * s, y * s, z * s);
    }

    public Vec3 negate() {
        return new Vec3(-x, -y, -z);
    }

    public double dot(Vec3 o) {
        return x * o.x + y * o.y + z * o.z;
    }

    public Vec3 cross(Vec3 o) {
        return new Vec3(y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x);
    }

    /** Euclidean length, computed without overflow or underflow for any finite components. */
    public double length() {
        return Math.hypot(Math.hypot(x, y), z);
    }

    /** Largest absolute component (the infinity norm). */
    public double maxAbs() {
        return Math.max(Math.abs(x), Math.max(Math.abs(y), Math.abs(z)));
    }

    public boolean isFinite() {
        return Double.isFinite(x) && Double.isFinite(y) && Double.isFinite(z);
    }

    public boolean isZero() {
        return x == 0 && y == 0 && z == 0;
    }

    /**
     * This vector scaled to unit length. The vector is first scaled by its largest component so
     * that very long or very short vectors (1e200, 1e-200) normalise without overflow.
     *
     * @throws IllegalArgumentException if the vector is zero or not finite
     */
    public Vec3 normalized() {
        double m = maxAbs();
        if (!(m > 0) || !Double.isFinite(m)) {
            throw new IllegalArgumentException("cannot normalise the vector " + this);
        }
        double sx = x / m, sy = y / m, sz = z / m;
        double len = Math.sqrt(sx * sx + sy * sy + sz * sz);
        return new Vec3(sx / len, sy / len, sz / len);
    }

    /** Component {@code i} (0: x, 1: y, 2: z). */
    public double get(int i) {
        return switch (i) {
            case 0 -> x;
            case 1 -> y;
            case 2 -> z;
            default -> throw new IndexOutOfBoundsException(i);
        };
    }

    @Override
    public String toString() {
        return "<" + x + ", " + y + ", " + z + ">";
    }
}
