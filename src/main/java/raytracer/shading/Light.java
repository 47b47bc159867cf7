package raytracer.shading;

import raytracer.math.Rgb;

/**
 * A source of light, as shading sees it: at a point {@code p} a light gives the direction
 * toward it, the distance to it (infinite for a light at infinity) and the intensity that
 * arrives there before shadows. A light may be made of several point samples (an area light is
 * a grid of them); each sample has its own direction, distance and shadow ray.
 *
 * <p>Implementations are immutable values, validated in their constructors and safe to share
 * between threads; {@link #illuminate} writes into a {@link LightSample} that the caller owns.
 * Adding a kind of light is one class implementing this interface (and its statement in the
 * scene language): the integrator calls nothing else.
 */
public interface Light {

    /** The nominal intensity {@code I} (each channel in [0, 1]); black lights are skipped. */
    Rgb intensity();

    /** Number of point samples; at least 1 ({@link #illuminate} takes {@code 0 .. samples() - 1}). */
    default int samples() {
        return 1;
    }

    /**
     * Whether the direction toward the light is the same at every point and for every sample (a
     * light at infinity): the integrator may then reuse what it derives from the direction.
     */
    default boolean fixedDirection() {
        return false;
    }

    /**
     * Whether {@link #illuminate} reads its {@code seed} (the integrator computes one per point only
     * for such lights).
     */
    default boolean seeded() {
        return false;
    }

    /**
     * Sample {@code sample} of the light seen from point {@code (px, py, pz)}: writes into
     * {@code out} the unit direction toward it, the distance to it and the intensity arriving.
     *
     * @param seed a value fixed for the point, from which a light whose samples move within a
     *             region (a jittered area light) draws their positions; others ignore it
     * @return false when no light arrives (outside a spot's cone, at the light itself); then
     *         {@code out} is unspecified
     */
    boolean illuminate(double px, double py, double pz, int sample, long seed, LightSample out);

    /**
     * An upper bound, per channel, of the intensity that all samples together bring to any point
     * (the contribution cutoff's bound of what a ray can return); may be infinite.
     */
    Rgb maxArriving();
}
