package raytracer.lang.statements;

import java.util.List;
import java.util.Locale;
import raytracer.lang.Fields;
import raytracer.lang.MaterialKind;
import raytracer.math.Rgb;
import raytracer.shading.Fresnel;
import raytracer.shading.Material;
import raytracer.shading.WhittedMaterial;

/**
 * {@code material NAME { color C  kd KD  ks KS  n N  kt KT  ior IOR  fresnel "off" | "schlick" | "exact" }},
 * and the same block inline in an object. Fields left out take the values of
 * {@link Material#DEFAULT}: white, purely diffuse, opaque ({@code kt 0}, {@code ior 1}, no Fresnel).
 */
public final class MaterialStatement implements MaterialKind {

    private static final List<String> FRESNEL = List.of("off", "schlick", "exact");

    @Override
    public String keyword() {
        return "material";
    }

    @Override
    public List<String> fields() {
        return List.of("color", "kd", "ks", "n", "kt", "ior", "fresnel");
    }

    @Override
    public List<String> valueWords() {
        return FRESNEL;
    }

    @Override
    public Material build(Fields f) {
        WhittedMaterial d = WhittedMaterial.DEFAULT;
        Rgb color = f.color("color", d.color());
        Double kd = f.number("kd", d.kd(), v -> v >= 0 && v <= 1, "must lie in [0, 1]");
        Double ks = f.number("ks", d.ks(), v -> v >= 0 && v <= 1, "must lie in [0, 1]");
        Double n = f.number("n", d.n(), v -> v > 0, "must be positive");
        Double kt = f.number("kt", d.kt(), v -> v >= 0 && v <= 1, "must lie in [0, 1]");
        Double ior = f.number("ior", d.ior(), v -> v > 0, "must be positive");
        String fresnel = f.string("fresnel", "off");
        if (fresnel != null && !FRESNEL.contains(fresnel)) {
            f.errorAtValue("fresnel", "fresnel must be \"off\", \"schlick\" or \"exact\", found \"" + fresnel + "\"");
        }
        if (!f.ok()) {
            return null;
        }
        Fresnel weighting = Fresnel.valueOf(fresnel.toUpperCase(Locale.ROOT));
        return f.construct("material", () -> new WhittedMaterial(color, kd, ks, n, kt, ior, weighting));
    }
}
