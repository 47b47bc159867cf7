package raytracer.scene;

import java.util.Objects;

/**
 * How a scene is rendered. Immutable.
 *
 * <p>Build settings from {@link #DEFAULT} with the {@code withX} methods rather than with the
 * canonical constructor, which grows as features are added.
 *
 * @param width             image width in pixels, 1 to {@link #MAX_SIZE}
 * @param height            image height in pixels, 1 to {@link #MAX_SIZE}
 * @param depth             the reflection bound: the number of mirror bounces a path may make
 *                          (0: no reflection), 0 to {@link #MAX_DEPTH}
 * @param samples           {@code samples x samples} stratified samples per pixel; 1 is the
 *                          pixel-centre image of the reference model
 * @param adaptiveThreshold adaptive sampling: 0 (the default) turns it off; a value in (0, 1]
 *                          makes every pixel start with {@code samples x samples} samples and
 *                          get {@code maxSamples x maxSamples} where its colour differs from a
 *                          neighbour's by more than this (in any channel, on the [0, 1] scale of
 *                          the output) or where its samples and a neighbour's see different
 *                          objects or shadows
 * @param maxSamples        samples per axis of a refined pixel, {@code samples} to
 *                          {@link #MAX_SAMPLES} (checked only when adaptive sampling is on)
 * @param cutoff            when to stop following reflections whose weight can no longer matter
 * @param animation         the frames of the scene and how fast they play ({@link Animation#STILL}: one)
 */
public record RenderSettings(int width, int height, int depth, int samples, double adaptiveThreshold,
                             int maxSamples, Cutoff cutoff, Animation animation) {

    public static final int MAX_SIZE = 16384;
    public static final int MAX_DEPTH = 1000;
    public static final int MAX_SAMPLES = 64;

    public static final int DEFAULT_WIDTH = 640;
    public static final int DEFAULT_HEIGHT = 480;
    public static final int DEFAULT_DEPTH = 5;
    /** Adaptive sampling is off by default. */
    public static final double ADAPTIVE_OFF = 0;
    public static final int DEFAULT_MAX_SAMPLES = 4;
    public static final Cutoff DEFAULT_CUTOFF = Cutoff.AUTO;

    public static final RenderSettings DEFAULT = new RenderSettings(DEFAULT_WIDTH, DEFAULT_HEIGHT, DEFAULT_DEPTH, 1,
            ADAPTIVE_OFF, DEFAULT_MAX_SAMPLES, DEFAULT_CUTOFF);

    public RenderSettings {
        if (width < 1 || width > MAX_SIZE) {
            throw new IllegalArgumentException("width must lie in [1, " + MAX_SIZE + "]: " + width);
        }
        if (height < 1 || height > MAX_SIZE) {
            throw new IllegalArgumentException("height must lie in [1, " + MAX_SIZE + "]: " + height);
        }
        if (depth < 0 || depth > MAX_DEPTH) {
            throw new IllegalArgumentException("depth must lie in [0, " + MAX_DEPTH + "]: " + depth);
        }
        if (samples < 1 || samples > MAX_SAMPLES) {
            throw new IllegalArgumentException("samples must lie in [1, " + MAX_SAMPLES + "]: " + samples);
        }
        if (!(adaptiveThreshold >= 0 && adaptiveThreshold <= 1)) {
            throw new IllegalArgumentException("adaptive threshold must lie in [0, 1] (0: off): " + adaptiveThreshold);
        }
        if (maxSamples < 1 || maxSamples > MAX_SAMPLES) {
            throw new IllegalArgumentException("max_samples must lie in [1, " + MAX_SAMPLES + "]: " + maxSamples);
        }
        if (adaptiveThreshold > 0 && maxSamples < samples) {
            throw new IllegalArgumentException("with adaptive sampling, max_samples (" + maxSamples
                    + ") must be at least samples (" + samples + ")");
        }
        Objects.requireNonNull(cutoff, "cutoff");
        Objects.requireNonNull(animation, "animation");
    }

    /** A still with these settings. */
    public RenderSettings(int width, int height, int depth, int samples, double adaptiveThreshold, int maxSamples,
                          Cutoff cutoff) {
        this(width, height, depth, samples, adaptiveThreshold, maxSamples, cutoff, Animation.STILL);
    }

    /** The settings of the reference model with the default adaptive sampling (off) and cutoff. */
    public RenderSettings(int width, int height, int depth, int samples) {
        this(width, height, depth, samples, ADAPTIVE_OFF, DEFAULT_MAX_SAMPLES, DEFAULT_CUTOFF);
    }

    public boolean adaptive() {
        return adaptiveThreshold > 0;
    }

    public RenderSettings withSize(int w, int h) {
        return new RenderSettings(w, h, depth, samples, adaptiveThreshold, maxSamples, cutoff, animation);
    }

    public RenderSettings withDepth(int d) {
        return new RenderSettings(width, height, d, samples, adaptiveThreshold, maxSamples, cutoff, animation);
    }

    public RenderSettings withSamples(int s) {
        return new RenderSettings(width, height, depth, s, adaptiveThreshold, maxSamples, cutoff, animation);
    }

    /** Adaptive sampling with this threshold in (0, 1], or off with {@link #ADAPTIVE_OFF}. */
    public RenderSettings withAdaptiveThreshold(double t) {
        return new RenderSettings(width, height, depth, samples, t, maxSamples, cutoff, animation);
    }

    public RenderSettings withMaxSamples(int m) {
        return new RenderSettings(width, height, depth, samples, adaptiveThreshold, m, cutoff, animation);
    }

    /**
     * All three sampling settings at once, so that no intermediate combination is checked (for
     * readers that meet them in any order).
     */
    public RenderSettings withSampling(int s, double adaptive, int max) {
        return new RenderSettings(width, height, depth, s, adaptive, max, cutoff, animation);
    }

    public RenderSettings withCutoff(Cutoff c) {
        return new RenderSettings(width, height, depth, samples, adaptiveThreshold, maxSamples, c, animation);
    }

    public RenderSettings withAnimation(Animation a) {
        return new RenderSettings(width, height, depth, samples, adaptiveThreshold, maxSamples, cutoff, a);
    }
}
