package raytracer.scene;

import java.util.List;
import java.util.Objects;
import raytracer.math.Rgb;
import raytracer.shading.Light;

/**
 * Everything a render needs. Immutable (its lists are unmodifiable copies); safe to share
 * between render threads.
 *
 * @param settings   image size, reflection depth, samples
 * @param camera     the camera
 * @param ambient    ambient intensity {@code I_a}, channels in [0, 1]
 * @param background colour of rays that hit nothing (black in the reference model)
 * @param lights     the lights (of any kind: directional, point, spot, area)
 * @param objects    the objects, in the order the scene file gives them
 */
public record Scene(RenderSettings settings, Camera camera, Rgb ambient, Rgb background,
                    List<? extends Light> lights, List<SceneObject> objects) {

    public static final double DEFAULT_CAMERA_DISTANCE = 5;
    public static final double DEFAULT_FOV = 60;
    public static final Camera DEFAULT_CAMERA = Camera.reference(DEFAULT_CAMERA_DISTANCE, DEFAULT_FOV);

    public Scene {
        Objects.requireNonNull(settings);
        Objects.requireNonNull(camera);
        if (ambient == null || !ambient.isUnit()) {
            throw new IllegalArgumentException("ambient channels must lie in [0, 1]: " + ambient);
        }
        if (background == null || !background.isFinite() || background.r() < 0 || background.g() < 0
                || background.b() < 0) {
            throw new IllegalArgumentException("background must be finite and non-negative: " + background);
        }
        lights = List.copyOf(lights);
        objects = List.copyOf(objects);
        for (SceneObject o : objects) {
            if (!o.isResolved()) {
                throw new IllegalArgumentException("an object of a scene needs every material: " + o.kind());
            }
        }
    }

    public Scene withSettings(RenderSettings s) {
        return new Scene(s, camera, ambient, background, lights, objects);
    }
}
