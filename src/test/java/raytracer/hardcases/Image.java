package raytracer.hardcases;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.function.IntPredicate;
import javax.imageio.ImageIO;
import raytracer.render.Framebuffer;

/**
 * A rendered image as linear, unclamped doubles (the renderer's or the textbook tracer's), with
 * the measurements the hard cases need. Immutable once built.
 */
final class Image {

    final int width, height;
    private final double[] rgb;

    Image(int width, int height, double[] rgb) {
        this.width = width;
        this.height = height;
        this.rgb = rgb;
    }

    static Image of(Framebuffer fb) {
        double[] v = new double[3 * fb.width() * fb.height()];
        for (int y = 0; y < fb.height(); y++) {
            for (int x = 0; x < fb.width(); x++) {
                for (int c = 0; c < 3; c++) {
                    v[3 * (y * fb.width() + x) + c] = fb.get(x, y, c);
                }
            }
        }
        return new Image(fb.width(), fb.height(), v);
    }

    double get(int x, int y, int c) {
        return rgb[3 * (y * width + x) + c];
    }

    /** Channel values that are NaN or infinite. */
    long nonFinite() {
        long n = 0;
        for (double v : rgb) {
            if (!Double.isFinite(v)) {
                n++;
            }
        }
        return n;
    }

    /** Whether pixel i (row-major) is exactly the colour (r, g, b). */
    boolean is(int i, double r, double g, double b) {
        return rgb[3 * i] == r && rgb[3 * i + 1] == g && rgb[3 * i + 2] == b;
    }

    int count(IntPredicate pixel) {
        int n = 0;
        for (int i = 0; i < width * height; i++) {
            if (pixel.test(i)) {
                n++;
            }
        }
        return n;
    }

    /** The model's 8-bit value of channel c of pixel i. */
    int byteOf(int i, int c) {
        return Framebuffer.toByte(rgb[3 * i + c]);
    }

    double value(int i, int c) {
        return rgb[3 * i + c];
    }

    /**
     * Fraction of pixels whose 8-bit channels all agree with {@code o}'s within {@code tolerance}
     * levels of 255.
     */
    double agreement(Image o, int tolerance) {
        int same = 0;
        for (int i = 0; i < width * height; i++) {
            boolean ok = true;
            for (int c = 0; c < 3; c++) {
                ok &= Math.abs(byteOf(i, c) - o.byteOf(i, c)) <= tolerance;
            }
            if (ok) {
                same++;
            }
        }
        return same / (double) (width * height);
    }

    boolean sameBits(Image o) {
        if (o.width != width || o.height != height) {
            return false;
        }
        for (int i = 0; i < rgb.length; i++) {
            if (Double.doubleToRawLongBits(rgb[i]) != Double.doubleToRawLongBits(o.rgb[i])) {
                return false;
            }
        }
        return true;
    }

    /** Pixels whose 8-bit channels differ from {@code o}'s by more than {@code tolerance}. */
    boolean[] differences(Image o, int tolerance) {
        boolean[] d = new boolean[width * height];
        for (int i = 0; i < d.length; i++) {
            for (int c = 0; c < 3; c++) {
                d[i] |= Math.abs(byteOf(i, c) - o.byteOf(i, c)) > tolerance;
            }
        }
        return d;
    }

    /** Writes the image as PNG with every value multiplied by {@code gain} before quantisation. */
    void writePng(Path file, double gain) throws IOException {
        writePng(file, gain, null);
    }

    /** The same, with the marked pixels painted red. */
    void writePng(Path file, double gain, boolean[] marked) throws IOException {
        BufferedImage img = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < height; y++) {
            for (int x = 0; x < width; x++) {
                int i = y * width + x;
                int r = Framebuffer.toByte(gain * rgb[3 * i]), g = Framebuffer.toByte(gain * rgb[3 * i + 1]),
                        b = Framebuffer.toByte(gain * rgb[3 * i + 2]);
                if (!Double.isFinite(rgb[3 * i]) || !Double.isFinite(rgb[3 * i + 1]) || !Double.isFinite(rgb[3 * i + 2])) {
                    r = 255; g = 0; b = 255; // non-finite pixels shown in magenta
                }
                if (marked != null && marked[i]) {
                    r = 255; g = 0; b = 0;
                }
                img.setRGB(x, y, r << 16 | g << 8 | b);
            }
        }
        Files.createDirectories(file.toAbsolutePath().getParent());
        ImageIO.write(img, "png", file.toFile());
    }
}
