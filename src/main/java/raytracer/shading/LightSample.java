package raytracer.shading;

/**
 * What one sample of a {@link Light} brings to a point: written by {@link Light#illuminate}
 * into a buffer that the caller owns and reuses (one per render worker). Not thread-safe.
 */
public final class LightSample {

    /** Unit direction from the point toward the light ({@code L}). */
    public double dx, dy, dz;
    /** Distance from the point to the light; {@link Double#POSITIVE_INFINITY} for a light at infinity. */
    public double distance;
    /** Intensity arriving at the point, per channel, before shadows. */
    public double r, g, b;
}
