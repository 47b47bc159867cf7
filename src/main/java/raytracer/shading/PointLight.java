package raytracer.shading;

import raytracer.math.Rgb;
import raytracer.math.Vec3;

/**
 * A light at a point, shining equally in every direction. At a point {@code p}:
 * {@code L = normalize(position - p)}, distance {@code r = |position - p|}, and the intensity
 * arriving is {@code I / (c + l r + q r^2)} ({@link Attenuation}; none by default). Immutable;
 * safe to share between threads.
 *
 * @param position    where the light is
 * @param intensity   {@code I}, each channel in [0, 1]
 * @param attenuation the fall-off with distance
 */
public record PointLight(Vec3 position, Rgb intensity, Attenuation attenuation) implements Light {

    public PointLight {
        if (position == null || !position.isFinite()) {
            throw new IllegalArgumentException("light position must be finite: " + position);
        }
        if (intensity == null || !intensity.isUnit()) {
            throw new IllegalArgumentException("light intensity channels must lie in [0, 1]: " + intensity);
        }
        if (attenuation == null) {
            throw new IllegalArgumentException("attenuation must be given");
        }
    }

    /** A point light without fall-off. */
    public PointLight(Vec3 position, Rgb intensity) {
        this(position, intensity, Attenuation.NONE);
    }

    @Override
    public boolean illuminate(double px, double py, double pz, int sample, long seed, LightSample out) {
        return toward(position.x(), position.y(), position.z(), px, py, pz, intensity, attenuation, out);
    }

    /**
     * Writes the sample of a point source at {@code (lx, ly, lz)} seen from {@code p}: the unit
     * direction, the distance and {@code I / (c + l r + q r^2)}. Shared by every light made of
     * point sources.
     *
     * @return false when {@code p} is the source itself (no direction)
     */
    static boolean toward(double lx, double ly, double lz, double px, double py, double pz, Rgb intensity,
                          Attenuation attenuation, LightSample out) {
        double dx = lx - px, dy = ly - py, dz = lz - pz;
        double r = Math.sqrt(dx * dx + dy * dy + dz * dz);
        if (!(r > 0)) {
            return false;
        }
        out.dx = dx / r;
        out.dy = dy / r;
        out.dz = dz / r;
        out.distance = r;
        double a = attenuation.at(r);
        out.r = intensity.r() / a;
        out.g = intensity.g() / a;
        out.b = intensity.b() / a;
        return true;
    }

    @Override
    public Rgb maxArriving() {
        return intensity.times(attenuation.maxFactor());
    }
}
