package raytracer.lang;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static raytracer.lang.SceneSources.parse;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import raytracer.geometry.Plane;
import raytracer.geometry.Sphere;
import raytracer.geometry.Triangle;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.scene.Camera;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.DirectionalLight;
import raytracer.shading.Material;
import raytracer.shading.WhittedMaterial;

/** Scenes that are valid, and the values they must build. */
class SceneParserTest {

    private static final String SPHERE = "sphere { center <0, 0, 0> radius 1 ";

    private static Sphere sphere(Scene s, int i) {
        return assertInstanceOf(Sphere.class, s.objects().get(i).shape());
    }

    private static Material onlyMaterial(String source) throws SceneException {
        Scene s = parse(source);
        assertEquals(1, s.objects().size());
        return s.objects().get(0).material();
    }

    @Test
    void specExampleBuildsExactlyTheValuesItWrites() throws Exception {
        Path file = Path.of("src/test/resources/raytracer/lang/spec-example.scene");
        Scene s = SceneParser.parse(file);

        assertEquals(new RenderSettings(640, 480, 5, 1), s.settings());
        assertEquals(Camera.reference(5, 60), s.camera());
        assertEquals(new Vec3(0, 0, 5), s.camera().position());
        assertEquals(Rgb.gray(0.1), s.ambient());
        assertEquals(Rgb.BLACK, s.background());

        assertEquals(1, s.lights().size());
        DirectionalLight light = (DirectionalLight) s.lights().get(0);
        double third = 1 / Math.sqrt(3);
        assertEquals(third, light.direction().x(), 1e-15);
        assertEquals(third, light.direction().y(), 1e-15);
        assertEquals(third, light.direction().z(), 1e-15);
        assertEquals(Rgb.gray(0.9), light.intensity());

        Material chrome = new WhittedMaterial(Rgb.gray(0.9), 0.2, 0.8, 200);
        List<SceneObject> objects = s.objects();
        assertEquals(3, objects.size());

        assertEquals("sphere", objects.get(0).kind());
        Sphere sphere = sphere(s, 0);
        assertEquals(new Vec3(0, 0, -3), sphere.center());
        assertEquals(1, sphere.radius());
        assertEquals(chrome, objects.get(0).material());

        assertEquals("plane", objects.get(1).kind());
        Plane plane = assertInstanceOf(Plane.class, objects.get(1).shape());
        assertEquals(new Vec3(0, -1, 0), plane.point());
        assertEquals(new Vec3(0, 1, 0), plane.normal());
        assertEquals(new WhittedMaterial(Rgb.WHITE, 0.8, 0, 1), objects.get(1).material());

        assertEquals("triangle", objects.get(2).kind());
        Triangle t = assertInstanceOf(Triangle.class, objects.get(2).shape());
        assertEquals(new Vec3(-1, 0, 0), t.v0());
        assertEquals(new Vec3(1, 0, 0), t.v1());
        assertEquals(new Vec3(0, 1, 0), t.v2());
        assertEquals(new Vec3(0, 0, 1), t.normal());
        // One named material, shared by every object that names it.
        assertSame(objects.get(0).material(), objects.get(2).material());
    }

    @Test
    void anEmptySceneTakesEveryDefault() throws Exception {
        Scene s = parse("// nothing but a comment\n");
        assertEquals(new RenderSettings(640, 480, 5, 1), s.settings());
        assertEquals(RenderSettings.DEFAULT, s.settings());
        assertEquals(Camera.reference(5, 60), s.camera());
        assertEquals(Rgb.BLACK, s.ambient());
        assertEquals(Rgb.BLACK, s.background());
        assertTrue(s.lights().isEmpty());
        assertTrue(s.objects().isEmpty());
    }

    @Test
    void emptyBlocksTakeTheirStatementsDefaults() throws Exception {
        Scene s = parse("image { } camera { } render { } light directional { direction <0, 1, 0> }");
        assertEquals(RenderSettings.DEFAULT, s.settings());
        assertEquals(Scene.DEFAULT_CAMERA, s.camera());
        assertEquals(Rgb.WHITE, s.lights().get(0).intensity());
    }

    @Test
    void partialSettingsKeepTheOtherDefaults() throws Exception {
        Scene s = parse("image { height 100 } render { samples 3 } camera { fov 90 }");
        assertEquals(new RenderSettings(640, 100, 5, 3), s.settings());
        assertEquals(Camera.reference(5, 90), s.camera());
        s = parse("image { width 100 } render { depth 0 } camera { distance 2 }");
        assertEquals(new RenderSettings(100, 480, 0, 1), s.settings());
        assertEquals(Camera.reference(2, 60), s.camera());
    }

