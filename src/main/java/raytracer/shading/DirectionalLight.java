package raytracer.shading;

import raytracer.math.Rgb;
import raytracer.math.Vec3;

/**
 * A light at infinity. Immutable; safe to share between threads.
 *
 * @param direction unit vector pointing toward the light ({@code L_j} of the model)
 * @param intensity {@code I_j}, each channel in [0, 1]
 */
public record DirectionalLight(Vec3 direction, Rgb intensity) {

    public DirectionalLight {
        if (direction == null || !direction.isFinite() || direction.isZero()) {
            throw new IllegalArgumentException("light direction must be a non-zero finite vector: " + direction);
        }
        direction = direction.normalized();
        if (intensity == null || !intensity.isUnit()) {
            throw new IllegalArgumentException("light intensity channels must lie in [0, 1]: " + intensity);
        }
    }
}
