package raytracer.scene;

import java.io.Serializable;

/**
 * Settings given on the command line that replace the scene's own; a null field keeps the
 * scene's value. Immutable; serializable, so that it can travel with a render to other machines.
 *
 * @param cutoff the cutoff as {@link Cutoff#parse} reads it
 */
public record SettingsOverrides(Integer width, Integer height, Integer depth, Integer samples, Double adaptive,
                                Integer maxSamples, String cutoff) implements Serializable {

    private static final long serialVersionUID = 1L;

    /** No override. */
    public static final SettingsOverrides NONE = new SettingsOverrides(null, null, null, null, null, null, null);

    /**
     * {@code r} with the overridden values.
     *
     * @throws IllegalArgumentException if the result is not valid settings (the message says why)
     */
    public RenderSettings apply(RenderSettings r) {
        if (width != null || height != null) {
            r = r.withSize(width != null ? width : r.width(), height != null ? height : r.height());
        }
        if (depth != null) {
            r = r.withDepth(depth);
        }
        if (samples != null || adaptive != null || maxSamples != null) {
            r = r.withSampling(samples != null ? samples : r.samples(),
                    adaptive != null ? adaptive : r.adaptiveThreshold(),
                    maxSamples != null ? maxSamples : r.maxSamples());
        }
        if (cutoff != null) {
            r = r.withCutoff(Cutoff.parse(cutoff));
        }
        return r;
    }

    /** {@code scene} with the overridden settings. */
    public Scene apply(Scene scene) {
        return scene.withSettings(apply(scene.settings()));
    }
}
