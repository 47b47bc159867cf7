package raytracer.render;

/**
 * The linear, unclamped colour of the pixels of a render, row 0 at the top, and optionally their
 * coverage (the share of camera samples whose primary ray met something: 0 where it met nothing,
 * which image files write as alpha). This is the only mutable state of a render: each pixel is
 * written by exactly one worker, once, and read by listeners after the
 * {@link TileListener#tileFinished} call that publishes it.
 *
 * <p>A framebuffer may hold only a {@linkplain #part() part} of its image (a render region, a band
 * of rows): pixels are always addressed in the image's coordinates; writes outside the part are
 * ignored; reads outside it come from the {@linkplain #base() base} framebuffer, if any (the
 * image the region was rendered over, never written), else are black with coverage 0.
 */
public final class Framebuffer {

    /** Bytes of memory per pixel: three doubles. */
    public static final int BYTES_PER_PIXEL = 3 * Double.BYTES;
    /** Bytes more per pixel when coverage is kept. */
    public static final int COVERAGE_BYTES_PER_PIXEL = Float.BYTES;

    private final int width, height;
    private final int x0, y0, w, h;
    private final double[] rgb;
    private final float[] coverage;
    private final Framebuffer base;

    /** A framebuffer for the whole of a {@code width x height} image, without coverage. */
    public Framebuffer(int width, int height) {
        this(width, height, Region.whole(width, height), false, null);
    }

    /**
     * @param part     the pixels this framebuffer holds
     * @param coverage whether to keep each pixel's coverage
     * @param base     the image shown outside {@code part} (same size), or null
     */
    public Framebuffer(int width, int height, Region part, boolean coverage, Framebuffer base) {
        if (!part.fits(width, height)) {
            throw new IllegalArgumentException("the part " + part + " lies outside the " + width + " x " + height + " image");
        }
        if (base != null && (base.width != width || base.height != height)) {
            throw new IllegalArgumentException("the base has another size");
        }
        this.width = width;
        this.height = height;
        this.x0 = part.x0();
        this.y0 = part.y0();
        this.w = part.width();
        this.h = part.height();
        long n = (long) w * h;
        if (3 * n > Integer.MAX_VALUE - 8) {
            throw new IllegalArgumentException("a framebuffer holds at most " + (Integer.MAX_VALUE / 3) + " pixels");
        }
        this.rgb = new double[(int) (3 * n)];
        this.coverage = coverage ? new float[(int) n] : null;
        this.base = base;
    }

    /** How many framebuffers a read outside the part may pass through (0 without a base). */
    public int depth() {
        return base == null ? 0 : 1 + base.depth();
    }

    /** A framebuffer of the whole image with this one's pixels, read through the bases once. */
    public Framebuffer flattened() {
        Framebuffer f = new Framebuffer(width, height, Region.whole(width, height), hasCoverage() || hasCoverageBelow(), null);
        for (int y = 0; y < height; y++) {
            for (int x = 0; x < width; x++) {
                f.set(x, y, get(x, y, 0), get(x, y, 1), get(x, y, 2));
                f.setCoverage(x, y, coverage(x, y));
            }
        }
        return f;
    }

    private boolean hasCoverageBelow() {
        return base != null && (base.hasCoverage() || base.hasCoverageBelow());
    }

    /** Bytes a framebuffer of {@code pixels} pixels takes, with or without coverage. */
    public static long bytesFor(long pixels, boolean coverage) {
        return pixels * (BYTES_PER_PIXEL + (coverage ? COVERAGE_BYTES_PER_PIXEL : 0));
    }

    /** The image's width (not the part's). */
    public int width() {
        return width;
    }

    /** The image's height (not the part's). */
    public int height() {
        return height;
    }

    /** The pixels this framebuffer holds. */
    public Region part() {
        return new Region(x0, y0, x0 + w, y0 + h);
    }

    /** The framebuffer read outside the part, or null. */
    public Framebuffer base() {
        return base;
    }

