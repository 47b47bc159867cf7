package raytracer.lang.statements;

import java.util.List;
import raytracer.geometry.Plane;
import raytracer.lang.Fields;
import raytracer.lang.ObjectKind;
import raytracer.math.Transform;
import raytracer.math.Vec3;
import raytracer.scene.SceneObject;
import raytracer.shading.Material;

/** {@code plane { point P  normal N }}: an infinite flat surface. */
public final class PlaneStatement implements ObjectKind {

    @Override
    public String keyword() {
        return "plane";
    }

    @Override
    public List<String> fields() {
        return ObjectKind.fields("point", "normal");
    }

    @Override
    public SceneObject build(Fields f, Context context) {
        Vec3 point = f.vector("point", null, false);
        Vec3 normal = f.vector("normal", null, true);
        Material m = f.optionalMaterial(MATERIAL);
        f.inRange("point", point);
        Transform t = ObjectKind.transform(f);
        if (!f.ok()) {
            return null;
        }
        return object(f, () -> new Plane(t.point(point), t.normal(normal)), m);
    }
}
