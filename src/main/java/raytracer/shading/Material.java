package raytracer.shading;

import raytracer.math.Rgb;

/**
 * The surface description of the reference model. Immutable; safe to share between threads.
 *
 * @param color the surface colour {@code C}, each channel in [0, 1]
 * @param kd    the diffuse coefficient, in [0, 1]
 * @param ks    the specular (and mirror) coefficient, in [0, 1]
 * @param n     the Phong exponent, {@code > 0}
 */
public record Material(Rgb color, double kd, double ks, double n) {

    public Material {
        if (color == null || !color.isUnit()) {
            throw new IllegalArgumentException("material color channels must lie in [0, 1]: " + color);
        }
        if (!(kd >= 0 && kd <= 1)) {
            throw new IllegalArgumentException("kd must lie in [0, 1]: " + kd);
        }
        if (!(ks >= 0 && ks <= 1)) {
            throw new IllegalArgumentException("ks must lie in [0, 1]: " + ks);
        }
        if (!(n > 0) || !Double.isFinite(n)) {
            throw new IllegalArgumentException("n must be a positive finite number: " + n);
        }
    }

    /** The default material: white, purely diffuse. */
    public static final Material DEFAULT = new Material(Rgb.WHITE, 1, 0, 1);

    /** Whether a light can add anything: {@code kd} or {@code ks} is positive and {@code C} is not black. */
    public boolean respondsToLight() {
        return (kd > 0 || ks > 0) && !color.isBlack();
    }

    /** Whether a mirror reflection can add anything: {@code ks C} is not black. */
    public boolean reflects() {
        return ks > 0 && !color.isBlack();
    }
}
