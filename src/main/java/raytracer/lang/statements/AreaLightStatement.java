package raytracer.lang.statements;

import java.util.List;
import raytracer.lang.Fields;
import raytracer.lang.LightKind;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.shading.AreaLight;
import raytracer.shading.Attenuation;

/**
 * {@code light area { position P  u U  v V  samples N | <nu, nv>  intensity I  attenuation <c, l, q>  jitter "on" }}:
 * the parallelogram centred at {@code position} with edges {@code u} and {@code v}, as
 * {@code nu x nv} point lights at the centres of its cells (default 4 x 4), or, with jitter, at
 * places within them fixed for each point lit.
 */
public final class AreaLightStatement implements LightKind {

    private static final List<String> SWITCH = List.of("on", "off");

    @Override
    public String subKind() {
        return "area";
    }

    @Override
    public List<String> fields() {
        return List.of("position", "u", "v", "samples", "intensity", ATTENUATION, "jitter");
    }

    @Override
    public List<String> valueWords() {
        return SWITCH;
    }

    @Override
    public AreaLight build(Fields f) {
        Vec3 position = f.vector("position", null, false);
        Vec3 u = f.vector("u", null, true);
        Vec3 v = f.vector("v", null, true);
        int[] samples = f.counts("samples", 4, 1, AreaLight.MAX_SAMPLES);
        Rgb intensity = f.color("intensity", Rgb.WHITE);
        Attenuation attenuation = LightKind.attenuation(f);
        String jitter = f.string("jitter", "off");
        if (jitter != null && !SWITCH.contains(jitter)) {
            f.errorAtValue("jitter", "jitter must be \"on\" or \"off\", found \"" + jitter + "\"");
        }
        f.inRange("position", position);
        f.inRange("u", u);
        f.inRange("v", v);
        if (u != null && v != null && !u.isZero() && !v.isZero()
                && !(u.normalized().cross(v.normalized()).length() > 1e-9)) {
            f.errorAtValue("v", "u and v must not be parallel: the light would have no area");
        }
        if (!f.ok()) {
            return null;
        }
        return f.construct("light", () -> new AreaLight(position, u, v, samples[0], samples[1], intensity, attenuation,
                jitter.equals("on")));
    }
}
