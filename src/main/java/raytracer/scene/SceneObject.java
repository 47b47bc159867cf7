package raytracer.scene;

import java.util.Objects;
import raytracer.geometry.Shape;
import raytracer.shading.Material;

/**
 * A shape with its material. Immutable.
 *
 * @param kind the statement that made it ({@code "sphere"}, {@code "plane"}, ...), for messages and
 *             for the pixel inspector
 */
public record SceneObject(String kind, Shape shape, Material material) {
    public SceneObject {
        Objects.requireNonNull(kind);
        Objects.requireNonNull(shape);
        Objects.requireNonNull(material);
    }
}
