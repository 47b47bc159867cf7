package raytracer.accuracy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import raytracer.geometry.Plane;
import raytracer.geometry.Shape;
import raytracer.geometry.Sphere;
import raytracer.geometry.Triangle;
import raytracer.lang.SceneException;
import raytracer.lang.SceneParser;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.scene.Cutoff;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.DirectionalLight;
import raytracer.shading.Material;
import raytracer.shading.WhittedMaterial;

/**
 * The fixed scenes of the speed-versus-error study, built in code so that the study needs no
 * file. All use the reference camera (at {@code (0, 0, 5)}, 60 degrees), a black background and
 * directional lights. Stateless.
 */
public final class StudyScenes {

    private StudyScenes() {
    }

    /** The scenes at {@code width x height}. */
    public static List<StudyScene> all(int width, int height) {
        RenderSettings settings = RenderSettings.DEFAULT.withSize(width, height).withSamples(1).withCutoff(Cutoff.OFF);
        List<StudyScene> scenes = new ArrayList<>();
        scenes.add(new StudyScene("edges", "spheres and triangles against a black background and on a floor, with shadows",
                edges(settings), true, false));
        scenes.add(new StudyScene("thin", "needles, wires and stars narrower than a pixel",
                thin(settings), true, false));
        scenes.add(new StudyScene("highlights", "glossy spheres with Phong exponents from 20 to 3000",
                highlights(settings), false, false));
        scenes.add(new StudyScene("reflections", "mirror spheres on a reflective floor, depth 5",
                reflections(settings), false, true));
        scenes.add(new StudyScene("mirrors", "two facing mirrors (ks C = 0.45), depth 12",
                mirrors(settings.withDepth(12)), false, true));
        bunny(settings).ifPresent(b -> scenes.add(new StudyScene("bunny",
                "the Stanford bunny (69,451 triangles) on a floor, one light with shadows", b, true, false)));
        return List.copyOf(scenes);
    }

    /** The bench scene of the Stanford bunny, when the shared test models are beside the repository. */
    static Optional<Scene> bunny(RenderSettings settings) {
        if (!Files.isReadable(BUNNY_MODEL) || !Files.isReadable(BUNNY_SCENE)) {
            return Optional.empty();
        }
        try {
            Scene s = SceneParser.parse(BUNNY_SCENE);
            return Optional.of(s.withSettings(settings.withDepth(s.settings().depth())));
        } catch (SceneException e) {
            throw new IllegalStateException("the bunny scene does not parse:\n" + e.getMessage(), e);
        }
    }

    private static final Path BUNNY_SCENE = Path.of("bench", "bunny.scene");
    private static final Path BUNNY_MODEL = Path.of("..", "shared", "models", "stanford-bunny.obj");

    private static Scene scene(RenderSettings settings, double ambient, List<DirectionalLight> lights,
                               List<SceneObject> objects) {
        return new Scene(settings, Scene.DEFAULT_CAMERA, Rgb.gray(ambient), Rgb.BLACK, lights, objects);
    }

    private static DirectionalLight light(double x, double y, double z, double intensity) {
        return new DirectionalLight(new Vec3(x, y, z), Rgb.gray(intensity));
    }

    private static SceneObject object(Shape shape, Material m) {
        String kind = shape instanceof Sphere ? "sphere" : shape instanceof Plane ? "plane" : "triangle";
        return new SceneObject(kind, shape, m);
    }

    private static Material matte(double r, double g, double b) {
        return new WhittedMaterial(new Rgb(r, g, b), 0.9, 0, 1);
    }

    private static Vec3 v(double x, double y, double z) {
        return new Vec3(x, y, z);
    }

    /**
     * High-contrast silhouettes at many angles, an occluded sphere, shadow edges on the floor, and a
     * small sphere of the floor's own colour (an edge that a colour test alone can miss).
     */
    static Scene edges(RenderSettings settings) {
        Material floor = matte(0.6, 0.6, 0.6);
        List<SceneObject> o = new ArrayList<>();
        o.add(object(new Plane(v(0, -1.5, 0), Vec3.Y), floor));
        o.add(object(new Triangle(v(-2.7, -1.3, 0), v(-0.7, 1.9, -0.5), v(-0.2, -0.9, 0.4)), matte(1, 1, 1)));
        o.add(object(new Triangle(v(-0.4, 1.2, 0.5), v(2.6, 1.9, -0.5), v(1.1, 2.05, 0.2)), matte(1, 0.9, 0.2)));
        o.add(object(new Sphere(v(0.9, -0.2, 0), 0.9), matte(0.9, 0.15, 0.1)));
        o.add(object(new Sphere(v(2.1, 0.5, -1.5), 0.9), matte(0.2, 0.3, 1)));
        o.add(object(new Sphere(v(1.6, -1.2, 1.2), 0.3), floor));
        return scene(settings, 0.1, List.of(light(1, 1.2, 1, 0.8), light(-1, 0.6, 0.4, 0.4)), o);
    }

