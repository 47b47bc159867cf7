package raytracer.lang.statements;

import java.util.List;
import raytracer.lang.Fields;
import raytracer.lang.LightKind;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.shading.Attenuation;
import raytracer.shading.PointLight;

/** {@code light point { position P  intensity I  attenuation <c, l, q> }}: a light at a point. */
public final class PointLightStatement implements LightKind {

    @Override
    public String subKind() {
        return "point";
    }

    @Override
    public List<String> fields() {
        return List.of("position", "intensity", ATTENUATION);
    }

    @Override
    public PointLight build(Fields f) {
        Vec3 position = f.vector("position", null, false);
        Rgb intensity = f.color("intensity", Rgb.WHITE);
        Attenuation attenuation = LightKind.attenuation(f);
        f.inRange("position", position);
        if (!f.ok()) {
            return null;
        }
        return f.construct("light", () -> new PointLight(position, intensity, attenuation));
    }
}
