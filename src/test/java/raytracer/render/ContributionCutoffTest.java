package raytracer.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import raytracer.accuracy.StudyScenes;
import raytracer.geometry.Plane;
import raytracer.geometry.Sphere;
import raytracer.lang.SceneParser;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.scene.Camera;
import raytracer.scene.Cutoff;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.DirectionalLight;
import raytracer.shading.Material;
import raytracer.shading.WhittedMaterial;

/** The contribution cutoff: its derived thresholds, its exact effect, and that it changes no pixel by more than 1/255. */
class ContributionCutoffTest {

    private static final double E = ContributionCutoff.MAX_ERROR;

    @Test
    void automaticThresholdsFollowTheRadianceBoundComputedByHand() {
        // One white material, kd 0.5, ks 0.5; ambient 0.2; one light of 1. Local term bound
        // L = 1 (0.5 * 0.2 + (0.5 + 0.5) * 1) = 1.1 and ks C = 0.5, so
        // R_0 = 1.1, R_1 = 1.1 + 0.5 * 1.1 = 1.65, R_2 = 1.1 + 0.5 * 1.65 = 1.925.
        Material m = new WhittedMaterial(Rgb.WHITE, 0.5, 0.5, 10);
        double[] t = ContributionCutoff.thresholds(Cutoff.AUTO, 3, new Material[] {m}, 0.2, 0.2, 0.2,
                new double[] {1, 1, 1}, 0, 0, 0);
        // After bounce b the next ray may still reflect 3 - b - 1 times.
        assertArrayEquals(new double[] {E / 1.925, E / 1.65, E / 1.1}, t, 1e-15);
    }

    @Test
    void boundTakesTheBrightestChannelMaterialAndBackground() {
        Material dim = new WhittedMaterial(new Rgb(0.1, 0.2, 0.3), 1, 0, 1);    // L = (0.1, 0.2, 0.3) * (0.1 + 0.5)
        Material shiny = new WhittedMaterial(new Rgb(0.5, 0, 0), 0.2, 0.8, 5);  // L_r = 0.5 (0.02 + 0.5) = 0.26
        double[] r = ContributionCutoff.radianceBounds(2, new Material[] {dim, shiny, dim},
                new double[] {0.1, 0.1, 0.1}, new double[] {0.5, 0.5, 0.5}, new double[] {0, 0, 0.05});
        // R_0 = max channel of max(bg, L) = max(0.26, 0.18 (blue of dim), 0.05) = 0.26;
        // R_1 red = max(0.06, 0.26 + 0.4 * 0.26) = 0.364.
        assertEquals(0.26, r[0], 1e-15);
        assertEquals(0.364, r[1], 1e-15);
        // A bright background dominates.
        double[] bg = ContributionCutoff.radianceBounds(1, new Material[] {dim}, new double[] {0, 0, 0},
                new double[] {0, 0, 0}, new double[] {3, 0, 0});
        assertEquals(3, bg[0], 0);
    }

    @Test
    void offAndFixedThresholds() {
        Material m = Material.DEFAULT;
        double[] z = {0, 0, 0};
        assertArrayEquals(new double[4], ContributionCutoff.thresholds(Cutoff.OFF, 4, new Material[] {m}, 0, 0, 0, z, 0, 0, 0));
        assertArrayEquals(new double[] {0.25, 0.25}, ContributionCutoff.thresholds(Cutoff.weight(0.25), 2,
                new Material[] {m}, 0, 0, 0, z, 0, 0, 0));
        // No light anywhere: a cut path loses nothing, so the threshold is infinite.
        assertEquals(Double.POSITIVE_INFINITY, ContributionCutoff.thresholds(Cutoff.AUTO, 1, new Material[] {m},
                0, 0, 0, z, 0, 0, 0)[0]);
    }

    /** Mirrors everywhere with ks C = 0.5 in every channel, in a closed box of planes. */
    private static Scene box(RenderSettings settings) {
        Material mirror = new WhittedMaterial(Rgb.WHITE, 0.5, 0.5, 20);
        List<SceneObject> objects = List.of(
                new SceneObject("plane", new Plane(new Vec3(0, -1.5, 0), Vec3.Y), mirror),
                new SceneObject("plane", new Plane(new Vec3(0, 2, 0), Vec3.Y.negate()), mirror),
                new SceneObject("plane", new Plane(new Vec3(-2.5, 0, 0), Vec3.X), mirror),
                new SceneObject("plane", new Plane(new Vec3(2.5, 0, 0), Vec3.X.negate()), mirror),
                new SceneObject("plane", new Plane(new Vec3(0, 0, -3), Vec3.Z), mirror),
                new SceneObject("sphere", new Sphere(new Vec3(0.3, -0.4, -1), 0.8), mirror));
        return new Scene(settings, Camera.reference(5, 60), Rgb.gray(0.2), Rgb.BLACK,
                List.of(new DirectionalLight(new Vec3(0.2, 1, 0.5), Rgb.gray(0.6))), objects);
    }

