package raytracer.lang.statements;

import java.util.List;
import raytracer.geometry.GeometryRange;
import raytracer.geometry.Triangle;
import raytracer.lang.Fields;
import raytracer.lang.ObjectKind;
import raytracer.math.Transform;
import raytracer.math.Vec3;
import raytracer.scene.SceneObject;
import raytracer.shading.Material;

/** {@code triangle { vertices A B C }}; its vertices must not be collinear, before or after the transform. */
public final class TriangleStatement implements ObjectKind {

    @Override
    public String keyword() {
        return "triangle";
    }

    @Override
    public List<String> fields() {
        return ObjectKind.fields("vertices");
    }

    @Override
    public SceneObject build(Fields f, Context context) {
        List<Vec3> v = f.vectors("vertices", 3);
        Material m = f.optionalMaterial(MATERIAL);
        if (v != null && !v.stream().allMatch(GeometryRange::contains)) {
            f.errorAtKey("vertices", Fields.outOfRange("vertices"));
        } else if (v != null && Triangle.checkedNormal(v.get(0), v.get(1), v.get(2)) == null) {
            f.errorAtKey("vertices", "degenerate triangle: its vertices are collinear or coincide");
        }
        Transform t = ObjectKind.transform(f);
        if (v == null || t == null || !f.ok()) {
            return null;
        }
        Vec3 a = t.point(v.get(0)), b = t.point(v.get(1)), c = t.point(v.get(2));
        if (Triangle.checkedNormal(a, b, c) == null) {
            if (f.has("scale")) {
                f.errorAtKey("scale", "the scale makes the triangle degenerate");
            } else {
                f.errorAtKeyword("the transform makes the triangle degenerate");
            }
            return null;
        }
        return object(f, () -> new Triangle(a, b, c), m);
    }
}
