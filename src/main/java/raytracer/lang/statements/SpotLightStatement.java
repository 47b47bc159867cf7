package raytracer.lang.statements;

import java.util.List;
import raytracer.lang.Fields;
import raytracer.lang.LightKind;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.shading.Attenuation;
import raytracer.shading.SpotLight;

/**
 * {@code light spot { position P  look_at A  radius R  falloff F  intensity I  attenuation <c, l, q> }}:
 * a point light shining in a cone around the axis from {@code position} to {@code look_at}, whole
 * within {@code radius} degrees of it and fading to nothing at {@code falloff} degrees (defaults
 * 30 and 45, as in POV-Ray).
 */
public final class SpotLightStatement implements LightKind {

    @Override
    public String subKind() {
        return "spot";
    }

    @Override
    public List<String> fields() {
        return List.of("position", "look_at", "radius", "falloff", "intensity", ATTENUATION);
    }

    @Override
    public SpotLight build(Fields f) {
        Vec3 position = f.vector("position", null, false);
        Vec3 lookAt = f.vector("look_at", Vec3.ZERO, false);
        String angle = "must lie strictly between 0 and 90 degrees";
        Double radius = f.number("radius", 30.0, v -> v > 0 && v < 90, angle);
        Double falloff = f.number("falloff", 45.0, v -> v > 0 && v < 90, angle);
        Rgb intensity = f.color("intensity", Rgb.WHITE);
        Attenuation attenuation = LightKind.attenuation(f);
        f.inRange("position", position);
        if (f.has("look_at")) {
            f.inRange("look_at", lookAt);
        }
        if (position != null && lookAt != null && lookAt.minus(position).isZero()) {
            f.errorAtValue(f.has("look_at") ? "look_at" : "position",
                    "look_at must differ from position: the spot light's axis would have no direction");
        }
        if (radius != null && falloff != null && radius > falloff) {
            f.errorAtValue("radius", "radius must not exceed falloff (" + (f.has("falloff") ? "" : "the default ")
                    + num(falloff) + " degrees): the light is whole within radius and fades out at falloff");
        }
        if (!f.ok()) {
            return null;
        }
        return f.construct("light", () -> new SpotLight(position, lookAt, radius, falloff, intensity, attenuation));
    }

    private static String num(double v) {
        return v == Math.rint(v) ? Long.toString((long) v) : Double.toString(v);
    }
}
