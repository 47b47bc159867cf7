package raytracer.reference;

import java.awt.image.BufferedImage;
import raytracer.render.Framebuffer;

/**
 * The difference between the image a scene should give (the reference tracer's) and the image
 * the program gives, on 8-bit values (each channel clamped to [0, 1], then {@code round(255 v)}).
 *
 * @param pixels   pixels compared
 * @param differ   pixels with some channel off by at least one step
 * @param beyondOne pixels with some channel off by more than one step
 * @param max      the largest difference of a channel, in steps
 */
record Comparison(int width, int height, int pixels, int differ, int beyondOne, int max, int[] steps) {

    static int toByte(double v) {
        return !(v > 0) ? 0 : v >= 1 ? 255 : (int) Math.round(255 * v);
    }

    static Comparison of(double[] expected, Framebuffer actual) {
        int w = actual.width(), h = actual.height();
        int differ = 0, beyond = 0, max = 0;
        int[] steps = new int[w * h];
        for (int j = 0; j < h; j++) {
            for (int i = 0; i < w; i++) {
                int worst = 0;
                for (int c = 0; c < 3; c++) {
                    int d = Math.abs(toByte(expected[3 * (j * w + i) + c]) - Framebuffer.toByte(actual.get(i, j, c)));
                    if (!Double.isFinite(expected[3 * (j * w + i) + c])) {
                        d = 255;
                    }
                    worst = Math.max(worst, d);
                }
                steps[j * w + i] = worst;
                differ += worst > 0 ? 1 : 0;
                beyond += worst > 1 ? 1 : 0;
                max = Math.max(max, worst);
            }
        }
        return new Comparison(w, h, w * h, differ, beyond, max, steps);
    }

    double differShare() {
        return (double) differ / pixels;
    }

    /** The reference's image as 8-bit RGB. */
    static BufferedImage image(double[] rgb, int w, int h) {
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        for (int j = 0; j < h; j++) {
            for (int i = 0; i < w; i++) {
                int k = 3 * (j * w + i);
                img.setRGB(i, j, toByte(rgb[k]) << 16 | toByte(rgb[k + 1]) << 8 | toByte(rgb[k + 2]));
            }
        }
        return img;
    }

    /** The program's image dimmed to grey, with the pixels that differ by one step in yellow, by more in red. */
    BufferedImage differenceImage(Framebuffer actual) {
        BufferedImage img = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        for (int j = 0; j < height; j++) {
            for (int i = 0; i < width; i++) {
                int s = steps[j * width + i];
                int rgb;
                if (s > 1) {
                    rgb = 0xFF2020;
                } else if (s == 1) {
                    rgb = 0xFFD000;
                } else {
                    int v = actual.rgb8(i, j);
                    int grey = ((v >> 16 & 0xFF) + (v >> 8 & 0xFF) + (v & 0xFF)) / 3 / 3;
                    rgb = grey << 16 | grey << 8 | grey;
                }
                img.setRGB(i, j, rgb);
            }
        }
        return img;
    }
}
