package raytracer.shading;

import java.util.Objects;
import raytracer.math.Rgb;

/**
 * The material of the reference model, with Whitted's transparency: colour {@code C}, diffuse
 * {@code kd}, specular and mirror {@code ks}, Phong exponent {@code n}, and for transparent
 * surfaces the transmission {@code kt} and the index of refraction {@code ior}. Its terms:
 *
 * <pre>
 *   ambient    kd I_a C
 *   per light  (kd N.L + ks (N.H)^n) I C          (N.H clamped at 0)
 *   reflected  weight ks C                       (Fresnel: (ks + kt F) C)
 *   refracted  weight kt C                       (Fresnel: kt (1 - F) C)
 *   shadow     a shadow ray crossing it keeps kt C of its light
 * </pre>
 *
 * <p>Refraction follows Snell's law with {@code η = 1 / ior} entering the object and
 * {@code η = ior} leaving it (vacuum outside); in total internal reflection the refracted ray's
 * weight joins the reflected ray's ({@code (ks + kt) C}), since the colour it would bring is the
 * colour along the mirror direction. With {@code kt = 0} (the default) the material is the
 * model's, opaque, and none of this applies. Immutable; safe to share between threads.
 *
 * @param color   {@code C}, each channel in [0, 1]
 * @param kd      the diffuse coefficient, in [0, 1]
 * @param ks      the specular (and mirror) coefficient, in [0, 1]
 * @param n       the Phong exponent, {@code > 0}
 * @param kt      the transmission coefficient, in [0, 1]; 0 is opaque
 * @param ior     the index of refraction, {@code > 0}
 * @param fresnel how {@code kt} is shared between refraction and reflection ({@link Fresnel#OFF}: not at all)
 */
public record WhittedMaterial(Rgb color, double kd, double ks, double n, double kt, double ior, Fresnel fresnel)
        implements Material {

    /** The default material: white, purely diffuse, opaque. */
    public static final WhittedMaterial DEFAULT = new WhittedMaterial(Rgb.WHITE, 1, 0, 1);

    public WhittedMaterial {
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
        if (!(kt >= 0 && kt <= 1)) {
            throw new IllegalArgumentException("kt must lie in [0, 1]: " + kt);
        }
        if (!(ior > 0) || !Double.isFinite(ior)) {
            throw new IllegalArgumentException("ior must be a positive finite number: " + ior);
        }
        Objects.requireNonNull(fresnel, "fresnel");
    }

    /** An opaque material of the reference model. */
    public WhittedMaterial(Rgb color, double kd, double ks, double n) {
        this(color, kd, ks, n, 0, 1, Fresnel.OFF);
    }

    /** A transparent material without Fresnel weighting. */
    public WhittedMaterial(Rgb color, double kd, double ks, double n, double kt, double ior) {
        this(color, kd, ks, n, kt, ior, Fresnel.OFF);
    }

    @Override
    public double ambientFactor() {
        return kd;
    }

    @Override
    public double diffuse(double nDotL) {
        return kd * nDotL;
    }

    @Override
    public boolean hasSpecular() {
        return ks > 0;
    }

    @Override
    public double specular(double nDotH) {
        return nDotH > 0 ? ks * Math.pow(nDotH, n) : 0;
    }

    /** Whether a light can add anything: {@code kd} or {@code ks} is positive and {@code C} is not black. */
    @Override
    public boolean respondsToLight() {
        return (kd > 0 || ks > 0) && !color.isBlack();
    }

    /** Whether a secondary ray can add anything: {@code ks} or {@code kt} is positive and {@code C} is not black. */
    @Override
    public boolean reflects() {
        return (ks > 0 || kt > 0) && !color.isBlack();
    }

    /** Whether {@code kt C} is not black. */
    @Override
    public boolean transparent() {
        return kt > 0 && !color.isBlack();
    }

    /** {@code kt C}. */
    @Override
    public Rgb transmittance() {
        return new Rgb(kt * color.r(), kt * color.g(), kt * color.b());
    }

    @Override
    public void scatter(double cosI, boolean entering, Scatter out) {
        double r = color.r(), g = color.g(), b = color.b();
        if (kt == 0) {
            out.reflectR = ks * r;
            out.reflectG = ks * g;
            out.reflectB = ks * b;
            out.refractR = out.refractG = out.refractB = 0;
            out.totalInternalReflection = false;
            return;
        }
        double eta = entering ? 1 / ior : ior;
        double k = 1 - eta * eta * (1 - cosI * cosI);
        out.eta = eta;
        out.totalInternalReflection = k < 0;
        if (k < 0) {
            double f = ks + kt;
            out.reflectR = f * r;
            out.reflectG = f * g;
            out.reflectB = f * b;
            out.refractR = out.refractG = out.refractB = 0;
            out.cosT = Double.NaN;
            return;
        }
        double cosT = Math.sqrt(k);
        out.cosT = cosT;
        if (fresnel == Fresnel.OFF) {
            out.reflectR = ks * r;
            out.reflectG = ks * g;
            out.reflectB = ks * b;
            out.refractR = kt * r;
            out.refractG = kt * g;
            out.refractB = kt * b;
            return;
        }
        double f = fresnel.reflectance(cosI, cosT, eta, ior);
        double reflected = ks + kt * f, refracted = kt * (1 - f);
        out.reflectR = reflected * r;
        out.reflectG = reflected * g;
        out.reflectB = reflected * b;
        out.refractR = refracted * r;
        out.refractG = refracted * g;
        out.refractB = refracted * b;
    }

    /** {@code C (kd I_a + (kd + ks) sum I)}: {@code N.L <= 1} and {@code (N.H)^n <= 1}. */
    @Override
    public double localBound(int c, double ambient, double lightSum) {
        return channel(c) * (kd * ambient + (kd + ks) * lightSum);
    }

    /** {@code (ks + kt) C}: the weights of the two rays never add up to more, Fresnel or not. */
    @Override
    public double secondaryBound(int c) {
        return (ks + kt) * channel(c);
    }

    private double channel(int c) {
        return c == 0 ? color.r() : c == 1 ? color.g() : color.b();
    }
}
