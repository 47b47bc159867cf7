package raytracer.lang.statements;

import java.util.List;
import raytracer.geometry.Torus;
import raytracer.geometry.Transformed;
import raytracer.lang.Fields;
import raytracer.lang.ObjectKind;
import raytracer.math.Transform;
import raytracer.scene.SceneObject;
import raytracer.shading.Material;

/**
 * {@code torus { major R  minor r }}: a ring torus about the y axis, centred on the origin, placed
 * by its transform; {@code 0 < minor < major}.
 */
public final class TorusStatement implements ObjectKind {

    @Override
    public String keyword() {
        return "torus";
    }

    @Override
    public List<String> fields() {
        return ObjectKind.fields("major", "minor");
    }

    @Override
    public SceneObject build(Fields f, Context context) {
        Double major = f.number("major", null, v -> v > 0, "must be positive");
        Double minor = f.number("minor", null, v -> v > 0, "must be positive");
        Material m = f.optionalMaterial(MATERIAL);
        f.inRange("major", major);
        f.inRange("minor", minor);
        if (major != null && minor != null && !(minor < major)) {
            f.errorAtValue("minor", "minor must be smaller than major (" + major + "): the tube would cross the axis");
        }
        Transform t = ObjectKind.transform(f);
        if (!f.ok()) {
            return null;
        }
        return object(f, () -> Transformed.of(new Torus(major, minor), t), m);
    }
}
