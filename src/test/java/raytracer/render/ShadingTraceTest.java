package raytracer.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import raytracer.geometry.Plane;
import raytracer.geometry.Ray;
import raytracer.geometry.Sphere;
import raytracer.geometry.Triangle;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.render.ShadingTrace.Bounce;
import raytracer.render.ShadingTrace.LightTerm;
import raytracer.render.ShadingTrace.Visibility;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.DirectionalLight;
import raytracer.shading.Material;
import raytracer.shading.WhittedMaterial;

class ShadingTraceTest {

    private static final Material ORANGE = new WhittedMaterial(new Rgb(1, 0.5, 0.25), 0.5, 0.5, 10);

    /**
     * A unit sphere at the origin seen head-on from (0, 0, 5): the ray down -z hits (0, 0, 1) with
     * N = (0, 0, 1). Light 0 comes from +z (N.L = 1, N.H = 1), light 1 from -z (behind), light 2
     * from (1, 0, 1) but a small sphere on its way casts a shadow, light 3 has zero intensity.
     */
    private static Scene headOn() {
        List<SceneObject> objects = List.of(
                new SceneObject("sphere", new Sphere(Vec3.ZERO, 1), ORANGE),
                new SceneObject("sphere", new Sphere(new Vec3(2, 0, 3), 0.5), Material.DEFAULT));
        List<DirectionalLight> lights = List.of(
                new DirectionalLight(Vec3.Z, Rgb.WHITE),
                new DirectionalLight(Vec3.Z.negate(), Rgb.WHITE),
                new DirectionalLight(new Vec3(1, 0, 1), Rgb.gray(0.5)),
                new DirectionalLight(Vec3.X, Rgb.BLACK),
                new DirectionalLight(Vec3.Y, Rgb.gray(0.25)));
        return new Scene(RenderSettings.DEFAULT, Scene.DEFAULT_CAMERA, Rgb.gray(0.2), Rgb.BLACK, lights, objects);
    }

    @Test
    void termsOfAHeadOnHitAreTheFormulasByHand() {
        Tracer tracer = new Tracer(new PreparedScene(headOn()));
        ShadingTrace trace = tracer.explain(new Ray(new Vec3(0, 0, 5), Vec3.Z.negate()));

        assertThat(trace.bounces()).hasSize(2);
        Bounce hit = trace.bounces().get(0);
        assertThat(hit.object()).isEqualTo(0);
        assertThat(hit.kind()).isEqualTo("sphere");
        assertThat(hit.t()).isEqualTo(4.0);
        assertThat(hit.point()).isEqualTo(new Vec3(0, 0, 1));
        assertThat(hit.normal()).isEqualTo(new Vec3(0, 0, 1));
        assertThat(hit.weight()).isEqualTo(Rgb.WHITE);
        // kd Ia C = 0.5 * 0.2 * (1, 0.5, 0.25)
        assertRgb(hit.ambient(), 0.1, 0.05, 0.025);

        // lights 0, 1, 2 and 4 (3 has zero intensity and never counts)
        assertThat(hit.lights()).extracting(LightTerm::light).containsExactly(0, 1, 2, 4);
        LightTerm front = hit.lights().get(0);
        assertThat(front.visibility()).isEqualTo(Visibility.VISIBLE);
        assertThat(front.nDotL()).isEqualTo(1.0);
        assertThat(front.nDotH()).isEqualTo(1.0);
        assertRgb(front.diffuse(), 0.5, 0.25, 0.125);   // kd (N.L) I C
        assertRgb(front.specular(), 0.5, 0.25, 0.125);  // ks (N.H)^n I C
        assertRgb(front.contribution(), 1.0, 0.5, 0.25);
        assertThat(hit.lights().get(1).visibility()).isEqualTo(Visibility.BEHIND);
        assertThat(hit.lights().get(1).nDotL()).isEqualTo(-1.0);
        assertThat(hit.lights().get(2).visibility()).isEqualTo(Visibility.SHADOWED);
        assertThat(hit.lights().get(2).nDotL()).isCloseTo(Math.sqrt(0.5), org.assertj.core.data.Offset.offset(1e-15));
        assertThat(hit.lights().get(2).contribution()).isEqualTo(Rgb.BLACK);
        // light 4 grazes the surface: N.L = 0 counts as behind
        assertThat(hit.lights().get(3).visibility()).isEqualTo(Visibility.BEHIND);
        assertThat(hit.reflected()).isTrue();

        // the reflection goes straight up and leaves the scene, weighted by ks C
        Bounce up = trace.bounces().get(1);
        assertThat(up.missed()).isTrue();
        assertThat(up.level()).isEqualTo(1);
        assertThat(up.direction()).isEqualTo(Vec3.Z);
        assertRgb(up.weight(), 0.5, 0.25, 0.125);
        assertThat(up.local()).isEqualTo(Rgb.BLACK);

        // 0.1 C + 0.5 C + 0.5 C
        assertRgb(trace.color(), 1.1, 0.55, 0.275);
        assertThat(trace.sum()).isEqualTo(trace.color());
    }

