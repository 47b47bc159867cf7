package raytracer.accuracy;

import raytracer.render.Framebuffer;

/**
 * How far an image is from a reference, on the 8-bit values that the output holds (each channel
 * clamped to [0, 1], then {@code round(255 v)}). Immutable.
 *
 * @param rmse      root mean square of the channel differences, in 8-bit units
 * @param max       the largest channel difference, in 8-bit units
 * @param psnr      peak signal-to-noise ratio {@code 20 log10(255 / rmse)} in dB; infinite for
 *                  identical images
 * @param shareOff2 share of pixels with some channel off by more than 2 (of 255)
 * @param shareOff0 share of pixels with some channel different at all
 */
public record ImageError(double rmse, int max, double psnr, double shareOff2, double shareOff0) {

    /** The error of {@code image} against {@code reference}, which must have the same size. */
    public static ImageError between(Framebuffer image, Framebuffer reference) {
        int w = reference.width(), h = reference.height();
        if (image.width() != w || image.height() != h) {
            throw new IllegalArgumentException("images differ in size: " + image.width() + "x" + image.height()
                    + " and " + w + "x" + h);
        }
        double sum = 0;
        int max = 0;
        long off2 = 0, off0 = 0;
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int worst = 0;
                for (int c = 0; c < 3; c++) {
                    int d = Math.abs(Framebuffer.toByte(image.get(x, y, c)) - Framebuffer.toByte(reference.get(x, y, c)));
                    sum += (double) d * d;
                    worst = Math.max(worst, d);
                }
                max = Math.max(max, worst);
                if (worst > 2) {
                    off2++;
                }
                if (worst > 0) {
                    off0++;
                }
            }
        }
        double pixels = (double) w * h;
        double rmse = Math.sqrt(sum / (3 * pixels));
        double psnr = rmse == 0 ? Double.POSITIVE_INFINITY : 20 * Math.log10(255 / rmse);
        return new ImageError(rmse, max, psnr, off2 / pixels, off0 / pixels);
    }
}
