package raytracer.ui;

import java.util.List;
import java.util.function.ToDoubleFunction;
import raytracer.scene.RenderSettings;

/**
 * One render setting that the window lets the user override, described once so that the settings
 * dialog and the preferences follow from this list. A setting left unset takes the scene file's
 * value. To add one: a constant here, listed in {@link #SCENE_SETTINGS}, and its term in
 * {@link WindowSettings#applyTo}. Immutable.
 *
 * @param key        the preference key
 * @param label      the label in the settings dialog
 * @param help       a one-line explanation (tooltip)
 * @param min        smallest value allowed
 * @param max        largest value allowed
 * @param step       the spinner's step
 * @param decimals   0 for a whole number, else the decimals shown
 * @param sceneValue reads the scene's own value
 */
record Setting(String key, String label, String help, double min, double max, double step, int decimals,
               ToDoubleFunction<RenderSettings> sceneValue) {

    static final Setting WIDTH = new Setting("width", "Width", "Image width in pixels", 1, RenderSettings.MAX_SIZE,
            1, 0, RenderSettings::width);
    static final Setting HEIGHT = new Setting("height", "Height", "Image height in pixels", 1,
            RenderSettings.MAX_SIZE, 1, 0, RenderSettings::height);
    static final Setting DEPTH = new Setting("depth", "Recursion depth",
            "Mirror bounces a path may make (0: no reflection)", 0, RenderSettings.MAX_DEPTH, 1, 0,
            RenderSettings::depth);
    static final Setting SAMPLES = new Setting("samples", "Samples",
            "N x N stratified samples per pixel (1: the pixel centre only)", 1, RenderSettings.MAX_SAMPLES, 1, 0,
            RenderSettings::samples);
    static final Setting ADAPTIVE = new Setting("adaptive", "Adaptive threshold",
            "Refine pixels whose colour differs from a neighbour's by more than this (0: off)", 0, 1, 0.01, 3,
            RenderSettings::adaptiveThreshold);
    static final Setting MAX_SAMPLES = new Setting("maxSamples", "Max samples",
            "N x N samples of a refined pixel, with adaptive sampling", 1, RenderSettings.MAX_SAMPLES, 1, 0,
            RenderSettings::maxSamples);

    /**
     * The contribution cutoff as a fixed weight (0: off). The scene's automatic cutoff has no
     * number: its value reads as NaN and is shown as "auto".
     */
    static final Setting CUTOFF = new Setting("cutoff", "Reflection cutoff",
            "Stop a reflected path once its weight (the product of ks C) falls below this (0: off, every path"
                    + " runs to the depth bound); the scene's 'auto' cannot change an 8-bit result",
            0, 1, 0.001, 4, r -> r.cutoff().automatic() ? Double.NaN : r.cutoff().weight());

    /** The settings of the scene file that the window can override, in dialog order. */
    static final List<Setting> SCENE_SETTINGS = List.of(WIDTH, HEIGHT, DEPTH, SAMPLES, ADAPTIVE, MAX_SAMPLES, CUTOFF);

    /** {@code v} where a spinner needs a number: the scene's "auto" starts the spinner at the minimum. */
    double spinnerValue(double v) {
        return Double.isNaN(v) ? min : v;
    }

    boolean integer() {
        return decimals == 0;
    }

    /** {@code v} as this setting shows it: "640", "0.05". */
    String format(double v) {
        if (Double.isNaN(v)) {
            return "auto";
        }
        if (integer()) {
            return Long.toString(Math.round(v));
        }
        String s = String.format(java.util.Locale.ROOT, "%." + decimals + "f", v);
        return s.contains(".") ? s.replaceAll("0+$", "").replaceAll("\\.$", "") : s;
    }
}