    @Test
    void materialFieldsHaveDefaultsOfAWhiteDiffuseSurface() throws Exception {
        assertEquals(new WhittedMaterial(Rgb.WHITE, 1, 0, 1), onlyMaterial(SPHERE + "}"));
        assertEquals(Material.DEFAULT, onlyMaterial(SPHERE + "material { } }"));
        assertEquals(new WhittedMaterial(Rgb.WHITE, 1, 0.5, 1), onlyMaterial("material m { ks 0.5 } " + SPHERE + "material m }"));
        assertEquals(new WhittedMaterial(Rgb.gray(0.25), 0.5, 0.5, 8),
                onlyMaterial(SPHERE + "material { n 8 ks 0.5 kd 0.5 color 0.25 } }"));
    }

    @Test
    void namedMaterialsAreSharedAndInlineOnesAreTheirOwn() throws Exception {
        Scene s = parse("""
                material red { color rgb(1, 0, 0) }
                sphere { center <0, 0, 0> radius 1 material red }
                sphere { center <2, 0, 0> radius 1 material { color rgb(1, 0, 0) } }
                sphere { center <4, 0, 0> radius 1 material red }
                """);
        Material red = new WhittedMaterial(new Rgb(1, 0, 0), 1, 0, 1);
        assertEquals(red, s.objects().get(0).material());
        assertEquals(red, s.objects().get(1).material());
        assertSame(s.objects().get(0).material(), s.objects().get(2).material());
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = ';', value = {
        "-2;    -2",
        "+3;    3",
        ".5;    0.5",
        "5.;    5",
        "1e-3;  0.001",
        "2.5E+2; 250",
        "2.5e2; 250",
        "-.25e1; -2.5",
        "007;   7",
        "0;     0",
    })
    void everyNumberFormReadsAsItsValue(String literal, double expected) throws Exception {
        Scene s = parse("sphere { center <" + literal + ", 0, 0> radius 1 }");
        assertEquals(expected, sphere(s, 0).center().x());
    }

    @Test
    void vectorComponentsTakeEveryNumberForm() throws Exception {
        Scene s = parse("sphere { center <-2, +3, .5> radius 5. }");
        assertEquals(new Vec3(-2, 3, 0.5), sphere(s, 0).center());
        assertEquals(5, sphere(s, 0).radius());
        assertEquals(new WhittedMaterial(Rgb.WHITE, 0.001, 1, 250), onlyMaterial(SPHERE + "material { kd 1e-3 ks 1E0 n 2.5E+2 } }"));
    }

    @ParameterizedTest(name = "width {0}")
    @CsvSource({"640", "640.", "640.0", "6.4e2", "+640"})
    void integerFieldsAcceptAnyNumberWithAWholeValue(String literal) throws Exception {
        assertEquals(640, parse("image { width " + literal + " height 10 }").settings().width());
    }

    @Test
    void directionsAndNormalsAreNormalised() throws Exception {
        Scene s = parse("light directional { direction <0, 3, 4> } plane { point <0, 0, 0> normal <0, 0, -2> }");
        assertEquals(new Vec3(0, 0.6, 0.8), ((DirectionalLight) s.lights().get(0)).direction());
        assertEquals(new Vec3(0, 0, -1), ((Plane) s.objects().get(0).shape()).normal());
    }

    @Test
    void colourFormsAndShorthands() throws Exception {
        assertEquals(Rgb.gray(0.5), onlyMaterial(SPHERE + "material { color 0.5 } }").color());
        assertEquals(new Rgb(0.25, 0.5, 1), onlyMaterial(SPHERE + "material { color rgb(0.25, .5, 1) } }").color());
        assertEquals(new Rgb(1, 128 / 255.0, 0), onlyMaterial(SPHERE + "material { color #FF8000 } }").color());
        assertEquals(new Rgb(0, 1, 17 / 255.0), onlyMaterial(SPHERE + "material { color #00ff11 } }").color());

        assertEquals(new Rgb(0.1, 0.1, 0.2), parse("ambient rgb(0.1, 0.1, 0.2)").ambient());
        assertEquals(Rgb.gray(0.3), parse("ambient 0.3").ambient());
        assertEquals(new Rgb(0, 0, 1), parse("background #0000ff").background());
        assertEquals(Rgb.gray(1), parse("background 1").background());
        assertEquals(new Rgb(0.5, 0.25, 0),
                parse("light directional { direction <1, 0, 0> intensity rgb(0.5, 0.25, 0) }").lights().get(0).intensity());
        assertEquals(Rgb.gray(0.7),
                parse("light directional { intensity 0.7 direction <1, 0, 0> }").lights().get(0).intensity());
    }

