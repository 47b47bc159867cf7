package raytracer.shading;

import raytracer.math.Rgb;

/**
 * What a surface does with the light that reaches it, as the Whitted integrator asks it: its
 * local terms (an ambient factor, and a diffuse and a specular lobe for each light, all
 * multiplied by its colour), the secondary rays it spawns (mirror reflection, refraction) with
 * the weight of each, what it lets through to a shadow ray, and bounds of all these for the
 * contribution cutoff. The integrator writes the formula that combines them once
 * ({@code raytracer.render.Tracer}); a material says only what its terms are.
 *
 * <p>Implementations are immutable values, validated in their constructors and safe to share
 * between threads. {@link WhittedMaterial} is the model's material (and its transparent extension).
 */
public interface Material {

    /** The default material: white, purely diffuse, opaque. */
    Material DEFAULT = WhittedMaterial.DEFAULT;

    /** The surface colour {@code C}, by which every term is multiplied. */
    Rgb color();

    /** The factor of the ambient term {@code (factor) I_a C} ({@code kd}). */
    double ambientFactor();

    /** The diffuse lobe for a light with {@code N.L = nDotL > 0}: the factor of {@code I C} ({@code kd N.L}). */
    double diffuse(double nDotL);

    /** Whether {@link #specular} can be non-zero (so that the integrator computes {@code H}). */
    boolean hasSpecular();

    /** The specular lobe for {@code N.H = nDotH}: the factor of {@code I C}, 0 where {@code N.H <= 0}. */
    double specular(double nDotH);

    /** Whether a light can add anything (if not, no shadow ray is traced). */
    boolean respondsToLight();

    /** Whether the surface may spawn a secondary ray (if not, {@link #scatter} is not called). */
    boolean reflects();

    /** Whether shadow rays pass through the surface and rays refract into it. */
    boolean transparent();

    /** What a shadow ray crossing the surface keeps of its light, per channel (black when opaque). */
    Rgb transmittance();

    /**
     * The secondary rays at a hit, written to {@code out}.
     *
     * @param cosI     {@code -d.N}: the cosine of the angle between the ray and the normal turned against it
     * @param entering whether the ray enters the object (its geometric outward normal faces the ray)
     */
    void scatter(double cosI, boolean entering, Scatter out);

    /**
     * An upper bound of the local terms in channel {@code c} (0, 1, 2), for an ambient intensity
     * {@code ambient} and lights bringing at most {@code lightSum} together.
     */
    double localBound(int c, double ambient, double lightSum);

    /** An upper bound of the sum of the weights of the secondary rays in channel {@code c}. */
    double secondaryBound(int c);
}