    public boolean hasCoverage() {
        return coverage != null;
    }

    private boolean inPart(int x, int y) {
        return x >= x0 && y >= y0 && x - x0 < w && y - y0 < h;
    }

    void set(int x, int y, double r, double g, double b) {
        if (!inPart(x, y)) {
            return;
        }
        int i = 3 * ((y - y0) * w + x - x0);
        rgb[i] = r;
        rgb[i + 1] = g;
        rgb[i + 2] = b;
    }

    void setCoverage(int x, int y, double a) {
        if (coverage != null && inPart(x, y)) {
            coverage[(y - y0) * w + x - x0] = (float) a;
        }
    }

    /** Linear value of channel {@code c} (0 red, 1 green, 2 blue) of pixel (x, y). */
    public double get(int x, int y, int c) {
        if (inPart(x, y)) {
            return rgb[3 * ((y - y0) * w + x - x0) + c];
        }
        return base != null ? base.get(x, y, c) : 0;
    }

    /**
     * Copies the linear values of pixels {@code x .. x + n} of row {@code y} into
     * {@code out[at .. at + 3 n)}, as {@link #get} reads them one by one (from the base, or black,
     * outside the part).
     */
    public void getRow(int x, int y, int n, double[] out, int at) {
        if (y >= y0 && y - y0 < h && x >= x0 && x + n - x0 <= w) {
            System.arraycopy(rgb, 3 * ((y - y0) * w + x - x0), out, at, 3 * n);
            return;
        }
        for (int i = 0; i < n; i++) {
            out[at + 3 * i] = get(x + i, y, 0);
            out[at + 3 * i + 1] = get(x + i, y, 1);
            out[at + 3 * i + 2] = get(x + i, y, 2);
        }
    }

    /**
     * The coverage of pixel (x, y): the share of its camera samples whose primary ray met
     * something. 1 inside the part when coverage is not kept; outside it, the base's (0 without one).
     */
    public double coverage(int x, int y) {
        if (inPart(x, y)) {
            return coverage == null ? 1 : coverage[(y - y0) * w + x - x0];
        }
        return base != null ? base.coverage(x, y) : 0;
    }

    /** The model's 8-bit value of a linear channel: clamped to [0, 1], then {@code round(255 v)}. */
    public static int toByte(double v) {
        if (!(v > 0)) {
            return 0; // also NaN, which a correct render never produces
        }
        if (v >= 1) {
            return 255;
        }
        // Math.round(x) for 0 < x < 255 without its bit manipulation: x + 0.5 is exact, or rounds
        // without crossing an integer, for x >= 0.5; below that (0.49999999999999994 + 0.5 rounds
        // to 1) the answer is 0.
        double x = 255 * v;
        return x < 0.5 ? 0 : (int) (x + 0.5);
    }

    /** Pixel (x, y) as packed 8-bit {@code 0xRRGGBB}. */
    public int rgb8(int x, int y) {
        if (inPart(x, y)) {
            int i = 3 * ((y - y0) * w + x - x0);
            return toByte(rgb[i]) << 16 | toByte(rgb[i + 1]) << 8 | toByte(rgb[i + 2]);
        }
        return base != null ? base.rgb8(x, y) : 0;
    }

    /** Number of channel values of the part that are NaN or infinite (zero for a correct render). */
    public long nonFiniteCount() {
        long n = 0;
        for (double v : rgb) {
            if (!Double.isFinite(v)) {
                n++;
            }
        }
        return n;
    }

    /** Packed 8-bit pixels of the whole image, row by row, as {@link java.awt.image.BufferedImage#TYPE_INT_RGB} stores them. */
    public int[] toRgb8() {
        int[] out = new int[width * height];
        for (int y = 0; y < height; y++) {
            for (int x = 0; x < width; x++) {
                out[y * width + x] = rgb8(x, y);
            }
        }
        return out;
    }
}
