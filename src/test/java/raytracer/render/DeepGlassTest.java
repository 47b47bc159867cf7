package raytracer.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import raytracer.geometry.Plane;
import raytracer.geometry.Sphere;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.scene.Camera;
import raytracer.scene.Cutoff;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.DirectionalLight;
import raytracer.shading.PointLight;
import raytracer.shading.WhittedMaterial;

/**
 * Deep glass stays bounded: at depth 20 every hit on glass spawns two rays, so the strict tree of
 * a pixel can hold 2^21 - 1 rays (ten slabs: 1.6 million, and each hit's shadow ray crosses up to
 * twenty faces). The automatic cutoff traces a few thousand, and its settling at most
 * {@link Tracer#SETTLE_BUDGET} times as many again; the pixels it cannot settle within that are
 * counted, and are the only ones that may differ from the model. Counts, never times
 * (docs/model.md gives the figures).
 */
class DeepGlassTest {

    /** The glass of docs/scene-language.md: ks 0.1, kt 0.9, ior 1.5; lossless (ks + kt = 1, C white). */
    static final WhittedMaterial GLASS = new WhittedMaterial(Rgb.WHITE, 0, 0.1, 200, 0.9, 1.5);

    /** Ten slabs of glass, 0.25 thick and 0.25 apart, as pairs of planes, before a red sphere. */
    static Scene slabs(int size, int depth, Cutoff cutoff) {
        List<SceneObject> objects = new ArrayList<>();
        for (int k = 0; k < 10; k++) {
            double front = -1 - 0.5 * k;
            objects.add(new SceneObject("plane", new Plane(new Vec3(0, 0, front), Vec3.Z), GLASS));
            objects.add(new SceneObject("plane", new Plane(new Vec3(0, 0, front - 0.25), Vec3.Z.negate()), GLASS));
        }
        objects.add(new SceneObject("sphere", new Sphere(new Vec3(0, 0, -8), 1),
                new WhittedMaterial(new Rgb(0.9, 0.3, 0.2), 0.8, 0.2, 20)));
        return new Scene(RenderSettings.DEFAULT.withSize(size, size).withDepth(depth).withCutoff(cutoff),
                new Camera(new Vec3(0.5, 0.5, 3), new Vec3(0, 0, -8), Vec3.Y, 40), Rgb.gray(0.1), new Rgb(0.1, 0.2, 0.4),
                List.of(new DirectionalLight(new Vec3(1, 1, 2), Rgb.gray(0.8))), objects);
    }

    /** Two glass spheres side by side, each seen in the other, over a floor. */
    static Scene facingSpheres(int size, int depth, Cutoff cutoff) {
        List<SceneObject> objects = List.of(
                new SceneObject("sphere", new Sphere(new Vec3(-1.05, 0, -3), 1), GLASS),
                new SceneObject("sphere", new Sphere(new Vec3(1.05, 0, -3), 1), GLASS),
                new SceneObject("plane", new Plane(new Vec3(0, -1, 0), Vec3.Y),
                        new WhittedMaterial(new Rgb(0.8, 0.8, 0.7), 0.8, 0.2, 10)));
        return new Scene(RenderSettings.DEFAULT.withSize(size, size).withDepth(depth).withCutoff(cutoff),
                new Camera(new Vec3(0, 0.3, 0.5), new Vec3(0, 0, -3), Vec3.Y, 70), Rgb.gray(0.1),
                new Rgb(0.1, 0.2, 0.4), List.of(new PointLight(new Vec3(0, 4, 0), Rgb.gray(0.9))), objects);
    }

    @Test
    void tenSlabsAtDepthTwentyStayBounded() {
        RenderJob.Result r = Renderer.render(slabs(16, 20, Cutoff.AUTO), 2);
        double perPixel = r.stats().rays() / (16.0 * 16);
        System.out.printf("ten slabs, depth 20, 16 x 16, automatic cutoff: %d rays, %.0f a pixel, %d pixels unsettled%n",
                r.stats().rays(), perPixel, r.stats().unsettled());
        // the first pass traces about 4,150 rays a pixel here, and settling at most four times that and 4,096
        assertThat(perPixel).isLessThan(5 * 4200 + Tracer.SETTLE_FLOOR).isGreaterThan(1000);
        // where the strict tree holds some 1.6 million rays a pixel (measured on one pixel)
        Scene s = slabs(16, 20, Cutoff.OFF);
        Tracer strict = new Tracer(new PreparedScene(s));
        strict.trace(new PrimaryRays(s.camera(), 16, 16).through(8.5, 8.5), new double[3]);
        System.out.printf("ten slabs, depth 20, one pixel without cutoff: %d rays%n", strict.rays());
        assertThat(strict.rays()).isGreaterThan(1_000_000);
    }

    @Test
    void twoFacingGlassSpheresAtDepthTwentyStayBounded() {
        RenderJob.Result r = Renderer.render(facingSpheres(16, 20, Cutoff.AUTO), 2);
        double perPixel = r.stats().rays() / (16.0 * 16);
        System.out.printf("two glass spheres, depth 20, 16 x 16, automatic cutoff: %d rays, %.0f a pixel, %d pixels"
                + " unsettled%n", r.stats().rays(), perPixel, r.stats().unsettled());
        assertThat(perPixel).isLessThan(5000);
    }

    /**
     * At a depth where the strict tree can be traced (8), the cutoff's image is the strict one
     * wherever it says it settled the pixel; and it saves rays.
     */
    @Test
    void deepGlassPixelsDifferFromTheModelOnlyWhereTheyAreCountedUnsettled() {
        for (boolean spheres : new boolean[] {false, true}) {
            Scene a = spheres ? facingSpheres(12, 8, Cutoff.AUTO) : slabs(12, 8, Cutoff.AUTO);
            Scene o = spheres ? facingSpheres(12, 8, Cutoff.OFF) : slabs(12, 8, Cutoff.OFF);
            RenderJob.Result auto = Renderer.render(a, 1);
            RenderJob.Result off = Renderer.render(o, 1);
            int differ = 0;
            for (int y = 0; y < 12; y++) {
                for (int x = 0; x < 12; x++) {
                    differ += auto.framebuffer().rgb8(x, y) != off.framebuffer().rgb8(x, y) ? 1 : 0;
                }
            }
            System.out.printf("%s, depth 8, 12 x 12: %d rays with the automatic cutoff, %d without; %d pixels"
                    + " unsettled, %d differ%n", spheres ? "two glass spheres" : "ten slabs", auto.stats().rays(),
                    off.stats().rays(), auto.stats().unsettled(), differ);
            assertThat(differ).isLessThanOrEqualTo((int) auto.stats().unsettled());
            assertThat(auto.stats().rays()).isLessThan(off.stats().rays());
        }
    }
}
