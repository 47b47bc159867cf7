package raytracer.lang.statements;

import java.util.List;
import raytracer.geometry.Box;
import raytracer.lang.Fields;
import raytracer.lang.ObjectKind;
import raytracer.math.Transform;
import raytracer.math.Vec3;
import raytracer.scene.SceneObject;
import raytracer.shading.Material;

/**
 * {@code box { min A  max B }}: the box between two corners, axis-aligned before its transform.
 * Moved exactly when the transform maps axes onto axes; seen through it otherwise.
 */
public final class BoxStatement implements ObjectKind {

    @Override
    public String keyword() {
        return "box";
    }

    @Override
    public List<String> fields() {
        return ObjectKind.fields("min", "max");
    }

    @Override
    public SceneObject build(Fields f, Context context) {
        Vec3 min = f.vector("min", null, false);
        Vec3 max = f.vector("max", null, false);
        Material m = f.optionalMaterial(MATERIAL);
        f.inRange("min", min);
        f.inRange("max", max);
        if (min != null && max != null && !(min.x() < max.x() && min.y() < max.y() && min.z() < max.z())) {
            f.errorAtValue("max", "every coordinate of max must be larger than min's: the box would be empty");
        }
        Transform t = ObjectKind.transform(f);
        if (!f.ok()) {
            return null;
        }
        return object(f, () -> Box.of(min, max, t), m);
    }
}
