package raytracer.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;
import raytracer.geometry.Plane;
import raytracer.geometry.Ray;
import raytracer.geometry.Sphere;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.render.PreparedScene;
import raytracer.render.ShadingTrace;
import raytracer.render.Tracer;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.AreaLight;
import raytracer.shading.Attenuation;
import raytracer.shading.WhittedMaterial;

/** The inspector's page for a tree of rays: each branch with its ray, hit, terms and weight. */
class InspectorReportTest {

    /**
     * A glass ball (kt 0.8, ior 1.5, ks 0.1) over a floor under an area light of 2 x 2 samples,
     * looked at head-on: the primary ray enters the ball, refracts to its far side, leaves it and
     * hits the floor; each hit also spawns a reflected ray.
     */
    @Test
    void theTreeOfAGlassBallUnderAnAreaLight() {
        WhittedMaterial glass = new WhittedMaterial(new Rgb(1, 0.9, 0.8), 0, 0.1, 100, 0.8, 1.5);
        Scene s = new Scene(RenderSettings.DEFAULT.withDepth(3), Scene.DEFAULT_CAMERA, Rgb.gray(0.1),
                new Rgb(0.1, 0.2, 0.3),
                List.of(new AreaLight(new Vec3(0, 4, 1), new Vec3(1, 0, 0), new Vec3(0, 0, 1), 2, 2, Rgb.WHITE,
                        Attenuation.NONE, false)),
                List.of(new SceneObject("sphere", new Sphere(new Vec3(0, 0, -2), 1), glass),
                        new SceneObject("plane", new Plane(new Vec3(0, -1, 0), Vec3.Y),
                                new WhittedMaterial(new Rgb(0.8, 0.8, 0.8), 0.8, 0, 1))));
        ShadingTrace t = new Tracer(new PreparedScene(s)).explain(
                new Ray(new Vec3(0, 0, 5), new Vec3(0, -0.05, -1).normalized()));
        assertThat(t.sum()).isEqualTo(t.color());
        String html = InspectorReport.html(new InspectorReport.Pixel(10, 20, t.color(), s.settings(), t));
        String text = html.replaceAll("<(td|/td|tr|/tr|h3|/h3|p|/p)[^>]*>", " ").replaceAll("<[^>]+>", "").replace("&nbsp;", " ").replace("&middot;", "·")
                .replace("&eta;", "η").replaceAll("\\s+", " ");
        assertThat(text).contains("Tree of rays")
                .contains("#1 Primary ray: sphere (object 1)")
                .contains("#2 Reflection 1: plane (object 2) (from #1)")
                .contains("#3 Refraction 1: sphere (object 1) (from #1)")
                .contains("entering the object")
                .contains("leaving the object")
                .contains("refraction traced, weight factor 0.8000 0.7200 0.6400, η 0.6667 kt C")
                .contains("light 1 sample 1 ")
                .contains("light 1 sample 4 ")
                .contains("kt C C")
                .contains(t.bounces().size() + " rays in the tree");
        // inside the ball, the reflection off its far side; out of it, the sky
        assertThat(text).containsPattern("#\\d+ Reflection 2: sphere \\(object 1\\)")
                .containsPattern("#\\d+ Refraction 2: no hit");
    }
}
