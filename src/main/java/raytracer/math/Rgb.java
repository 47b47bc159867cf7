package raytracer.math;

/**
 * A linear RGB triple: a surface colour, a light intensity or a radiance carried by a ray.
 * Immutable; safe to share between threads. Values are not clamped: the shading model keeps
 * intermediate colours brighter than 1 and clamps only the final pixel.
 */
public record Rgb(double r, double g, double b) {

    public static final Rgb BLACK = new Rgb(0, 0, 0);
    public static final Rgb WHITE = new Rgb(1, 1, 1);

    public static Rgb gray(double v) {
        return new Rgb(v, v, v);
    }

    public Rgb plus(Rgb o) {
        return new Rgb(r + o.r, g + o.g, b + o.b);
    }

    public Rgb times(Rgb o) {
        return new Rgb(r * o.r, g * o.g, b * o.b);
    }

    public Rgb times(double s) {
        return new Rgb(r * s, g * s, b * s);
    }

    public double max() {
        return Math.max(r, Math.max(g, b));
    }

    public boolean isBlack() {
        return r == 0 && g == 0 && b == 0;
    }

    public boolean isFinite() {
        return Double.isFinite(r) && Double.isFinite(g) && Double.isFinite(b);
    }

    /** True when every channel lies in [0, 1]. */
    public boolean isUnit() {
        return r >= 0 && r <= 1 && g >= 0 && g <= 1 && b >= 0 && b <= 1;
    }

    @Override
    public String toString() {
        return "rgb(" + r + ", " + g + ", " + b + ")";
    }
}