    @Test
    void theGeneralCameraMapsToTheCameraRecord() throws Exception {
        Scene s = parse("camera { position <1, 2, 3>  look_at <0, 1, 0>  up <0, 0, 1>  fov 45 }");
        assertEquals(new Camera(new Vec3(1, 2, 3), new Vec3(0, 1, 0), new Vec3(0, 0, 1), 45), s.camera());
    }

    @Test
    void theGeneralCameraLooksAtTheOriginWithYUpByDefault() throws Exception {
        Scene s = parse("camera { position <0, 2, 8> }");
        assertEquals(new Camera(new Vec3(0, 2, 8), Vec3.ZERO, Vec3.Y, 60), s.camera());
    }

    @Test
    void aGeneralCameraOnPlusZIsTheDefaultReferenceCamera() throws Exception {
        assertEquals(Scene.DEFAULT_CAMERA, parse("camera { position <0, 0, 5> }").camera());
    }

    @Test
    void theReferenceCameraIsOnPlusZAtItsDistance() throws Exception {
        Camera c = parse("camera { fov 40 distance 7.5 }").camera();
        assertEquals(Camera.reference(7.5, 40), c);
        assertEquals(new Vec3(0, 0, 7.5), c.position());
        assertEquals(Vec3.ZERO, c.lookAt());
    }

    @Test
    void renderSettingsAreRead() throws Exception {
        assertEquals(new RenderSettings(640, 480, 3, 4), parse("render { samples 4 depth 3 }").settings());
        assertEquals(RenderSettings.MAX_DEPTH,
                parse("render { depth " + RenderSettings.MAX_DEPTH + " }").settings().depth());
        assertEquals(new RenderSettings(RenderSettings.MAX_SIZE, 1, 5, RenderSettings.MAX_SAMPLES),
                parse("image { width 16384 height 1 } render { samples 64 }").settings());
    }

    @Test
    void fieldsAndStatementsInAnyOrderGiveTheSameScene() throws Exception {
        Scene a = parse("""
                image { width 320 height 200 }
                material m { color 0.5 kd 0.5 ks 0.5 n 10 }
                sphere { center <0, 0, -3> radius 2 material m }
                light directional { direction <1, 1, 0> intensity 0.5 }
                ambient 0.2
                """);
        Scene b = parse("""
                ambient 0.2
                light directional { intensity 0.5 direction <1, 1, 0> }
                material m { n 10 ks 0.5 kd 0.5 color 0.5 }
                sphere { material m radius 2 center <0, 0, -3> }
                image { height 200 width 320 }
                """);
        assertEquals(a.settings(), b.settings());
        assertEquals(a.ambient(), b.ambient());
        assertEquals(a.lights(), b.lights());
        assertEquals(a.objects().get(0).material(), b.objects().get(0).material());
        assertEquals(sphere(a, 0).center(), sphere(b, 0).center());
        assertEquals(sphere(a, 0).radius(), sphere(b, 0).radius());
    }

    @Test
    void objectsKeepTheOrderOfTheFile() throws Exception {
        Scene s = parse("plane { point <0,0,0> normal <0,1,0> } " + SPHERE + "} "
                + "triangle { vertices <0,0,0> <1,0,0> <0,1,0> } " + SPHERE + "}");
        assertEquals(List.of("plane", "sphere", "triangle", "sphere"),
                s.objects().stream().map(SceneObject::kind).toList());
    }

    @Test
    void commentsAndWhitespaceGoAnywhereBetweenTokens() throws Exception {
        Scene s = parse("""
                /* a block comment
                   over several lines */ sphere /* here */ {
                    center <0, /* inside a vector */ 0, -3> // to the end of the line
                \tradius\t2   /**/ }
                // last line without a newline""");
        assertEquals(new Vec3(0, 0, -3), sphere(s, 0).center());
        assertEquals(2, sphere(s, 0).radius());
    }

    @Test
    void windowsLineEndingsAndAByteOrderMarkAreAccepted() throws Exception {
        Scene s = parse("\uFEFFimage {\r\n  width 10\r\n  height 20\r\n}\r\n");
        assertEquals(10, s.settings().width());
        assertEquals(20, s.settings().height());
    }

    @Test
    void manyLightsAndObjects() throws Exception {
        StringBuilder sb = new StringBuilder();
        for (int i = 0; i < 100; i++) {
            sb.append("light directional { direction <1, ").append(i).append(", 0> intensity 0.01 }\n");
            sb.append("sphere { center <").append(i).append(", 0, 0> radius 0.5 }\n");
        }
        Scene s = parse(sb.toString());
        assertEquals(100, s.lights().size());
        assertEquals(100, s.objects().size());
        assertEquals(new Vec3(99, 0, 0), sphere(s, 99).center());
    }
}
