package raytracer.lang.statements;

import java.util.List;
import raytracer.accel.Bvh;
import raytracer.geometry.Csg;
import raytracer.geometry.Shape;
import raytracer.geometry.Transformed;
import raytracer.lang.Fields;
import raytracer.lang.ObjectKind;
import raytracer.math.Transform;
import raytracer.scene.SceneObject;
import raytracer.shading.Material;

/**
 * The statements of constructive solid geometry, {@code union}, {@code intersection} and
 * {@code difference} (the first object minus all the others): objects nested in the block, a
 * {@code material} for those without one, and a transform applied to the whole. One subclass per
 * statement.
 *
 * <p>Intersection and difference combine solids only, and an object that is not one is an error
 * at its keyword. A union of solids is a solid (its inner surfaces are gone); a union that holds
 * any other object (a disc, a triangle, a mesh, an open cylinder) is a group of surfaces, kept
 * whole, which is not a solid.
 */
abstract class Combination implements ObjectKind {

    /** The operation of the statement. */
    abstract Csg.Operation operation();

    @Override
    public String keyword() {
        return operation().keyword();
    }

    @Override
    public List<String> fields() {
        return ObjectKind.fields(new String[0]);
    }

    @Override
    public boolean acceptsChildren() {
        return true;
    }

    @Override
    public SceneObject build(Fields f, Context context) {
        Material m = f.optionalMaterial(MATERIAL);
        Transform t = ObjectKind.transform(f);
        List<SceneObject> children = context.children();
        Csg.Operation op = operation();
        if (children.isEmpty() && context.nested() == 0) {
            f.errorAtKeyword(GroupParts.withArticle(keyword()) + " needs at least one object in its block");
            return null;
        }
        if (children.isEmpty()) {
            return null; // its objects had errors, already reported
        }
        boolean solids = true;
        for (int i = 0; i < children.size(); i++) {
            SceneObject c = children.get(i);
            if (!c.shape().isSolid()) {
                solids = false;
                if (op != Csg.Operation.UNION) {
                    f.errorAt(context.childKeywords().get(i), GroupParts.describe(c) + " does not enclose a volume: "
                            + GroupParts.withArticle(keyword()) + " combines solids (spheres, boxes, closed cylinders and cones, tori, "
                            + "planes, and unions, intersections and differences of solids)");
                }
            }
        }
        if (!f.ok()) {
            return null;
        }
        List<Shape> shapes = GroupParts.shapes(children);
        boolean solid = solids;
        return f.construct(keyword(), () -> {
            Shape core = solid ? new Csg(op, shapes) : Bvh.build(shapes);
            return new SceneObject(keyword(), Transformed.of(core, t), m, GroupParts.leafMaterials(children, m));
        });
    }
}
