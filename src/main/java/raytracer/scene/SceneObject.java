package raytracer.scene;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Objects;
import raytracer.geometry.Composite;
import raytracer.geometry.Shape;
import raytracer.shading.Material;

/**
 * A shape with its material, or with a material for each of its leaves when it is a
 * {@link Composite} whose parts differ (a CSG solid whose children have their own materials, an
 * instance of a group). Immutable.
 *
 * <p>While a scene is being built, a material may be missing (null): the object, or a leaf, then
 * takes the material of the group it is in or of the instance that places it
 * ({@link #inheriting}); a {@link Scene} holds only objects whose every material is known.
 *
 * @param kind          the statement that made it ({@code "sphere"}, {@code "plane"},
 *                      {@code "difference"}, {@code "object pawn"}, ...), for messages and for the
 *                      pixel inspector
 * @param shape         the shape, in world space (or in its group's frame, inside a group)
 * @param material      the object's material, of every leaf that has none of its own; null while
 *                      it is still to be inherited
 * @param leafMaterials empty, or one material per leaf of the composite {@code shape}, in its
 *                      numbering of leaves ({@link Composite#leafCount()}); an entry may be null
 *                      (to be inherited) while the scene is built
 */
public record SceneObject(String kind, Shape shape, Material material, List<Material> leafMaterials) {

    public SceneObject {
        Objects.requireNonNull(kind);
        Objects.requireNonNull(shape);
        leafMaterials = Collections.unmodifiableList(new ArrayList<>(leafMaterials));
        if (!leafMaterials.isEmpty()
                && !(shape instanceof Composite c && c.leafCount() == leafMaterials.size())) {
            throw new IllegalArgumentException("one material per leaf of a composite shape is needed: "
                    + leafMaterials.size() + " for " + shape);
        }
    }

    /** A shape with one material (null: to be inherited). */
    public SceneObject(String kind, Shape shape, Material material) {
        this(kind, shape, material, List.of());
    }

    /** The material of leaf {@code leaf} of the shape (of the shape itself when it has one material). */
    public Material material(int leaf) {
        if (leafMaterials.isEmpty()) {
            return material;
        }
        Material m = leafMaterials.get(leaf);
        return m != null ? m : material;
    }

    /** The number of leaves of the shape: its composite's, or 1. */
    public int leafCount() {
        return shape instanceof Composite c ? c.leafCount() : 1;
    }

    /** The material of every leaf, in order (entries null where still to be inherited). */
    public List<Material> leafMaterialList() {
        if (leafMaterials.isEmpty()) {
            return Collections.nCopies(leafCount(), material);
        }
        List<Material> all = new ArrayList<>(leafMaterials.size());
        for (int i = 0; i < leafMaterials.size(); i++) {
            all.add(material(i));
        }
        return all;
    }

    /** The same object where every missing material (its own, its leaves') is {@code m}. */
    public SceneObject inheriting(Material m) {
        if (isResolved() || m == null) {
            return this;
        }
        List<Material> leaves = new ArrayList<>(leafMaterials.size());
        for (Material l : leafMaterials) {
            leaves.add(l != null ? l : material != null ? material : m);
        }
        return new SceneObject(kind, shape, material != null ? material : m, leaves);
    }

    /** Whether every material is known: the object's and its leaves'. */
    public boolean isResolved() {
        return material != null && !leafMaterials.contains(null);
    }
}
