package raytracer.lang.statements;

import java.util.List;
import raytracer.geometry.Disc;
import raytracer.lang.Fields;
import raytracer.lang.ObjectKind;
import raytracer.math.Transform;
import raytracer.math.Vec3;
import raytracer.scene.SceneObject;
import raytracer.shading.Material;

/** {@code disc { center C  normal N  radius R }}: a flat disc; {@code hole H} cuts a hole of radius H. */
public final class DiscStatement implements ObjectKind {

    @Override
    public String keyword() {
        return "disc";
    }

    @Override
    public List<String> fields() {
        return ObjectKind.fields("center", "normal", "radius", "hole");
    }

    @Override
    public SceneObject build(Fields f, Context context) {
        Vec3 center = f.vector("center", null, false);
        Vec3 normal = f.vector("normal", null, true);
        Double radius = f.number("radius", null, v -> v > 0, "must be positive");
        Double hole = f.number("hole", 0.0, v -> v >= 0, "must not be negative");
        Material m = f.optionalMaterial(MATERIAL);
        f.inRange("center", center);
        f.inRange("radius", radius);
        if (radius != null && hole != null && !(hole < radius)) {
            f.errorAtValue("hole", "hole must be smaller than the radius (" + radius + "): nothing would be left");
        }
        Transform t = ObjectKind.transform(f);
        if (!f.ok()) {
            return null;
        }
        return object(f, () -> Disc.of(center, normal, radius, hole, t), m);
    }
}