    /** Why a path ends: the depth bound, a material that does not reflect, the cutoff. */
    @Test
    void eachBounceSaysWhatFollowsIt() {
        Scene s = headOn();
        Ray down = new Ray(new Vec3(0, 0, 5), Vec3.Z.negate());
        ShadingTrace full = new Tracer(new PreparedScene(s)).explain(down);
        assertThat(full.bounces()).extracting(Bounce::end)
                .containsExactly(ShadingTrace.End.REFLECTED, ShadingTrace.End.MISSED);

        ShadingTrace bounded = new Tracer(new PreparedScene(s.withSettings(s.settings().withDepth(0)))).explain(down);
        assertThat(bounded.bounces()).extracting(Bounce::end).containsExactly(ShadingTrace.End.DEPTH_BOUND);
        assertThat(bounded.color()).isEqualTo(bounded.sum());

        // ks C = (0.5, 0.25, 0.125): a cutoff weight of 0.6 stops the path before its reflection
        Scene cut = s.withSettings(s.settings().withCutoff(raytracer.scene.Cutoff.weight(0.6)));
        ShadingTrace stopped = new Tracer(new PreparedScene(cut)).explain(down);
        assertThat(stopped.bounces()).extracting(Bounce::end).containsExactly(ShadingTrace.End.CUTOFF);
        assertRgb(stopped.color(), 1.1, 0.55, 0.275); // the reflection saw black anyway
    }

    @Test
    void blackMaterialTestsNoLight() {
        Material black = new WhittedMaterial(Rgb.BLACK, 1, 0, 1);
        Scene s = new Scene(RenderSettings.DEFAULT, Scene.DEFAULT_CAMERA, Rgb.gray(0.2), Rgb.BLACK,
                List.of(new DirectionalLight(Vec3.Z, Rgb.WHITE)),
                List.of(new SceneObject("plane", new Plane(Vec3.ZERO, Vec3.Z), black)));
        Tracer tracer = new Tracer(new PreparedScene(s));
        ShadingTrace trace = tracer.explain(new Ray(new Vec3(0, 0, 5), Vec3.Z.negate()));
        assertThat(trace.bounces()).hasSize(1);
        assertThat(trace.bounces().get(0).kind()).isEqualTo("plane");
        assertThat(trace.bounces().get(0).lights()).extracting(LightTerm::visibility)
                .containsExactly(Visibility.NO_RESPONSE);
        assertThat(trace.bounces().get(0).reflected()).isFalse();
        assertThat(trace.bounces().get(0).end()).isEqualTo(ShadingTrace.End.NOT_REFLECTIVE);
        assertThat(trace.color()).isEqualTo(Rgb.BLACK);
        assertThat(tracer.rays()).isEqualTo(1);
    }

