package raytracer.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import raytracer.geometry.Plane;
import raytracer.geometry.Ray;
import raytracer.geometry.Sphere;
import raytracer.geometry.Triangle;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.render.ShadingTrace.Bounce;
import raytracer.render.ShadingTrace.Branch;
import raytracer.scene.Camera;
import raytracer.scene.Cutoff;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.AreaLight;
import raytracer.shading.Attenuation;
import raytracer.shading.Fresnel;
import raytracer.shading.Light;
import raytracer.shading.PointLight;
import raytracer.shading.SpotLight;
import raytracer.shading.WhittedMaterial;

/**
 * The breakdown of a pixel is the trace itself on scenes with glass and area lights: the tree's
 * terms add up to the pixel bit for bit, and each node's weight is its parent's times the factor of
 * its branch.
 */
class TreeTraceTest {

    /** Glass spheres and a glass pane over a mirror floor, lit by a jittered area light, a spot and a point light. */
    static Scene glassScene(int w, int h, Cutoff cutoff) {
        WhittedMaterial glass = new WhittedMaterial(new Rgb(0.95, 0.97, 1), 0.05, 0.1, 200, 0.85, 1.5);
        WhittedMaterial fresnel = new WhittedMaterial(new Rgb(1, 0.8, 0.6), 0, 0.05, 100, 0.9, 1.33, Fresnel.EXACT);
        WhittedMaterial floor = new WhittedMaterial(new Rgb(0.8, 0.8, 0.7), 0.7, 0.3, 20);
        List<SceneObject> objects = new ArrayList<>();
        objects.add(new SceneObject("plane", new Plane(new Vec3(0, -1, 0), Vec3.Y), floor));
        objects.add(new SceneObject("sphere", new Sphere(new Vec3(-0.8, 0, -2.5), 0.9), glass));
        objects.add(new SceneObject("sphere", new Sphere(new Vec3(1.1, -0.3, -1.8), 0.6), fresnel));
        objects.add(new SceneObject("sphere", new Sphere(new Vec3(0.4, -0.6, -4), 0.4),
                new WhittedMaterial(new Rgb(0.9, 0.2, 0.1), 0.8, 0.2, 30)));
        objects.add(new SceneObject("triangle",
                new Triangle(new Vec3(-3, -1, -5.5), new Vec3(3, -1, -5.5), new Vec3(0, 2.5, -5)), glass));
        List<Light> lights = List.of(
                new AreaLight(new Vec3(-1, 4, -1), new Vec3(1.5, 0, 0), new Vec3(0, 0, 1.5), 3, 3, Rgb.gray(0.8),
                        Attenuation.NONE, true),
                new SpotLight(new Vec3(3, 3, 1), new Vec3(0, -1, -2.5), 15, 30, new Rgb(0.3, 0.3, 0.5),
                        new Attenuation(1, 0.05, 0)),
                new PointLight(new Vec3(-3, 1, 0), new Rgb(0.4, 0.2, 0.1), new Attenuation(0.5, 0, 0.05)));
        RenderSettings rs = RenderSettings.DEFAULT.withSize(w, h).withDepth(6).withCutoff(cutoff);
        return new Scene(rs, new Camera(new Vec3(0, 0.5, 3), new Vec3(0, -0.3, -2.5), Vec3.Y, 60), Rgb.gray(0.1),
                new Rgb(0.05, 0.1, 0.2), lights, objects);
    }

    @Test
    void theBreakdownEqualsThePixelOnGlassAndAreaLights() {
        for (Cutoff cutoff : List.of(Cutoff.AUTO, Cutoff.OFF, Cutoff.weight(0.05))) {
            Scene s = glassScene(40, 30, cutoff);
            Tracer tracer = new Tracer(new PreparedScene(s));
            PrimaryRays camera = new PrimaryRays(s.camera(), 40, 30);
            Framebuffer image = Renderer.render(s, 2).framebuffer();
            double[] out = new double[3];
            int refractions = 0, areaSamples = 0, resumed = 0;
            for (int j = 0; j < 30; j++) {
                for (int i = 0; i < 40; i++) {
                    Ray ray = camera.through(i + 0.5, j + 0.5);
                    ShadingTrace trace = tracer.explain(ray);
                    tracer.trace(ray, out);
                    assertThat(trace.color()).isEqualTo(new Rgb(out[0], out[1], out[2]));
                    assertThat(trace.color()).as("pixel %d, %d with cutoff %s", i, j, cutoff)
                            .isEqualTo(new Rgb(image.get(i, j, 0), image.get(i, j, 1), image.get(i, j, 2)));
                    assertThat(trace.sum()).isEqualTo(trace.color());
                    List<Bounce> b = trace.bounces();
                    for (int k = 1; k < b.size(); k++) {
                        Bounce n = b.get(k), parent = b.get(n.parent());
                        assertThat(n.parent()).isLessThan(k);
                        assertThat(n.level()).isEqualTo(parent.level() + 1).isLessThanOrEqualTo(6);
                        Rgb f = n.branch() == Branch.REFLECTION ? parent.reflection() : parent.refractionFactor();
                        assertThat(n.weight()).isEqualTo(new Rgb(parent.weight().r() * f.r(),
                                parent.weight().g() * f.g(), parent.weight().b() * f.b()));
                        refractions += n.branch() == Branch.REFRACTION ? 1 : 0;
                        resumed += n.resumed() ? 1 : 0;
                    }
                    for (Bounce n : b) {
                        areaSamples += (int) n.lights().stream().filter(l -> l.light() == 0).count();
                    }
                }
            }
            assertThat(refractions).as("the scene exercises refraction").isGreaterThan(1000);
            assertThat(areaSamples).as("nine samples of the area light per hit").isGreaterThan(9 * 1200);
            if (cutoff == Cutoff.AUTO) {
                System.out.println("tree trace: " + resumed + " nodes traced after the cutoff to settle pixels");
            }
        }
    }
}
