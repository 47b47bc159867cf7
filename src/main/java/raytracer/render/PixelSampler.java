package raytracer.render;

import java.util.SplittableRandom;
import raytracer.geometry.Intersector;
import raytracer.geometry.Ray;

/**
 * Computes the colour of one pixel from {@code n x n} samples: the ray through its centre for
 * {@code n = 1}, else the mean of {@code n x n} stratified samples, each jittered inside its cell
 * of the pixel. The jitter of a pixel comes from a generator seeded by the pixel's position (and
 * the image width) alone, so a pixel's colour for a given {@code n} is the same on every run,
 * whatever thread renders it and whatever else is rendered. With the automatic cutoff, a pixel
 * whose 8-bit value the skipped rays could change is settled ({@link Tracer#settle}) so that it has
 * the 8-bit value of the render without cutoff. Not thread-safe (one per worker).
 */
final class PixelSampler {

    /** The key of a pixel whose samples met different things (see {@link Tracer#pathKey()}). */
    static final long MIXED = 0;

    private static final long SEED = 0x5DEECE66DL;

    private final PrimaryRays camera;
    private final Tracer tracer;
    private final int width;
    private final double[] sample = new double[3];
    /** The scene's shapes when coverage is measured, else null. */
    private final Intersector coverageWorld;
    private double coverage = 1;

    PixelSampler(PrimaryRays camera, Tracer tracer, int width) {
        this(camera, tracer, width, null);
    }

    /**
     * @param coverageWorld when not null, each pixel also measures its {@linkplain #coverage()
     *                      coverage} against these shapes (one more intersection test per
     *                      camera sample, which stops at the first hit)
     */
    PixelSampler(PrimaryRays camera, Tracer tracer, int width, Intersector coverageWorld) {
        this.camera = camera;
        this.tracer = tracer;
        this.width = width;
        this.coverageWorld = coverageWorld;
    }

    /**
     * The share of the last pixel's camera samples whose ray met something (1 when coverage is
     * not measured). A primary ray meets something exactly when the tracer's first ray hits a
     * shape: both ask the same shapes for a hit at {@code 0 < t < infinity}.
     */
    double coverage() {
        return coverage;
    }

    private boolean covers(Ray ray) {
        return coverageWorld.occluded(ray, Double.POSITIVE_INFINITY);
    }

    /**
     * Samples pixel {@code (i, j)} with {@code n x n} samples and writes its mean colour to
     * {@code out[0..2]} and, in {@code out[3]}, the spread of its samples: the largest difference
     * between two samples in one channel, on values clamped to [0, 1] as the output clamps them
     * (0 for one sample).
     *
     * @return the key of what the samples met: the {@link Tracer#pathKey()} they share, or
     *         {@link #MIXED} when they differ
     */
    long pixel(int i, int j, int n, double[] out) {
        return pixel(i, j, n, out, null, null);
    }

    /**
     * As {@link #pixel(int, int, int, double[])}, and when {@code keys} is not null also records
     * each sample's path key in {@code keys[sy * n + sx]} and its colour clamped to [0, 1] in
     * {@code colours[3 (sy * n + sx) + c]}, sample {@code (sx, sy)} lying in column {@code sx}
     * and row {@code sy} of the pixel's {@code n x n} cells.
     */
    long pixel(int i, int j, int n, double[] out, long[] keys, double[] colours) {
        if (n == 1) {
            Ray centre = camera.through(i + 0.5, j + 0.5);
            tracer.trace(centre, out);
            if (coverageWorld != null) {
                coverage = covers(centre) ? 1 : 0;
            }
            out[3] = 0;
            long k = nonMixed(tracer.pathKey());
            if (keys != null) {
                keys[0] = k;
                colours[0] = clamp(out[0]);
                colours[1] = clamp(out[1]);
                colours[2] = clamp(out[2]);
            }
            return k;
        }
        tracer.beginPixel();
        long key = samples(i, j, n, out, keys, colours, false);
        if (tracer.settles() && tracer.settle(out, 1.0 / (n * n), null) == Tracer.STRICT) {
            key = samples(i, j, n, out, keys, colours, true); // within rounding of a boundary: no cutoff
        }
        return key;
    }

    /**
     * The {@code n x n} jittered samples of pixel {@code (i, j)}, with the cutoff or without
     * ({@code strict}); as {@link #pixel(int, int, int, double[], long[], double[])}.
     */
    private long samples(int i, int j, int n, double[] out, long[] keys, double[] colours, boolean strict) {
        SplittableRandom random = new SplittableRandom(SEED ^ ((long) j * width + i) * 0x9E3779B97F4A7C15L);
        double r = 0, g = 0, b = 0;
        double minR = 1, minG = 1, minB = 1, maxR = 0, maxG = 0, maxB = 0;
        long key = 0;
        boolean mixed = false;
        double cell = 1.0 / n;
        int covered = 0;
        for (int sy = 0; sy < n; sy++) {
            for (int sx = 0; sx < n; sx++) {
                Ray ray = camera.through(i + (sx + random.nextDouble()) * cell, j + (sy + random.nextDouble()) * cell);
                if (strict) {
                    tracer.traceStrict(ray, sample, null);
                } else {
                    tracer.traceSample(ray, sample, null);
                }
                if (coverageWorld != null && covers(ray)) {
                    covered++;
                }
                r += sample[0];
                g += sample[1];
                b += sample[2];
                double cr = clamp(sample[0]), cg = clamp(sample[1]), cb = clamp(sample[2]);
                minR = Math.min(minR, cr);
                minG = Math.min(minG, cg);
                minB = Math.min(minB, cb);
                maxR = Math.max(maxR, cr);
                maxG = Math.max(maxG, cg);
                maxB = Math.max(maxB, cb);
                long k = nonMixed(tracer.pathKey());
                if (keys != null) {
                    int at = sy * n + sx;
                    keys[at] = k;
                    colours[3 * at] = cr;
                    colours[3 * at + 1] = cg;
                    colours[3 * at + 2] = cb;
                }
                if (sx == 0 && sy == 0) {
                    key = k;
                } else if (k != key) {
                    mixed = true;
                }
            }
        }
        double inv = 1.0 / (n * n);
        if (coverageWorld != null) {
            coverage = covered * inv;
        }
        out[0] = r * inv;
        out[1] = g * inv;
        out[2] = b * inv;
        out[3] = Math.max(maxR - minR, Math.max(maxG - minG, maxB - minB));
        return mixed ? MIXED : key;
    }

    /** {@code v} clamped to [0, 1], as the output clamps it (NaN to 0, like {@link Framebuffer#toByte}). */
    static double clamp(double v) {
        return v > 0 ? Math.min(v, 1) : 0;
    }

    private static long nonMixed(long key) {
        return key == MIXED ? 1 : key; // keeps MIXED for pixels whose samples differ
    }
}