    @Test
    void aMissSeesTheBackground() {
        Scene s = headOn();
        s = new Scene(s.settings(), s.camera(), s.ambient(), new Rgb(0.1, 0.2, 0.3), s.lights(), s.objects());
        ShadingTrace trace = new Tracer(new PreparedScene(s)).explain(new Ray(new Vec3(0, 0, 5), Vec3.Y));
        assertThat(trace.bounces()).singleElement().satisfies(b -> {
            assertThat(b.missed()).isTrue();
            assertThat(b.kind()).isNull();
        });
        assertThat(trace.color()).isEqualTo(new Rgb(0.1, 0.2, 0.3));
    }

    /** The breakdown is the trace itself: same colour to the last bit, and its terms add up to it. */
    @Test
    void breakdownMatchesTheTraceExactlyOnAMirrorScene() {
        List<SceneObject> objects = new ArrayList<>();
        objects.add(new SceneObject("plane", new Plane(new Vec3(0, -1, 0), Vec3.Y),
                new WhittedMaterial(new Rgb(0.8, 0.8, 0.8), 0.7, 0.3, 20)));
        SplittableRandom random = new SplittableRandom(7);
        for (int i = 0; i < 8; i++) {
            objects.add(new SceneObject("sphere",
                    new Sphere(new Vec3(random.nextDouble(-2, 2), random.nextDouble(-1, 1), random.nextDouble(-3, 0)),
                            random.nextDouble(0.2, 0.8)),
                    new WhittedMaterial(new Rgb(random.nextDouble(), random.nextDouble(), random.nextDouble()),
                            random.nextDouble(), random.nextDouble(), random.nextDouble(1, 100))));
        }
        objects.add(new SceneObject("triangle", new Triangle(new Vec3(-3, -1, -4), new Vec3(3, -1, -4), new Vec3(0, 2, -4)),
                new WhittedMaterial(new Rgb(0.9, 0.9, 0.2), 0.5, 0.9, 10)));
        List<DirectionalLight> lights = List.of(new DirectionalLight(new Vec3(1, 1, 1), new Rgb(0.8, 0.6, 0.5)),
                new DirectionalLight(new Vec3(-1, 2, 0.5), new Rgb(0.3, 0.4, 0.8)));
        Scene s = new Scene(RenderSettings.DEFAULT.withSize(40, 30), Scene.DEFAULT_CAMERA, Rgb.gray(0.2),
                new Rgb(0.05, 0.1, 0.2), lights, objects);
        PreparedScene prepared = new PreparedScene(s);
        Tracer tracer = new Tracer(prepared);
        PrimaryRays camera = new PrimaryRays(s.camera(), 40, 30);
        Framebuffer image = Renderer.render(s, 2).framebuffer();
        double[] out = new double[3];
        int reflections = 0;
        for (int j = 0; j < 30; j++) {
            for (int i = 0; i < 40; i++) {
                Ray ray = camera.through(i + 0.5, j + 0.5);
                ShadingTrace trace = tracer.explain(ray);
                tracer.trace(ray, out);
                assertThat(trace.color()).isEqualTo(new Rgb(out[0], out[1], out[2]));
                assertThat(trace.color()).isEqualTo(new Rgb(image.get(i, j, 0), image.get(i, j, 1), image.get(i, j, 2)));
                assertThat(trace.sum()).isEqualTo(trace.color());
                assertThat(trace.bounces().size()).isLessThanOrEqualTo(s.settings().depth() + 1);
                reflections += trace.bounces().size() - 1;
            }
        }
        assertThat(reflections).as("the scene exercises reflections").isGreaterThan(500);
    }

    private static void assertRgb(Rgb c, double r, double g, double b) {
        org.assertj.core.data.Offset<Double> eps = org.assertj.core.data.Offset.offset(1e-15);
        assertThat(c.r()).isCloseTo(r, eps);
        assertThat(c.g()).isCloseTo(g, eps);
        assertThat(c.b()).isCloseTo(b, eps);
    }
}
