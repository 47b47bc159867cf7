package raytracer.scene;

/**
 * How a scene is rendered. Immutable.
 *
 * @param width     image width in pixels, 1 to {@link #MAX_SIZE}
 * @param height    image height in pixels, 1 to {@link #MAX_SIZE}
 * @param depth     the reflection bound: the number of mirror bounces a path may make
 *                  (0: no reflection), 0 to {@link #MAX_DEPTH}
 * @param samples   {@code samples x samples} stratified samples per pixel; 1 is the pixel-centre
 *                  image of the reference model
 */
public record RenderSettings(int width, int height, int depth, int samples) {

    public static final int MAX_SIZE = 16384;
    public static final int MAX_DEPTH = 1000;
    public static final int MAX_SAMPLES = 64;

    public static final int DEFAULT_WIDTH = 640;
    public static final int DEFAULT_HEIGHT = 480;
    public static final int DEFAULT_DEPTH = 5;

    public static final RenderSettings DEFAULT =
            new RenderSettings(DEFAULT_WIDTH, DEFAULT_HEIGHT, DEFAULT_DEPTH, 1);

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
    }

    public RenderSettings withSize(int w, int h) {
        return new RenderSettings(w, h, depth, samples);
    }

    public RenderSettings withDepth(int d) {
        return new RenderSettings(width, height, d, samples);
    }

    public RenderSettings withSamples(int s) {
        return new RenderSettings(width, height, depth, s);
    }
}
