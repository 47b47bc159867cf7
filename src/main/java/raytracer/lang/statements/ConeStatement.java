package raytracer.lang.statements;

import java.util.List;
import raytracer.geometry.Cone;
import raytracer.lang.Fields;
import raytracer.lang.ObjectKind;
import raytracer.math.Transform;
import raytracer.math.Vec3;
import raytracer.scene.SceneObject;
import raytracer.shading.Material;

/**
 * {@code cone { base A  base_radius R0  cap B  cap_radius R1 }}: a truncated cone (an apex where
 * a radius is 0), closed by its end discs, a solid; {@code open} leaves the discs out.
 */
public final class ConeStatement implements ObjectKind {

    @Override
    public String keyword() {
        return "cone";
    }

    @Override
    public List<String> fields() {
        return ObjectKind.fields("base", "base_radius", "cap", "cap_radius", "open");
    }

    @Override
    public List<String> flags() {
        return List.of("open");
    }

    @Override
    public SceneObject build(Fields f, Context context) {
        Vec3 base = f.vector("base", null, false);
        Double r0 = f.number("base_radius", null, v -> v >= 0, "must not be negative");
        Vec3 cap = f.vector("cap", null, false);
        Double r1 = f.number("cap_radius", 0.0, v -> v >= 0, "must not be negative");
        boolean open = f.flag("open");
        Material m = f.optionalMaterial(MATERIAL);
        f.inRange("base", base);
        f.inRange("cap", cap);
        f.inRange("base_radius", r0);
        f.inRange("cap_radius", r1);
        if (r0 != null && r1 != null && r0 == 0 && r1 == 0) {
            f.errorAtValue("base_radius", "base_radius and cap_radius are both 0: the cone would be a line");
        }
        if (base != null && cap != null && base.equals(cap)) {
            f.errorAtValue("cap", "cap must differ from base: the cone would have no axis");
        }
        Transform t = ObjectKind.transform(f);
        if (!f.ok()) {
            return null;
        }
        return object(f, () -> Cone.of(base, r0, cap, r1, open, t), m);
    }
}
