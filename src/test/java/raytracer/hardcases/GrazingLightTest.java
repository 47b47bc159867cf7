package raytracer.hardcases;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import raytracer.geometry.Plane;
import raytracer.geometry.Sphere;
import raytracer.lang.SceneParser;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.scene.Camera;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.Material;
import raytracer.shading.WhittedMaterial;

/**
 * Hard case 7: shadow acne at grazing light. A plane, a sphere and a tessellated sphere, each
 * alone in its scene, lit by a light 85 to 89.9 degrees from the normal: every lit pixel must
 * have exactly the value of the formula with the light visible (no pixel shadowed by its own
 * surface), and every mirror ray must see the background (no surface reflecting itself).
 *
 * <p>Each scene is rendered at several scales: the same geometry in units of 1e-5, 1 and 1e10.
 * The project's offsets scale with the coordinates, so its images are the same at every scale;
 * a fixed {@code t > 1e-4} is right only for a band of scales.
 */
class GrazingLightTest {

    static final int SIZE = 64;
    static final Material MIRROR = new WhittedMaterial(new Rgb(0.9, 0.8, 0.7), 0.7, 0.3, 20);
    static final Rgb SKY = new Rgb(0.2, 0.4, 0.6);
    /** A tilted plane's frame: normal N and two tangents. */
    static final Vec3 N = new Vec3(0.1, 1, 0.2).normalized(), T1 = N.cross(Vec3.Z).normalized(), T2 = N.cross(T1);

    static Vec3 light(double degreesFromNormal) {
        double a = Math.toRadians(degreesFromNormal);
        return N.times(Math.cos(a)).plus(T2.times(Math.sin(a))).plus(T1.times(0.1 * Math.sin(a)));
    }

    /**
     * @param kind  plane, sphere or mesh
     * @param angle the light's angle from the plane's normal (the sphere and the mesh have every
     *              angle along their terminator)
     * @param scale the unit of every coordinate
     */
    static Scene scene(String kind, double angle, double scale) {
        List<SceneObject> objects;
        Camera camera;
        if (kind.equals("plane")) {
            // Eye 0.02 above the plane, looking along it: view rays meet it 80 to 89.9 degrees from N.
            camera = new Camera(N.times(0.02 * scale), T1.times(-5 * scale).minus(N.times(0.5 * scale)), N, 60);
            objects = List.of(HardScenes.object("plane", new Plane(T1.times(scale), N), MIRROR));
        } else {
            // Seen from +z with the light from +x: the terminator runs down the middle of the disc.
            camera = new Camera(new Vec3(0, 0.5, 4).times(scale), Vec3.ZERO, Vec3.Y, 36);
            objects = kind.equals("sphere")
                    ? List.of(HardScenes.object("sphere", new Sphere(Vec3.ZERO, scale), MIRROR))
                    : Meshes.uvSphere(Vec3.ZERO, scale, 16, 32).stream()
                            .map(t -> HardScenes.object("triangle", t, MIRROR)).toList();
        }
        Vec3 l = kind.equals("plane") ? light(angle) : new Vec3(1, 0.1, 0.05);
        return new Scene(RenderSettings.DEFAULT.withSize(SIZE, SIZE), camera, Rgb.gray(0.1), SKY,
                List.of(HardScenes.light(l, 0.9)), objects);
    }

    static final double TOLERANCE = 1e-9;
    static final double COS_85 = Math.cos(Math.toRadians(85));

    @ParameterizedTest(name = "{0}, light {1} degrees from the normal, unit {2}")
    @CsvSource({"plane, 85, 1", "plane, 89, 1", "plane, 89.9, 1", "plane, 89.9, 1e-5", "plane, 89.9, 1e10",
        "sphere, 89, 1", "sphere, 89, 1e-5", "sphere, 89, 1e10", "mesh, 89, 1", "mesh, 89, 1e-5", "mesh, 89, 1e10"})
    void everyLitPixelSeesTheLightAndEveryMirrorTheSky(String kind, double angle, double scale) {
        Scene scene = scene(kind, angle, scale);
        ModelOracle.Comparison ours = ModelOracle.compare(scene, Renders.project(scene), TOLERANCE, COS_85);
        assertEquals(0, ours.wrong(), ours.toString());
        assertTrue(ours.grazingPixels() > (kind.equals("plane") ? SIZE * SIZE / 3 : 50), ours.toString());
    }

    /** The textbook methods with secondary rays from the hit point and t > 0: surfaces shadow themselves. */
    @ParameterizedTest(name = "{0}")
    @CsvSource({"plane, 89.9", "sphere, 89", "mesh, 89"})
    void withoutAnEpsilonSurfacesShadowThemselves(String kind, double angle) {
        Scene scene = scene(kind, angle, 1);
        ModelOracle.Comparison raw = ModelOracle.compare(scene, Renders.textbookWithoutEpsilon(scene), TOLERANCE,
                COS_85);
        assertTrue(raw.wrong() > raw.surfacePixels() / 10, raw.toString());
    }

    /**
     * A fixed t > 1e-4 works at unit scale; at 1e10 the rounding of hit points exceeds it (acne),
     * at 1e-5 it exceeds the whole scene (the camera sees nothing).
     */
    @ParameterizedTest(name = "{0}, unit {2}")
    @CsvSource({"plane, 89.9, 1e10", "plane, 89.9, 1e-5", "sphere, 89, 1e10", "sphere, 89, 1e-5", "mesh, 89, 1e10",
        "mesh, 89, 1e-5"})
    void aFixedEpsilonHoldsOnlyAtSomeScales(String kind, double angle, double scale) {
        Scene unit = scene(kind, angle, 1);
        assertEquals(0, ModelOracle.compare(unit, Renders.textbook(unit), TOLERANCE, COS_85).wrong());
        Scene scaled = scene(kind, angle, scale);
        ModelOracle.Comparison textbook = ModelOracle.compare(scaled, Renders.textbook(scaled), TOLERANCE, COS_85);
        assertTrue(textbook.wrong() > 20, textbook.toString());
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource({"grazing-plane, 2000", "grazing-sphere, 50", "grazing-mesh, 50"})
    void theSceneFiles(String name, int grazing) throws Exception {
        Scene scene = SceneParser.parse(Path.of("scenes/hard/" + name + ".scene"));
        ModelOracle.Comparison ours = ModelOracle.compare(scene, Renders.project(scene), TOLERANCE, COS_85);
        assertEquals(0, ours.wrong(), ours.toString());
        assertTrue(ours.grazingPixels() >= grazing, ours.toString());
    }
}
