package raytracer.ui;

import java.util.List;
import java.util.function.ToIntFunction;
import raytracer.scene.RenderSettings;

/**
 * One render setting that the window lets the user override, described once so that the settings
 * dialog, the preferences and the render all follow from this list: to add a setting, add a
 * constant here and put it in {@link #SCENE_SETTINGS}. A setting left unset takes the scene
 * file's value. Immutable.
 *
 * @param key        the preference key
 * @param label      the label in the settings dialog
 * @param help       a one-line explanation (tooltip)
 * @param min        smallest value allowed
 * @param max        largest value allowed
 * @param sceneValue reads the scene's own value
 * @param apply      returns the settings with this one set to a value
 */
record Setting(String key, String label, String help, int min, int max, ToIntFunction<RenderSettings> sceneValue,
               Apply apply) {

    /** Sets a value in render settings. */
    interface Apply {
        RenderSettings apply(RenderSettings settings, int value);
    }

    static final Setting WIDTH = new Setting("width", "Width", "Image width in pixels", 1, RenderSettings.MAX_SIZE,
            RenderSettings::width, (s, v) -> s.withSize(v, s.height()));
    static final Setting HEIGHT = new Setting("height", "Height", "Image height in pixels", 1,
            RenderSettings.MAX_SIZE, RenderSettings::height, (s, v) -> s.withSize(s.width(), v));
    static final Setting DEPTH = new Setting("depth", "Recursion depth",
            "Mirror bounces a path may make (0: no reflection)", 0, RenderSettings.MAX_DEPTH,
            RenderSettings::depth, RenderSettings::withDepth);
    static final Setting SAMPLES = new Setting("samples", "Samples",
            "N x N stratified samples per pixel (1: the pixel centre only)", 1, RenderSettings.MAX_SAMPLES,
            RenderSettings::samples, RenderSettings::withSamples);

    /** The settings of the scene file that the window can override, in dialog order. */
    static final List<Setting> SCENE_SETTINGS = List.of(WIDTH, HEIGHT, DEPTH, SAMPLES);
}
