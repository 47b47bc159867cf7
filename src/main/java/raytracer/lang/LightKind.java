package raytracer.lang;

import raytracer.math.Vec3;
import raytracer.shading.Attenuation;
import raytracer.shading.Light;

/**
 * A statement that makes a light: {@code light KIND { ... }}. The kinds of light share the
 * keyword {@code light} and each has its own {@link #subKind()}: {@code directional}, {@code point},
 * {@code spot}, {@code area}.
 */
public interface LightKind extends StatementKind {

    /** The keyword of every light. */
    String LIGHT = "light";

    @Override
    default String keyword() {
        return LIGHT;
    }

    /** The light, or null when an error has been reported. */
    Light build(Fields f);

    /** The field of a light's fall-off, {@code attenuation <c, l, q>}. */
    String ATTENUATION = "attenuation";

    /**
     * The {@code attenuation <c, l, q>} field of a light at a point: non-negative, not all zero;
     * {@link Attenuation#NONE} when absent; null (reported) when bad.
     */
    static Attenuation attenuation(Fields f) {
        Vec3 a = f.vector(ATTENUATION, new Vec3(1, 0, 0), false);
        if (a == null) {
            return null;
        }
        if (a.x() < 0 || a.y() < 0 || a.z() < 0) {
            f.errorAtValue(ATTENUATION, "attenuation must not be negative: its coefficients <c, l, q> divide the"
                    + " intensity by c + l r + q r^2");
            return null;
        }
        if (a.isZero()) {
            f.errorAtValue(ATTENUATION, "attenuation must not be all zero: the light would be infinitely bright");
            return null;
        }
        return new Attenuation(a.x(), a.y(), a.z());
    }
}
