package raytracer.render;

/**
 * A render's linear pixels, read row by row by an image writer: the rows of a framebuffer, or of
 * a render made band by band as they are read ({@link BandRenderer}). Row 0 is the top row of
 * the rows' own rectangle.
 */
public interface PixelRows {

    int width();

    int height();

    /** Whether {@link #read} gives coverage (alpha) values. */
    boolean hasCoverage();

    /**
     * Reads row {@code y}: its linear colours into {@code rgb[0 .. 3 width)} and, when
     * {@code alpha} is not null, its coverage into {@code alpha[0 .. width)}.
     *
     * @throws RenderException if the render of the row failed
     */
    void read(int y, double[] rgb, double[] alpha);

    /** The pixels of {@code region} of {@code fb} (in the image's coordinates). */
    static PixelRows of(Framebuffer fb, Region region) {
        if (!region.fits(fb.width(), fb.height())) {
            throw new IllegalArgumentException("the region " + region + " lies outside the image");
        }
        boolean coverage = fb.hasCoverage();
        return new PixelRows() {
            @Override
            public int width() {
                return region.width();
            }

            @Override
            public int height() {
                return region.height();
            }

            @Override
            public boolean hasCoverage() {
                return coverage;
            }

            @Override
            public void read(int y, double[] rgb, double[] alpha) {
                int iy = region.y0() + y;
                fb.getRow(region.x0(), iy, region.width(), rgb, 0);
                if (alpha != null) {
                    for (int x = 0; x < region.width(); x++) {
                        alpha[x] = fb.coverage(region.x0() + x, iy);
                    }
                }
            }
        };
    }

    /** The whole image of {@code fb}. */
    static PixelRows of(Framebuffer fb) {
        return of(fb, Region.whole(fb.width(), fb.height()));
    }
}
