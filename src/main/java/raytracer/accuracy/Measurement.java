package raytracer.accuracy;

import java.util.Objects;

/**
 * The measured outcome of one setting on one scene. Immutable.
 *
 * @param scene            the scene's name
 * @param setting          the setting
 * @param depth            the reflection bound used
 * @param seconds          the fastest of {@code runs} timed renders, in seconds
 * @param runs             how many timed renders were made
 * @param samplesPerPixel  camera samples per pixel (primary rays, including the base ring of adaptive tiles)
 * @param raysPerPixel     all rays per pixel: camera, shadow and reflected
 * @param error            error against the reference (16 x 16 samples, full depth, no cutoff)
 * @param errorVsFullDepth for the depth and cutoff settings, error against the one-sample
 *                         full-depth image without cutoff (the effect of depth and cutoff
 *                         alone); null otherwise
 * @param cutoffChange     for the cutoff settings, the difference from the same render without
 *                         cutoff (what the cutoff alone changed); null otherwise
 */
public record Measurement(String scene, Setting setting, int depth, double seconds, int runs, double samplesPerPixel,
                          double raysPerPixel, ImageError error, ImageError errorVsFullDepth,
                          ImageError cutoffChange) {
    public Measurement {
        Objects.requireNonNull(scene);
        Objects.requireNonNull(setting);
        Objects.requireNonNull(error);
    }
}
