package raytracer.lang.statements;

import java.util.List;
import raytracer.geometry.Sphere;
import raytracer.geometry.Transformed;
import raytracer.lang.Fields;
import raytracer.lang.ObjectKind;
import raytracer.math.Transform;
import raytracer.math.Vec3;
import raytracer.scene.SceneObject;
import raytracer.shading.Material;

/**
 * {@code sphere { center C  radius R }}. Under a uniform scale (with any rotation and translation)
 * the sphere is moved exactly; any other scale makes an ellipsoid, the sphere seen through its
 * transform.
 */
public final class SphereStatement implements ObjectKind {

    @Override
    public String keyword() {
        return "sphere";
    }

    @Override
    public List<String> fields() {
        return ObjectKind.fields("center", "radius");
    }

    @Override
    public SceneObject build(Fields f, Context context) {
        Vec3 center = f.vector("center", null, false);
        Double radius = f.number("radius", null, v -> v > 0, "must be positive");
        Material m = f.optionalMaterial(MATERIAL);
        f.inRange("center", center);
        f.inRange("radius", radius);
        Transform t = ObjectKind.transform(f);
        if (!f.ok()) {
            return null;
        }
        double k = t.uniformScale();
        if (Double.isNaN(k)) { // an ellipsoid: the sphere seen through the transform
            return object(f, () -> new Transformed(new Sphere(center, radius), t), m);
        }
        return object(f, () -> new Sphere(t.point(center), radius * k), m);
    }
}
