package raytracer.lang.statements;

import java.util.ArrayList;
import java.util.List;
import raytracer.geometry.Cone;
import raytracer.geometry.Cylinder;
import raytracer.geometry.Shape;
import raytracer.geometry.Transformed;
import raytracer.scene.SceneObject;
import raytracer.shading.Material;

/** What the statements that hold other objects (CSG, definitions, instances) share. Stateless. */
final class GroupParts {

    private GroupParts() {
    }

    /** The shapes of the objects, in order. */
    static List<Shape> shapes(List<SceneObject> objects) {
        return objects.stream().map(SceneObject::shape).toList();
    }

    /**
     * The material of every leaf of the objects, in order (the numbering of the composite made of
     * them), a missing one replaced by {@code group} when the group has one.
     */
    static List<Material> leafMaterials(List<SceneObject> objects, Material group) {
        List<Material> all = new ArrayList<>();
        for (SceneObject o : objects) {
            for (Material m : o.leafMaterialList()) {
                all.add(m != null ? m : group);
            }
        }
        return all;
    }

    /** "an open cylinder", "a disc", "a mesh": the object in a message about what a solid is. */
    static String describe(SceneObject o) {
        Shape s = o.shape();
        while (s instanceof Transformed t) {
            s = t.shape();
        }
        if (s instanceof Cylinder c && c.isOpen()) {
            return "an open cylinder";
        }
        if (s instanceof Cone c && c.isOpen()) {
            return "an open cone";
        }
        return withArticle(o.kind());
    }

    /** "a union", "an intersection", "an object pawn". */
    static String withArticle(String word) {
        return ("aeio".indexOf(word.charAt(0)) >= 0 ? "an " : "a ") + word;
    }
}
