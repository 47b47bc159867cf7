package raytracer.lang.statements;

import java.util.List;
import raytracer.accel.Bvh;
import raytracer.geometry.Shape;
import raytracer.geometry.Transformed;
import raytracer.geometry.TriangleMesh;
import raytracer.lang.DefinitionKind;
import raytracer.lang.Fields;
import raytracer.lang.ObjectKind;
import raytracer.math.Transform;
import raytracer.scene.SceneObject;
import raytracer.shading.Material;

/**
 * {@code define NAME { objects }}: a group of objects, built once and rendered only where
 * {@code object NAME { ... }} places it. The group is one shape in its own frame: its one object
 * when it has one (so that a defined solid stays a solid), under a BVH of its own when it is a mesh
 * or holds several objects; every instance shares that shape, its BVH and a mesh's triangles. A
 * {@code material} fills in for the objects without one (before the instance's), and a transform
 * moves the whole group within its frame.
 */
public final class DefineStatement implements DefinitionKind {

    @Override
    public String keyword() {
        return "define";
    }

    @Override
    public List<String> fields() {
        return ObjectKind.fields(new String[0]);
    }

    @Override
    public SceneObject build(Fields f, ObjectKind.Context context) {
        Material m = f.optionalMaterial(ObjectKind.MATERIAL);
        Transform t = ObjectKind.transform(f);
        List<SceneObject> children = context.children();
        if (children.isEmpty() && context.nested() == 0) {
            f.errorAtKeyword("a definition needs at least one object in its block");
            return null;
        }
        if (children.isEmpty()) {
            return null; // its objects had errors, already reported
        }
        if (!f.ok()) {
            return null;
        }
        String kind = "define " + (context.name() == null ? "" : context.name().getText());
        return f.construct(keyword(), () -> {
            SceneObject only = children.size() == 1 ? children.get(0) : null;
            if (only != null && !(only.shape() instanceof TriangleMesh)) {
                SceneObject moved = new SceneObject(kind, Transformed.of(only.shape(), t),
                        only.material() != null ? only.material() : m, only.leafMaterials().isEmpty() ? List.of()
                        : GroupParts.leafMaterials(children, m));
                return moved;
            }
            Shape group = Bvh.build(GroupParts.shapes(children));
            return new SceneObject(kind, Transformed.of(group, t), m, GroupParts.leafMaterials(children, m));
        });
    }
}
