package raytracer.shading;

/**
 * The secondary rays a {@link Material} spawns at one hit, written by {@link Material#scatter}
 * into a buffer the integrator owns and reuses (one per render worker). Not thread-safe.
 */
public final class Scatter {

    /** Weight factor of the mirror-reflected ray per channel; black: no reflected ray. */
    public double reflectR, reflectG, reflectB;
    /** Weight factor of the refracted ray per channel; black: no refracted ray. */
    public double refractR, refractG, refractB;
    /**
     * The ratio {@code η} of the indices of refraction (from the side the ray comes from to the
     * side it enters), and the cosine {@code sqrt(k)} of the refracted ray's angle with the normal
     * (meaningful only when {@link #totalInternalReflection} is false and the material is transparent).
     */
    public double eta, cosT;
    /**
     * Whether {@code k < 0}: no refracted ray exists, and the weight it would have had is part of
     * the reflected ray's.
     */
    public boolean totalInternalReflection;
}
