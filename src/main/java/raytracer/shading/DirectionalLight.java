package raytracer.shading;

import raytracer.math.Rgb;
import raytracer.math.Vec3;

/**
 * A light at infinity, the reference model's light: the same direction {@code L} and the same
 * intensity {@code I} everywhere, at an infinite distance. Immutable; safe to share between threads.
 *
 * @param direction unit vector pointing toward the light ({@code L_j} of the model)
 * @param intensity {@code I_j}, each channel in [0, 1]
 */
public record DirectionalLight(Vec3 direction, Rgb intensity) implements Light {

    public DirectionalLight {
        if (direction == null || !direction.isFinite() || direction.isZero()) {
            throw new IllegalArgumentException("light direction must be a non-zero finite vector: " + direction);
        }
        direction = direction.normalized();
        if (intensity == null || !intensity.isUnit()) {
            throw new IllegalArgumentException("light intensity channels must lie in [0, 1]: " + intensity);
        }
    }

    @Override
    public boolean fixedDirection() {
        return true;
    }

    @Override
    public boolean illuminate(double px, double py, double pz, int sample, long seed, LightSample out) {
        out.dx = direction.x();
        out.dy = direction.y();
        out.dz = direction.z();
        out.distance = Double.POSITIVE_INFINITY;
        out.r = intensity.r();
        out.g = intensity.g();
        out.b = intensity.b();
        return true;
    }

    @Override
    public Rgb maxArriving() {
        return intensity;
    }
}
