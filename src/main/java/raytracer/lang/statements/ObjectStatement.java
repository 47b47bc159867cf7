package raytracer.lang.statements;

import java.util.ArrayList;
import java.util.List;
import raytracer.geometry.Composite;
import raytracer.geometry.Shape;
import raytracer.geometry.Transformed;
import raytracer.lang.Fields;
import raytracer.lang.ObjectKind;
import raytracer.math.Transform;
import raytracer.scene.SceneObject;
import raytracer.shading.Material;

/**
 * {@code object NAME { transform  material? }}: one more copy of the group {@code define NAME}
 * made, sharing its geometry: the group's shape seen through this transform. Objects of the group
 * without a material take this one's.
 */
public final class ObjectStatement implements ObjectKind {

    @Override
    public String keyword() {
        return "object";
    }

    @Override
    public boolean takesName() {
        return true;
    }

    @Override
    public List<String> fields() {
        return ObjectKind.fields(new String[0]);
    }

    @Override
    public SceneObject build(Fields f, Context context) {
        Material m = f.optionalMaterial(MATERIAL);
        Transform t = ObjectKind.transform(f);
        if (context.name() == null) {
            f.errorAtKeyword("missing name: write object NAME { ... } with the NAME of a define");
            return null;
        }
        SceneObject group = context.definitions().find(context.name());
        if (group == null || !f.ok()) {
            return null;
        }
        String kind = "object " + context.name().getText();
        return f.construct(keyword(), () -> {
            Shape shape = t.isIdentity() ? group.shape() : new Transformed(group.shape(), t);
            if (!(shape instanceof Composite)) {
                return new SceneObject(kind, shape, group.material() != null ? group.material() : m);
            }
            List<Material> leaves = new ArrayList<>();
            for (Material l : group.leafMaterialList()) {
                leaves.add(l != null ? l : m);
            }
            return new SceneObject(kind, shape, m, leaves);
        });
    }
}
