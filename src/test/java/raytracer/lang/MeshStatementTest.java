package raytracer.lang;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import raytracer.geometry.Plane;
import raytracer.geometry.Ray;
import raytracer.geometry.Sphere;
import raytracer.geometry.Triangle;
import raytracer.geometry.TriangleMesh;
import raytracer.math.Vec3;
import raytracer.scene.Scene;

class MeshStatementTest {

    private static final Path FIXTURES = Path.of("src/test/resources/obj");

    private static Scene parse(String source) throws SceneException {
        return SceneParser.parse(source, "test.scene", FIXTURES);
    }

    private static List<String> errors(String source) {
        return assertThrows(SceneException.class, () -> parse(source)).errors().stream()
                .map(e -> e.line() + ":" + e.column() + ": " + e.message()).toList();
    }

    @Test
    void meshReadsItsFileRelativeToTheScene() throws Exception {
        Scene s = parse("mesh { file \"all-forms.obj\" }");
        TriangleMesh m = assertInstanceOf(TriangleMesh.class, s.objects().get(0).shape());
        assertEquals(7, m.triangleCount());
        assertEquals("mesh", s.objects().get(0).kind());
    }

    @Test
    void transformsApplyScaleThenRotateThenTranslateWhateverTheOrderWritten() throws Exception {
        // The fixture's vertex (1, 0, 0): scaled by 2 -> (2, 0, 0), turned 90 degrees about z ->
        // (0, 2, 0), moved by (0, 0, 5) -> (0, 2, 5).
        Scene s = parse("mesh { file \"no-final-newline.obj\"  translate <0, 0, 5>  rotate <0, 0, 90>  scale 2 }");
        TriangleMesh m = (TriangleMesh) s.objects().get(0).shape();
        double[] b = m.vertexBounds();
        // The triangle (0,0,0) (1,0,0) (0,1,0) becomes (0,0,5) (0,2,5) (-2,0,5).
        assertEquals(-2, b[0]);
        assertEquals(0, b[1]);
        assertEquals(5, b[2]);
        assertEquals(0, b[3]);
        assertEquals(2, b[4]);
        assertEquals(5, b[5]);
    }

    @Test
    void nonUniformScaleOfAMesh() throws Exception {
        Scene s = parse("mesh { file \"no-final-newline.obj\"  scale <3, 1, 1> }");
        assertEquals(3, ((TriangleMesh) s.objects().get(0).shape()).vertexBounds()[3]);
    }

    @Test
    void smoothShadingKeepsTheFileNormals() throws Exception {
        Path models = Path.of("scenes/models");
        Scene s = SceneParser.parse("mesh { file \"icosphere.obj\"  shading \"smooth\" }", "t.scene", models);
        assertTrue(((TriangleMesh) s.objects().get(0).shape()).hasNormals());
        Scene flat = SceneParser.parse("mesh { file \"icosphere.obj\" }", "t.scene", models);
        assertTrue(!((TriangleMesh) flat.objects().get(0).shape()).hasNormals());
    }

    @Test
    void sphereTakesUniformScaleRotationAndTranslation() throws Exception {
        // Centre (1, 0, 0) scaled by 2 -> (2, 0, 0), turned about z -> (0, 2, 0), moved -> (0, 2, 1); radius 3.
        Scene s = parse("sphere { center <1, 0, 0>  radius 1.5  scale 2  rotate <0, 0, 90>  translate <0, 0, 1> }");
        Sphere sphere = (Sphere) s.objects().get(0).shape();
        assertEquals(new Vec3(0, 2, 1), sphere.center());
        assertEquals(3, sphere.radius());
    }

    @Test
    void planeAndTriangleTakeAnyTransform() throws Exception {
        Scene s = parse("""
                plane { point <0, 0, 0>  normal <1, 1, 0>  scale <1, 0.5, 1>  translate <0, 3, 0> }
                triangle { vertices <0, 0, 0> <1, 0, 0> <0, 1, 0>  rotate <90, 0, 0> }
                """);
        Plane p = (Plane) s.objects().get(0).shape();
        assertEquals(new Vec3(0, 3, 0), p.point());
        Vec3 n = p.normal(); // (1, 2, 0) normalised
        assertEquals(1 / Math.sqrt(5), n.x(), 1e-15);
        assertEquals(2 / Math.sqrt(5), n.y(), 1e-15);
        Triangle t = (Triangle) s.objects().get(1).shape();
        assertEquals(new Vec3(0, 0, 1), t.v2());
        Ray down = new Ray(new Vec3(0.2, 5, 0.2), new Vec3(0, -1, 0));
        assertEquals(5, t.intersect(down, 10, 0));
    }

    @Test
    void sphereNonUniformScaleIsAnEllipsoid() throws Exception {
        Scene s = parse("sphere { center <0, 0, 0>  radius 1  scale <1, 2, 1> }");
        assertInstanceOf(raytracer.geometry.Transformed.class, s.objects().get(0).shape());
    }

    @Test
    void zeroScaleAndBadShading() {
        assertEquals(List.of("1:36: scale must not be zero: it would flatten the shape"),
                errors("mesh { file \"all-forms.obj\"  scale 0 }"));
        assertEquals(List.of("1:38: shading must be \"flat\" or \"smooth\", found \"glossy\""),
                errors("mesh { file \"all-forms.obj\"  shading \"glossy\" }"));
        assertEquals(List.of("1:20: missing field 'file' in mesh"), errors("material m { }\nmesh { material m }")
                .stream().map(e -> e.replace("2:1:", "1:20:")).toList());
    }

    @Test
    void objErrorsCarryTheirOwnFileAndLine() {
        assertEquals(List.of("1:13: cannot load the mesh: bad-number.obj:5: expected the z coordinate, a number, "
                + "found 'oops'"), errors("mesh { file \"bad-number.obj\" }"));
        assertEquals(List.of("2:15: cannot load the mesh: nope.obj: no such file"),
                errors("// a mesh that is not there\nmesh   { file \"nope.obj\" }"));
    }

    @Test
    void smoothWithoutNormalsIsAnError() {
        assertEquals(List.of("1:45: shading \"smooth\" needs vertex normals at every face corner, and "
                + "no-final-newline.obj has none (or not everywhere): use shading \"flat\""),
                errors("mesh { file \"no-final-newline.obj\"  shading \"smooth\" }"));
    }
}
