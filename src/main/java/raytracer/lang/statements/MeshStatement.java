package raytracer.lang.statements;

import java.nio.file.InvalidPathException;
import raytracer.input.InputException;
import java.util.List;
import raytracer.geometry.TriangleMesh;
import raytracer.lang.Fields;
import raytracer.lang.ObjectKind;
import raytracer.math.Transform;
import raytracer.mesh.ObjException;
import raytracer.mesh.ObjReader;
import raytracer.scene.SceneObject;
import raytracer.shading.Material;

/** {@code mesh { file "NAME.obj"  shading "flat" | "smooth" }}: a triangle mesh read from a Wavefront OBJ file. */
public final class MeshStatement implements ObjectKind {

    /** The values of the shading field. */
    private static final List<String> SHADINGS = List.of("flat", "smooth");

    @Override
    public String keyword() {
        return "mesh";
    }

    @Override
    public List<String> fields() {
        return List.of("file", MATERIAL, "shading", "scale", "rotate", "translate");
    }

    @Override
    public List<String> valueWords() {
        return SHADINGS;
    }

    @Override
    public SceneObject build(Fields f, Context context) {
        String file = f.string("file", null);
        Material m = f.optionalMaterial(MATERIAL);
        String shading = f.string("shading", "flat");
        if (shading != null && !SHADINGS.contains(shading)) {
            f.errorAtValue("shading", "shading must be \"flat\" or \"smooth\", found \"" + shading + "\"");
        }
        Transform t = ObjectKind.transform(f);
        if (!f.ok()) {
            return null;
        }
        if (file.isEmpty()) {
            f.errorAtValue("file", "file must name an OBJ file");
            return null;
        }
        byte[] data;
        try {
            data = context.files().read(file, ObjReader.LIMIT);
        } catch (InvalidPathException e) {
            f.errorAtValue("file", "invalid file name \"" + file + "\": " + e.getMessage());
            return null;
        } catch (InputException e) {
            f.errorAtValue("file", "cannot load the mesh: " + ObjReader.unreadable(file, e).getMessage());
            return null;
        }
        TriangleMesh mesh;
        try {
            mesh = ObjReader.parseData(data, file, shading.equals("smooth")).mesh();
        } catch (ObjException e) {
            f.errorAtValue("file", "cannot load the mesh: " + e.getMessage());
            return null;
        }
        if (shading.equals("smooth") && !mesh.hasNormals()) {
            f.errorAtValue("shading", "shading \"smooth\" needs vertex normals at every face corner, and "
                    + file + " has none (or not everywhere): use shading \"flat\"");
            return null;
        }
        return object(f, () -> mesh.transformed(t), m);
    }
}