    @Test
    void aFixedWeightStopsEachPathAtTheBounceWhereItsWeightFallsBelow() {
        // Weights 0.5, 0.25, 0.125...: with a threshold of 0.2 a path stops after its third ray,
        // exactly as with depth 2 and no cutoff.
        RenderSettings s = RenderSettings.DEFAULT.withSize(32, 24);
        Framebuffer cut = Renderer.render(box(s.withDepth(8).withCutoff(Cutoff.weight(0.2))), 2).framebuffer();
        Framebuffer two = Renderer.render(box(s.withDepth(2).withCutoff(Cutoff.OFF)), 2).framebuffer();
        Framebuffer three = Renderer.render(box(s.withDepth(3).withCutoff(Cutoff.OFF)), 2).framebuffer();
        boolean differsFromThree = false;
        for (int y = 0; y < 24; y++) {
            for (int x = 0; x < 32; x++) {
                for (int c = 0; c < 3; c++) {
                    assertEquals(two.get(x, y, c), cut.get(x, y, c), 0.0, "pixel " + x + "," + y);
                    differsFromThree |= three.get(x, y, c) != two.get(x, y, c);
                }
            }
        }
        assertTrue(differsFromThree, "the scene must have paths of more than three rays");
    }

    @Test
    void automaticCutoffSavesRaysOnDeepReflectionsAndChangesPixelsByAtMostOneStep() {
        RenderSettings s = RenderSettings.DEFAULT.withSize(32, 24).withDepth(30);
        RenderJob.Result off = Renderer.render(box(s.withCutoff(Cutoff.OFF)), 2);
        RenderJob.Result auto = Renderer.render(box(s.withCutoff(Cutoff.AUTO)), 2);
        assertTrue(auto.stats().rays() < off.stats().rays() * 0.8,
                "rays with the cutoff " + auto.stats().rays() + ", without " + off.stats().rays());
        assertAtMostOneStep(off.framebuffer(), auto.framebuffer(), "box");
    }

    @Test
    void automaticCutoffChangesNoPixelByMoreThanOneStepOnTheStudyScenes() {
        for (var study : StudyScenes.all(64, 48)) {
            Scene scene = study.scene();
            for (int depth : new int[] {5, 12}) {
                RenderSettings r = scene.settings().withDepth(depth);
                Framebuffer off = Renderer.render(scene.withSettings(r.withCutoff(Cutoff.OFF)), 2).framebuffer();
                Framebuffer auto = Renderer.render(scene.withSettings(r.withCutoff(Cutoff.AUTO)), 2).framebuffer();
                assertAtMostOneStep(off, auto, study.name() + " at depth " + depth);
            }
        }
    }

    @Test
    void automaticCutoffChangesNoPixelByMoreThanOneStepOnTheScenesFolder() throws Exception {
        Path dir = Path.of("scenes");
        assumeTrue(Files.isDirectory(dir), "no scenes/ folder");
        List<Path> files;
        try (Stream<Path> list = Files.list(dir)) {
            files = list.filter(p -> p.toString().endsWith(".scene")).sorted().toList();
        }
        assumeTrue(!files.isEmpty(), "no scene in scenes/");
        for (Path file : files) {
            Scene scene = SceneParser.parse(file);
            // A small image keeps the test fast; the cutoff's effect does not depend on the size.
            RenderSettings r = scene.settings().withSize(64, 48).withSamples(1);
            Framebuffer off = Renderer.render(scene.withSettings(r.withCutoff(Cutoff.OFF)), 2).framebuffer();
            Framebuffer auto = Renderer.render(scene.withSettings(r.withCutoff(Cutoff.AUTO)), 2).framebuffer();
            assertAtMostOneStep(off, auto, file.toString());
        }
    }

    private static void assertAtMostOneStep(Framebuffer a, Framebuffer b, String what) {
        for (int y = 0; y < a.height(); y++) {
            for (int x = 0; x < a.width(); x++) {
                for (int c = 0; c < 3; c++) {
                    double d = a.get(x, y, c) - b.get(x, y, c);
                    // The cutoff only removes light, less than half an 8-bit step of it; a pixel it
                    // settles adds the same terms in another order, which may round its last bits up.
                    assertTrue(d >= -1e-12 && d < E, what + ": pixel " + x + "," + y + " lost " + d);
                    int steps = Math.abs(Framebuffer.toByte(a.get(x, y, c)) - Framebuffer.toByte(b.get(x, y, c)));
                    assertTrue(steps <= 1, what + ": pixel " + x + "," + y + " changed by " + steps + "/255");
                }
            }
        }
    }
}
