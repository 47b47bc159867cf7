package raytracer.shading;

import java.util.Objects;
import raytracer.math.Rgb;
import raytracer.math.Vec3;

/**
 * A point light that shines in a cone: its intensity at {@code p} is a {@link PointLight}'s
 * multiplied by a factor of the angle {@code θ} between the axis ({@code lookAt - position}) and
 * the direction from the light to {@code p}:
 *
 * <pre>
 *   1                 θ &lt;= radius
 *   s^2 (3 - 2 s)     radius &lt; θ &lt; falloff,  s = (cos θ - cos falloff) / (cos radius - cos falloff)
 *   0                 θ &gt;= falloff
 * </pre>
 *
 * (angles in degrees, {@code 0 < radius <= falloff < 90}; the tests are made on {@code cos θ},
 * the first one first, so that with {@code radius = falloff} the edge is sharp and a point exactly
 * on it is lit). Immutable; safe to share between threads.
 */
public final class SpotLight implements Light {

    private final Vec3 position, lookAt, axis;
    private final double radius, falloff, cosRadius, cosFalloff;
    private final Rgb intensity;
    private final Attenuation attenuation;

    /**
     * @param position    where the light is
     * @param lookAt      a point on the axis, not the position
     * @param radius      half-angle of the fully lit cone, in degrees
     * @param falloff     half-angle beyond which nothing is lit, in degrees
     * @param intensity   {@code I}, each channel in [0, 1]
     * @param attenuation the fall-off with distance, as for a point light
     */
    public SpotLight(Vec3 position, Vec3 lookAt, double radius, double falloff, Rgb intensity,
                     Attenuation attenuation) {
        if (position == null || !position.isFinite() || lookAt == null || !lookAt.isFinite()) {
            throw new IllegalArgumentException("spot light position and look_at must be finite");
        }
        if (lookAt.minus(position).isZero()) {
            throw new IllegalArgumentException("spot light look_at must differ from its position");
        }
        if (!(radius > 0 && radius <= falloff && falloff < 90)) {
            throw new IllegalArgumentException("spot light angles must satisfy 0 < radius <= falloff < 90: radius "
                    + radius + ", falloff " + falloff);
        }
        if (intensity == null || !intensity.isUnit()) {
            throw new IllegalArgumentException("light intensity channels must lie in [0, 1]: " + intensity);
        }
        this.position = position;
        this.lookAt = lookAt;
        this.axis = lookAt.minus(position).normalized();
        this.radius = radius;
        this.falloff = falloff;
        this.cosRadius = Math.cos(Math.toRadians(radius));
        this.cosFalloff = Math.cos(Math.toRadians(falloff));
        this.intensity = intensity;
        this.attenuation = Objects.requireNonNull(attenuation, "attenuation");
    }

    public Vec3 position() {
        return position;
    }

    public Vec3 lookAt() {
        return lookAt;
    }

    /** The unit axis, from the light toward {@code lookAt}. */
    public Vec3 axis() {
        return axis;
    }

    public double radius() {
        return radius;
    }

    public double falloff() {
        return falloff;
    }

    @Override
    public Rgb intensity() {
        return intensity;
    }

    public Attenuation attenuation() {
        return attenuation;
    }

    /** The factor of the cone for a unit direction {@code (dx, dy, dz)} from the light toward a point. */
    public double factor(double dx, double dy, double dz) {
        double cos = axis.x() * dx + axis.y() * dy + axis.z() * dz;
        if (cos >= cosRadius) {
            return 1;
        }
        if (cos <= cosFalloff) {
            return 0;
        }
        double s = (cos - cosFalloff) / (cosRadius - cosFalloff);
        return s * s * (3 - 2 * s);
    }

    @Override
    public boolean illuminate(double px, double py, double pz, int sample, long seed, LightSample out) {
        if (!PointLight.toward(position.x(), position.y(), position.z(), px, py, pz, intensity, attenuation, out)) {
            return false;
        }
        double f = factor(-out.dx, -out.dy, -out.dz);
        if (f == 0) {
            return false;
        }
        out.r *= f;
        out.g *= f;
        out.b *= f;
        return true;
    }

    @Override
    public Rgb maxArriving() {
        return intensity.times(attenuation.maxFactor());
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof SpotLight s && position.equals(s.position) && lookAt.equals(s.lookAt)
                && radius == s.radius && falloff == s.falloff && intensity.equals(s.intensity)
                && attenuation.equals(s.attenuation);
    }

    @Override
    public int hashCode() {
        return Objects.hash(position, lookAt, radius, falloff, intensity, attenuation);
    }

    @Override
    public String toString() {
        return "SpotLight[position=" + position + ", lookAt=" + lookAt + ", radius=" + radius + ", falloff=" + falloff
                + ", intensity=" + intensity + ", attenuation=" + attenuation + "]";
    }
}
