package raytracer.accuracy;

import java.util.Objects;
import raytracer.scene.Cutoff;
import raytracer.scene.RenderSettings;

/**
 * One render setting of the study, applied to a scene's own settings. Immutable.
 *
 * @param family     what the setting varies
 * @param label      how tables and plots name it
 * @param samples    samples per axis (base samples with adaptive sampling)
 * @param adaptive   adaptive threshold, 0 for uniform sampling
 * @param maxSamples samples per axis of refined pixels (adaptive only)
 * @param depth      reflection bound, or {@link #FULL_DEPTH} for the scene's own
 * @param cutoff     contribution cutoff
 */
public record Setting(Family family, String label, int samples, double adaptive, int maxSamples, int depth,
                      Cutoff cutoff) {

    public static final int FULL_DEPTH = -1;

    /** The groups of settings, each varying one thing from the scene's own settings. */
    public enum Family {
        /** {@code N x N} samples in every pixel, full depth, automatic cutoff. */
        UNIFORM("uniform"),
        /** One sample, refined where neighbours differ, full depth, automatic cutoff. */
        ADAPTIVE("adaptive"),
        /** One sample, depths 1 to full, no cutoff. */
        DEPTH("depth, cutoff off"),
        /** One sample, depths 1 to full, automatic cutoff. */
        DEPTH_CUTOFF("depth, cutoff auto"),
        /** One sample, full depth, a fixed cutoff weight. */
        FIXED_CUTOFF("fixed cutoff");

        private final String title;

        Family(String title) {
            this.title = title;
        }

        public String title() {
            return title;
        }
    }

    public Setting {
        Objects.requireNonNull(family);
        Objects.requireNonNull(label);
        Objects.requireNonNull(cutoff);
    }

    public static Setting uniform(int n) {
        return new Setting(Family.UNIFORM, n + "x" + n, n, 0, n, FULL_DEPTH, Cutoff.AUTO);
    }

    public static Setting adaptive(double threshold, int max) {
        return new Setting(Family.ADAPTIVE, "adaptive " + threshold + " max " + max + "x" + max, 1, threshold, max,
                FULL_DEPTH, Cutoff.AUTO);
    }

    public static Setting depth(int d, boolean cutoff) {
        return new Setting(cutoff ? Family.DEPTH_CUTOFF : Family.DEPTH, "depth " + d + (cutoff ? " cutoff auto" : ""),
                1, 0, 1, d, cutoff ? Cutoff.AUTO : Cutoff.OFF);
    }

    public static Setting fixedCutoff(double w) {
        return new Setting(Family.FIXED_CUTOFF, "cutoff " + w, 1, 0, 1, FULL_DEPTH, Cutoff.weight(w));
    }

    /** The scene's settings {@code full} changed by this setting. */
    public RenderSettings apply(RenderSettings full) {
        return full.withDepth(depth == FULL_DEPTH ? full.depth() : depth)
                .withSampling(samples, adaptive, adaptive > 0 ? maxSamples : full.maxSamples())
                .withCutoff(cutoff);
    }

    /** Whether this is one of the depth or cutoff settings, measured against the one-sample full-depth image too. */
    public boolean isDepthStudy() {
        return family == Family.DEPTH || family == Family.DEPTH_CUTOFF || family == Family.FIXED_CUTOFF;
    }
}
