package raytracer.render;

import java.util.SplittableRandom;
import raytracer.geometry.Ray;

/**
 * Computes the colour of one pixel: the ray through its centre for one sample, or the mean of
 * {@code N x N} stratified samples, each jittered inside its cell. The jitter of a pixel comes
 * from a generator seeded by the pixel's position alone, so the image is the same on every run
 * and whatever thread renders the pixel. Not thread-safe (one per worker).
 */
final class PixelSampler {

    private static final long SEED = 0x5DEECE66DL;

    private final PrimaryRays camera;
    private final Tracer tracer;
    private final int samples;
    private final int width;
    private final double[] sample = new double[3];

    PixelSampler(PrimaryRays camera, Tracer tracer, int samples, int width) {
        this.camera = camera;
        this.tracer = tracer;
        this.samples = samples;
        this.width = width;
    }

    void pixel(int i, int j, double[] out) {
        if (samples == 1) {
            tracer.trace(camera.through(i + 0.5, j + 0.5), out);
            return;
        }
        SplittableRandom random = new SplittableRandom(SEED ^ ((long) j * width + i) * 0x9E3779B97F4A7C15L);
        double r = 0, g = 0, b = 0;
        double cell = 1.0 / samples;
        for (int sy = 0; sy < samples; sy++) {
            for (int sx = 0; sx < samples; sx++) {
                Ray ray = camera.through(i + (sx + random.nextDouble()) * cell, j + (sy + random.nextDouble()) * cell);
                tracer.trace(ray, sample);
                r += sample[0];
                g += sample[1];
                b += sample[2];
            }
        }
        double inv = 1.0 / (samples * samples);
        out[0] = r * inv;
        out[1] = g * inv;
        out[2] = b * inv;
    }
}
