package raytracer.lang.statements;

import java.util.List;
import raytracer.geometry.Cylinder;
import raytracer.lang.Fields;
import raytracer.lang.ObjectKind;
import raytracer.math.Transform;
import raytracer.math.Vec3;
import raytracer.scene.SceneObject;
import raytracer.shading.Material;

/**
 * {@code cylinder { base A  cap B  radius R }}: closed by its end discs, a solid; {@code open}
 * leaves the discs out.
 */
public final class CylinderStatement implements ObjectKind {

    @Override
    public String keyword() {
        return "cylinder";
    }

    @Override
    public List<String> fields() {
        return ObjectKind.fields("base", "cap", "radius", "open");
    }

    @Override
    public List<String> flags() {
        return List.of("open");
    }

    @Override
    public SceneObject build(Fields f, Context context) {
        Vec3 base = f.vector("base", null, false);
        Vec3 cap = f.vector("cap", null, false);
        Double radius = f.number("radius", null, v -> v > 0, "must be positive");
        boolean open = f.flag("open");
        Material m = f.optionalMaterial(MATERIAL);
        f.inRange("base", base);
        f.inRange("cap", cap);
        f.inRange("radius", radius);
        if (base != null && cap != null && base.equals(cap)) {
            f.errorAtValue("cap", "cap must differ from base: the cylinder would have no axis");
        }
        Transform t = ObjectKind.transform(f);
        if (!f.ok()) {
            return null;
        }
        return object(f, () -> Cylinder.of(base, cap, radius, open, t), m);
    }
}
