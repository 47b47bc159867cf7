package raytracer.image;

import java.awt.Image;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Transparency;
import java.awt.color.ColorSpace;
import java.awt.image.ColorModel;
import java.awt.image.ComponentColorModel;
import java.awt.image.DataBuffer;
import java.awt.image.Raster;
import java.awt.image.RenderedImage;
import java.awt.image.SampleModel;
import java.awt.image.WritableRaster;
import java.util.Vector;
import raytracer.render.Framebuffer;
import raytracer.render.PixelRows;

/**
 * A render's pixels as an image writer reads them: each request for rows converts those rows from
 * the linear values (8 or 16 bits, linear or sRGB, or 32-bit float; with alpha on request) and
 * nothing is kept, so a writer that reads a few rows at a time never makes the whole image exist
 * in memory. One image of the writer's: not thread-safe.
 *
 * <p>Conversions: 8-bit linear is {@link Framebuffer#toByte} (the model's output); 16-bit is
 * {@code round(65535 v)} of the value clamped to [0, 1]; sRGB applies the IEC 61966-2-1 curve
 * before rounding; float is the value as rendered. With alpha, the alpha is the coverage and the
 * colour is the objects' alone: {@code (v - (1 - a) bg) / a} (0 where {@code a = 0}), which is
 * {@code v} itself for a fully covered pixel.
 */
final class RowsImage implements RenderedImage {

    private final PixelRows rows;
    private final int bits;
    private final OutputOptions.Gamma gamma;
    private final boolean readAlpha, writeAlpha;
    private final double[] background;
    private final ColorModel colorModel;
    private final SampleModel sampleModel;
    private final int bands;
    private double[] rgb = new double[0], alpha = new double[0];

    RowsImage(PixelRows rows, int bits, OutputOptions.Gamma gamma, boolean readAlpha, boolean writeAlpha,
              double[] background) {
        this.rows = rows;
        this.bits = bits;
        this.gamma = gamma;
        this.readAlpha = readAlpha;
        this.writeAlpha = writeAlpha;
        this.background = background;
        this.bands = writeAlpha ? 4 : 3;
        int type = bits == 8 ? DataBuffer.TYPE_BYTE : bits == 16 ? DataBuffer.TYPE_USHORT : DataBuffer.TYPE_FLOAT;
        ColorSpace cs = ColorSpace.getInstance(gamma == OutputOptions.Gamma.SRGB || bits != 32
                ? ColorSpace.CS_sRGB : ColorSpace.CS_LINEAR_RGB);
        this.colorModel = new ComponentColorModel(cs, writeAlpha, false,
                writeAlpha ? Transparency.TRANSLUCENT : Transparency.OPAQUE, type);
        this.sampleModel = colorModel.createCompatibleSampleModel(rows.width(), Math.min(rows.height(), 8));
    }

    static double srgb(double v) {
        return v <= 0.0031308 ? 12.92 * v : 1.055 * Math.pow(v, 1 / 2.4) - 0.055;
    }

    private static double clamp(double v) {
        return v > 0 ? Math.min(v, 1) : 0;
    }

    private int quantize(double v) {
        if (bits == 8 && gamma == OutputOptions.Gamma.LINEAR) {
            return Framebuffer.toByte(v);
        }
        double c = clamp(v);
        if (gamma == OutputOptions.Gamma.SRGB) {
            c = srgb(c);
        }
        return (int) Math.round(c * (bits == 8 ? 255 : 65535));
    }

    private int quantizeAlpha(double a) {
        return (int) Math.round(clamp(a) * (bits == 8 ? 255 : 65535));
    }

    /** Fills rows {@code r.y} to {@code r.y + r.height} of the raster (columns as {@code r}). */
    private void fill(WritableRaster raster, Rectangle r) {
        int w = rows.width();
        if (rgb.length < 3 * w) {
            rgb = new double[3 * w];
            alpha = new double[w];
        }
        if (bits == 8 && gamma == OutputOptions.Gamma.LINEAR && !writeAlpha) {
            fillLinear8(raster, r);
            return;
        }
        int[] ints = bits == 32 ? null : new int[bands * r.width];
        float[] floats = bits == 32 ? new float[bands * r.width] : null;
        for (int y = r.y; y < r.y + r.height; y++) {
            rows.read(y, rgb, readAlpha ? alpha : null);
            for (int x = r.x, k = 0; x < r.x + r.width; x++, k += bands) {
                double a = readAlpha ? alpha[x] : 1;
                for (int c = 0; c < 3; c++) {
                    double v = rgb[3 * x + c];
                    if (writeAlpha) {
                        v = a > 0 ? (v - (1 - a) * background[c]) / a : 0;
                    }
                    if (bits == 32) {
                        floats[k + c] = (float) v;
                    } else {
                        ints[k + c] = quantize(v);
                    }
                }
                if (writeAlpha) {
                    if (bits == 32) {
                        floats[k + 3] = (float) a;
                    } else {
                        ints[k + 3] = quantizeAlpha(a);
                    }
                }
            }
            if (bits == 32) {
                raster.setPixels(r.x, y, r.width, 1, floats);
            } else {
                raster.setPixels(r.x, y, r.width, 1, ints);
            }
        }
    }

