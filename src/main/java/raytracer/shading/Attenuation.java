package raytracer.shading;

/**
 * How the light of a point source falls off with distance {@code r}: the intensity that arrives
 * is {@code I / (c + l r + q r^2)}. The default {@link #NONE} ({@code <1, 0, 0>}) is no fall-off,
 * as in POV-Ray, so that intensities keep the model's 0..1 meaning. Immutable.
 *
 * @param constant  {@code c >= 0}
 * @param linear    {@code l >= 0}
 * @param quadratic {@code q >= 0}; not all three zero
 */
public record Attenuation(double constant, double linear, double quadratic) {

    public static final Attenuation NONE = new Attenuation(1, 0, 0);

    public Attenuation {
        if (!(constant >= 0 && linear >= 0 && quadratic >= 0)
                || !Double.isFinite(constant) || !Double.isFinite(linear) || !Double.isFinite(quadratic)) {
            throw new IllegalArgumentException("attenuation coefficients must be finite and non-negative: <"
                    + constant + ", " + linear + ", " + quadratic + ">");
        }
        if (constant == 0 && linear == 0 && quadratic == 0) {
            throw new IllegalArgumentException("attenuation must not be all zero");
        }
    }

    /** The divisor {@code c + l r + q r^2} at distance {@code r}. */
    public double at(double r) {
        return constant + linear * r + quadratic * r * r;
    }

    /** The largest factor {@code 1 / (c + l r + q r^2)} over {@code r >= 0}: {@code 1 / c}, infinite when {@code c = 0}. */
    public double maxFactor() {
        return 1 / constant;
    }
}