    /** Features from a third of a pixel to two pixels wide: tapered needles, wires, small spheres. */
    static Scene thin(RenderSettings settings) {
        Material white = matte(1, 1, 1);
        List<SceneObject> o = new ArrayList<>();
        // A fan of needles from a common point, each a triangle 0.06 wide at its far end.
        Vec3 hub = v(-2.6, -1.9, 0);
        for (int k = 0; k < 10; k++) {
            double a = Math.toRadians(8 + 7.5 * k);
            Vec3 tip = v(hub.x() + 4.6 * Math.cos(a), hub.y() + 3.6 * Math.sin(a), 0);
            Vec3 side = v(-Math.sin(a), Math.cos(a), 0).times(0.015 + 0.004 * k);
            o.add(object(new Triangle(hub, tip.plus(side), tip.minus(side)), white));
        }
        // Nearly horizontal wires (the worst case for stair steps), as pairs of triangles.
        for (int k = 0; k < 4; k++) {
            double y = 1.2 + 0.22 * k, w = 0.012 + 0.01 * k, tilt = 0.05 + 0.04 * k;
            Vec3 a = v(-2.9, y - tilt, 0), b = v(2.9, y + tilt, 0), up = v(0, w / 2, 0);
            Material m = matte(0.3 + 0.2 * k, 0.9, 1 - 0.2 * k);
            o.add(object(new Triangle(a.minus(up), b.minus(up), b.plus(up)), m));
            o.add(object(new Triangle(a.minus(up), b.plus(up), a.plus(up)), m));
        }
        // A row of stars, radius from a fifth of a pixel to a pixel and a half.
        for (int k = 0; k < 14; k++) {
            double r = 0.007 + 0.0035 * k;
            o.add(object(new Sphere(v(-2.5 + 0.39 * k, 2.0, 0), r), matte(1, 0.95, 0.8)));
        }
        return scene(settings, 0.25, List.of(light(0.3, 0.5, 1, 0.9)), o);
    }

    /** Small, sharp highlights: a grid of dark glossy spheres with rising Phong exponents. */
    static Scene highlights(RenderSettings settings) {
        List<SceneObject> o = new ArrayList<>();
        o.add(object(new Plane(v(0, -1.6, 0), Vec3.Y), new WhittedMaterial(Rgb.gray(0.3), 0.8, 0, 1)));
        double[] exponents = {20, 60, 200, 600, 1500, 3000};
        for (int k = 0; k < exponents.length; k++) {
            double x = -1.9 + 1.9 * (k % 3), y = k < 3 ? 0.85 : -0.75;
            Rgb c = new Rgb(0.35 + 0.1 * k, 0.25, 0.6 - 0.08 * k);
            o.add(object(new Sphere(v(x, y, 0), 0.7), new WhittedMaterial(c, 0.4, 0.6, exponents[k])));
        }
        return scene(settings, 0.1, List.of(light(1, 1, 1.5, 1), light(-1.5, 0.8, 1, 0.6)), o);
    }

    /** Mirror spheres and coloured matte ones on a weakly reflective floor. */
    static Scene reflections(RenderSettings settings) {
        List<SceneObject> o = new ArrayList<>();
        o.add(object(new Plane(v(0, -1.2, 0), Vec3.Y), new WhittedMaterial(new Rgb(0.7, 0.7, 0.75), 0.6, 0.3, 40)));
        Material mirror = new WhittedMaterial(Rgb.gray(0.95), 0.1, 0.85, 200);
        o.add(object(new Sphere(v(-1.0, -0.2, 0), 1.0), mirror));
        o.add(object(new Sphere(v(1.3, -0.5, 0.6), 0.7), mirror));
        o.add(object(new Sphere(v(0.6, 0.9, -1.8), 0.8), new WhittedMaterial(new Rgb(0.9, 0.2, 0.1), 0.7, 0.3, 30)));
        o.add(object(new Sphere(v(-2.2, 1.2, -1.0), 0.6), new WhittedMaterial(new Rgb(0.2, 0.8, 0.3), 0.8, 0.2, 30)));
        o.add(object(new Sphere(v(2.4, 0.9, -0.8), 0.5), new WhittedMaterial(new Rgb(0.2, 0.3, 0.9), 0.7, 0.3, 60)));
        return scene(settings, 0.1, List.of(light(1, 1.5, 1, 0.8), light(-1, 1, 0.3, 0.4)), o);
    }

    /** A hall of mirrors: two facing walls and a floor with spheres between them. */
    static Scene mirrors(RenderSettings settings) {
        List<SceneObject> o = new ArrayList<>();
        Material wall = new WhittedMaterial(Rgb.gray(0.9), 0.3, 0.5, 100);
        o.add(object(new Plane(v(-2.4, 0, 0), Vec3.X), wall));
        o.add(object(new Plane(v(2.4, 0, 0), Vec3.X.negate()), wall));
        o.add(object(new Plane(v(0, -1.4, 0), Vec3.Y), new WhittedMaterial(new Rgb(0.5, 0.45, 0.4), 0.8, 0.2, 20)));
        o.add(object(new Sphere(v(-0.8, -0.6, 0), 0.8), new WhittedMaterial(new Rgb(0.9, 0.3, 0.2), 0.7, 0.3, 50)));
        o.add(object(new Sphere(v(0.9, -0.9, 1.0), 0.5), new WhittedMaterial(new Rgb(0.2, 0.5, 0.9), 0.7, 0.3, 50)));
        o.add(object(new Sphere(v(0.7, 0.8, -1.5), 0.6), new WhittedMaterial(new Rgb(0.9, 0.85, 0.3), 0.6, 0.4, 80)));
        return scene(settings, 0.1, List.of(light(0, 1, 0.8, 0.8), light(0, 0.6, 1, 0.3)), o);
    }
}
