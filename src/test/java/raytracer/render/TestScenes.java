package raytracer.render;

import java.util.ArrayList;
import java.util.List;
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

/** Scenes built in code for render tests: every feature of the model at once. */
public final class TestScenes {

    private TestScenes() {
    }

    public static Scene mirrors(int width, int height, int depth, int samples) {
        Material chrome = new WhittedMaterial(new Rgb(0.9, 0.9, 0.9), 0.2, 0.8, 200);
        Material red = new WhittedMaterial(new Rgb(0.9, 0.2, 0.1), 0.7, 0.3, 30);
        Material floor = new WhittedMaterial(new Rgb(0.8, 0.8, 0.7), 0.8, 0.2, 5);
        List<SceneObject> objects = new ArrayList<>();
        objects.add(new SceneObject("plane", new Plane(new Vec3(0, -1, 0), Vec3.Y), floor));
        objects.add(new SceneObject("sphere", new Sphere(new Vec3(0, 0, -3), 1), chrome));
        objects.add(new SceneObject("sphere", new Sphere(new Vec3(-2, -0.4, -2), 0.6), red));
        objects.add(new SceneObject("sphere", new Sphere(new Vec3(1.8, -0.5, -1.5), 0.5), chrome));
        objects.add(new SceneObject("triangle",
                new Triangle(new Vec3(-1, -1, -5), new Vec3(2, -1, -5), new Vec3(0.5, 2, -6)), red));
        List<DirectionalLight> lights = List.of(
                new DirectionalLight(new Vec3(1, 1, 1), new Rgb(0.8, 0.8, 0.8)),
                new DirectionalLight(new Vec3(-1, 2, 0.5), new Rgb(0.2, 0.3, 0.6)));
        return new Scene(RenderSettings.DEFAULT.withSize(width, height).withDepth(depth).withSamples(samples),
                Camera.reference(5, 60), Rgb.gray(0.1), Rgb.BLACK, lights, objects);
    }
}
