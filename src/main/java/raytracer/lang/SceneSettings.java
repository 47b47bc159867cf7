package raytracer.lang;

import raytracer.math.Rgb;
import raytracer.scene.Camera;
import raytracer.scene.Cutoff;
import raytracer.scene.Animation;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;

/**
 * The settings of the scene being read, which the {@link SettingKind}s write; every one starts
 * at its default. Mutable; one per parse; not thread-safe.
 */
public final class SceneSettings {

    private int width = RenderSettings.DEFAULT_WIDTH;
    private int height = RenderSettings.DEFAULT_HEIGHT;
    private int depth = RenderSettings.DEFAULT.depth();
    private int samples = RenderSettings.DEFAULT.samples();
    private double adaptive = RenderSettings.DEFAULT.adaptiveThreshold();
    private int maxSamples = RenderSettings.DEFAULT.maxSamples();
    private Cutoff cutoff = RenderSettings.DEFAULT.cutoff();
    private Animation animation = Animation.STILL;
    private Camera camera = Scene.DEFAULT_CAMERA;
    private Rgb ambient = Rgb.BLACK;
    private Rgb background = Rgb.BLACK;

    SceneSettings() {
    }

    /** The image size in pixels. */
    public void size(int width, int height) {
        this.width = width;
        this.height = height;
    }

    /** How the image is computed: reflection depth, sampling and the contribution cutoff. */
    public void rendering(int depth, int samples, double adaptive, int maxSamples, Cutoff cutoff) {
        this.depth = depth;
        this.samples = samples;
        this.adaptive = adaptive;
        this.maxSamples = maxSamples;
        this.cutoff = cutoff;
    }

    /** The frames of the scene and their rate. */
    public void animation(Animation animation) {
        this.animation = animation;
    }

    public void camera(Camera camera) {
        this.camera = camera;
    }

    public void ambient(Rgb ambient) {
        this.ambient = ambient;
    }

    public void background(Rgb background) {
        this.background = background;
    }

    RenderSettings renderSettings() {
        return RenderSettings.DEFAULT.withSize(width, height).withDepth(depth)
                .withSampling(samples, adaptive, maxSamples).withCutoff(cutoff).withAnimation(animation);
    }

    Camera camera() {
        return camera;
    }

    Rgb ambient() {
        return ambient;
    }

    Rgb background() {
        return background;
    }
}
