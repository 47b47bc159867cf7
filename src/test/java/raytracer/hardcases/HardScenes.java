package raytracer.hardcases;

import java.util.List;
import raytracer.geometry.Shape;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.scene.Camera;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.DirectionalLight;
import raytracer.shading.Material;
import raytracer.shading.WhittedMaterial;

/** Small builders for the hard-case scenes made in code. */
final class HardScenes {

    static final Material WHITE = new WhittedMaterial(Rgb.WHITE, 1, 0, 1);

    private HardScenes() {
    }

    static SceneObject object(String kind, Shape shape, Material m) {
        return new SceneObject(kind, shape, m);
    }

    static Scene scene(int size, Camera camera, double ambient, List<DirectionalLight> lights, List<SceneObject> objects) {
        return new Scene(RenderSettings.DEFAULT.withSize(size, size), camera, Rgb.gray(ambient), Rgb.BLACK, lights,
                objects);
    }

    static DirectionalLight light(Vec3 toward, double intensity) {
        return new DirectionalLight(toward, Rgb.gray(intensity));
    }
}
