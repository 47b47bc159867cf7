package raytracer.shading;

/**
 * How a transparent {@link WhittedMaterial} shares its {@code kt} between the refracted and the
 * reflected ray. With reflectance {@code F} at the hit, the reflected ray's weight is
 * {@code (ks + kt F) C} and the refracted one's {@code kt (1 - F) C}.
 */
public enum Fresnel {

    /** No weighting, the default: reflection {@code ks C}, refraction {@code kt C} ({@code F = 0} except in total internal reflection, where {@code F = 1}). */
    OFF,
    /**
     * Schlick's approximation {@code F = R0 + (1 - R0) (1 - cos)^5},
     * {@code R0 = ((ior - 1) / (ior + 1))^2}, with {@code cos} the cosine on the side of the lower
     * index (the incident angle's when {@code η <= 1}, the refracted angle's when {@code η > 1}).
     */
    SCHLICK,
    /**
     * The exact reflectance of a dielectric for unpolarised light:
     * {@code F = (r_s^2 + r_p^2) / 2}, {@code r_s = (η cos_i - cos_t) / (η cos_i + cos_t)},
     * {@code r_p = (cos_i - η cos_t) / (cos_i + η cos_t)}.
     */
    EXACT;

    /**
     * The reflectance for a ray meeting the surface with incident cosine {@code cosI}, refracted
     * cosine {@code cosT} and index ratio {@code eta}, on a material of index {@code ior}
     * ({@code OFF}: 0). Not called in total internal reflection, where it is 1.
     */
    public double reflectance(double cosI, double cosT, double eta, double ior) {
        switch (this) {
            case SCHLICK -> {
                double r0 = (ior - 1) / (ior + 1);
                r0 *= r0;
                double c = 1 - (eta > 1 ? cosT : cosI);
                double c2 = c * c;
                return r0 + (1 - r0) * c2 * c2 * c;
            }
            case EXACT -> {
                double rs = (eta * cosI - cosT) / (eta * cosI + cosT);
                double rp = (cosI - eta * cosT) / (cosI + eta * cosT);
                return (rs * rs + rp * rp) / 2;
            }
            default -> {
                return 0;
            }
        }
    }
}
