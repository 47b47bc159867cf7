package raytracer.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import raytracer.accel.Bvh;
import raytracer.cli.BenchScenes;
import raytracer.geometry.Shape;
import raytracer.geometry.ShapeList;
import raytracer.geometry.Sphere;
import raytracer.geometry.Triangle;
import raytracer.lang.SceneParser;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.mesh.ProceduralMesh;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.Material;
import raytracer.shading.WhittedMaterial;

/** The BVH gives the image of the plain list, bit for bit, on every scene. */
class BvhImageTest {

    private static List<Shape> shapes(Scene s) {
        return s.objects().stream().map(SceneObject::shape).toList();
    }

    /** Renders with the list and with the hierarchy and compares every channel of every pixel. */
    static void assertSameImage(Scene scene) {
        PreparedScene list = new PreparedScene(scene, new ShapeList(shapes(scene)));
        PreparedScene bvh = new PreparedScene(scene, Bvh.build(shapes(scene)));
        Framebuffer a = Renderer.start(list, 2, TileListener.NONE).await().framebuffer();
        Framebuffer b = Renderer.start(bvh, 2, TileListener.NONE).await().framebuffer();
        int lit = 0;
        for (int y = 0; y < a.height(); y++) {
            for (int x = 0; x < a.width(); x++) {
                assertEquals(a.rgb8(x, y), b.rgb8(x, y), "pixel " + x + "," + y);
                for (int c = 0; c < 3; c++) {
                    assertEquals(a.get(x, y, c), b.get(x, y, c), "pixel " + x + "," + y);
                }
                lit += a.rgb8(x, y) != 0 ? 1 : 0;
            }
        }
        assertTrue(lit > a.width() * a.height() / 10, "the image is nearly black: the comparison would mean little");
    }

    static Stream<Path> sceneFiles() throws IOException {
        try (Stream<Path> s = Files.walk(Path.of("scenes"))) {
            // scenes/hard/invalid holds files that must fail to parse (hard case 11).
            return s.filter(p -> p.toString().endsWith(".scene") && !p.getParent().endsWith("invalid"))
                    .sorted().toList().stream();
        }
    }

    @ParameterizedTest
    @MethodSource("sceneFiles")
    void everySceneOfTheRepository(Path file) throws Exception {
        Scene s = SceneParser.parse(file);
        // a file of definitions only (scenes/room/materials.scene), made to be included, draws nothing
        org.junit.jupiter.api.Assumptions.assumeFalse(s.objects().isEmpty(), file + " has no object");
        assertSameImage(s.withSettings(s.settings().withSize(96, 72)));
    }

    @Test
    void mirrorsAtFullDepth() {
        assertSameImage(TestScenes.mirrors(96, 72, 5, 1));
    }

    @Test
    void randomSpheresTrianglesAndAMeshWithReflections() {
        SplittableRandom r = new SplittableRandom(3);
        Scene base = TestScenes.mirrors(80, 60, 4, 2);
        List<SceneObject> objects = new ArrayList<>(base.objects());
        Material shiny = new WhittedMaterial(new Rgb(0.8, 0.7, 0.6), 0.5, 0.5, 30);
        for (int i = 0; i < 60; i++) {
            Vec3 c = new Vec3(r.nextDouble(-3, 3), r.nextDouble(-1, 2), r.nextDouble(-6, -1));
            objects.add(new SceneObject("sphere", new Sphere(c, r.nextDouble(0.05, 0.4)), shiny));
            Vec3 d = c.plus(new Vec3(0.3, 0, 0)), e = c.plus(new Vec3(0, 0.3, r.nextDouble(-0.2, 0.2)));
            objects.add(new SceneObject("triangle", new Triangle(c.plus(new Vec3(0, 0, 0.5)), d, e), shiny));
        }
        objects.add(new SceneObject("mesh", ProceduralMesh.bumpySphere(40, 20, new Vec3(0.5, 1.2, -2.5), 0.6), shiny));
        assertSameImage(new Scene(base.settings(), base.camera(), base.ambient(), base.background(), base.lights(),
                objects));
    }

    @Test
    void benchSpheres() throws Exception {
        assertSameImage(BenchScenes.load("spheres", Path.of("none"), 64).scene());
    }

    @Test
    void benchBunny() throws Exception {
        BenchScenes.Loaded bunny = BenchScenes.load("bunny", Path.of("../shared/models"), 48);
        assumeTrue(bunny != null, "shared models are not present");
        assertSameImage(bunny.scene());
    }

    @Test
    void preparedSceneUsesTheListForAHandfulOfShapesAndTheBvhBeyond() throws Exception {
        Scene small = TestScenes.mirrors(8, 8, 1, 1);
        assertInstanceOf(ShapeList.class, new PreparedScene(small).world());
        assertInstanceOf(Bvh.class, new PreparedScene(BenchScenes.load("spheres", Path.of("none"), 8).scene()).world());
    }
}