    /**
     * {@link #fill} for the model's own output, 8-bit linear RGB: the bytes of each row handed to
     * the raster at once (its data elements, one byte a sample) rather than sample by sample.
     */
    private void fillLinear8(WritableRaster raster, Rectangle r) {
        byte[] bytes = new byte[3 * r.width];
        for (int y = r.y; y < r.y + r.height; y++) {
            rows.read(y, rgb, null);
            for (int i = 0, k = 3 * r.x; i < bytes.length; i++, k++) {
                bytes[i] = (byte) Framebuffer.toByte(rgb[k]);
            }
            raster.setDataElements(r.x, y, r.width, 1, bytes);
        }
    }

    @Override
    public Raster getData(Rectangle rect) {
        Rectangle r = rect.intersection(new Rectangle(0, 0, getWidth(), getHeight()));
        WritableRaster raster = Raster.createWritableRaster(
                colorModel.createCompatibleSampleModel(Math.max(1, r.width), Math.max(1, r.height)), new Point(r.x, r.y));
        if (!r.isEmpty()) {
            fill(raster, r);
        }
        return raster;
    }

    /** The whole image, converted once. */
    java.awt.image.BufferedImage toBufferedImage() {
        WritableRaster raster = colorModel.createCompatibleWritableRaster(getWidth(), getHeight());
        fill(raster, new Rectangle(0, 0, getWidth(), getHeight()));
        return new java.awt.image.BufferedImage(colorModel, raster, false, null);
    }

    /**
     * The whole image, converted once, as a standard 8-bit BufferedImage (3-byte BGR, or 4-byte
     * ABGR with alpha): for writers that read the bytes in that layout whatever the colour model.
     */
    java.awt.image.BufferedImage toStandardBufferedImage() {
        if (bits != 8) {
            return toBufferedImage();
        }
        java.awt.image.BufferedImage image = new java.awt.image.BufferedImage(getWidth(), getHeight(),
                writeAlpha ? java.awt.image.BufferedImage.TYPE_4BYTE_ABGR : java.awt.image.BufferedImage.TYPE_3BYTE_BGR);
        fill(image.getRaster(), new Rectangle(0, 0, getWidth(), getHeight()));
        return image;
    }

    @Override
    public Raster getData() {
        return getData(new Rectangle(0, 0, getWidth(), getHeight()));
    }

    @Override
    public Raster getTile(int tileX, int tileY) {
        return getData(new Rectangle(0, tileY * getTileHeight(), getWidth(), getTileHeight()));
    }

    @Override
    public WritableRaster copyData(WritableRaster raster) {
        if (raster == null) {
            return (WritableRaster) getData();
        }
        fill(raster, raster.getBounds().intersection(new Rectangle(0, 0, getWidth(), getHeight())));
        return raster;
    }

    @Override
    public Vector<RenderedImage> getSources() {
        return null;
    }

    @Override
    public Object getProperty(String name) {
        return Image.UndefinedProperty;
    }

    @Override
    public String[] getPropertyNames() {
        return null;
    }

    @Override
    public ColorModel getColorModel() {
        return colorModel;
    }

    @Override
    public SampleModel getSampleModel() {
        return sampleModel;
    }

    @Override
    public int getWidth() {
        return rows.width();
    }

    @Override
    public int getHeight() {
        return rows.height();
    }

    @Override
    public int getMinX() {
        return 0;
    }

    @Override
    public int getMinY() {
        return 0;
    }

    @Override
    public int getNumXTiles() {
        return 1;
    }

    @Override
    public int getNumYTiles() {
        return (getHeight() + getTileHeight() - 1) / getTileHeight();
    }

    @Override
    public int getMinTileX() {
        return 0;
    }

    @Override
    public int getMinTileY() {
        return 0;
    }

    @Override
    public int getTileWidth() {
        return getWidth();
    }

    @Override
    public int getTileHeight() {
        return sampleModel.getHeight();
    }

    @Override
    public int getTileGridXOffset() {
        return 0;
    }

    @Override
    public int getTileGridYOffset() {
        return 0;
    }
}
