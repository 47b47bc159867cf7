package raytracer.image;

import ar.com.hjg.pngj.FilterType;
import ar.com.hjg.pngj.ImageInfo;
import ar.com.hjg.pngj.ImageLineByte;
import ar.com.hjg.pngj.ImageLineInt;
import ar.com.hjg.pngj.PngWriter;
import ar.com.hjg.pngj.PngjException;
import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import java.awt.image.ComponentSampleModel;
import java.awt.image.DataBuffer;
import java.awt.image.Raster;
import java.awt.image.RenderedImage;
import java.io.IOException;
import java.io.OutputStream;
import javax.imageio.IIOImage;
import javax.imageio.ImageTypeSpecifier;
import javax.imageio.ImageWriteParam;
import javax.imageio.ImageWriter;
import javax.imageio.metadata.IIOMetadata;
import javax.imageio.stream.ImageOutputStream;

/**
 * An ImageIO writer of PNG files for RGB and RGBA images of 8 or 16 bits a sample, which encodes
 * through PNGJ: rows are read from the image a band at a time (an image that computes its rows on
 * request, as a render's pixels do, never exists whole in memory), handed to PNGJ without the
 * per-sample conversions of the JDK's writer, deflated at the level the parameters ask and
 * checksummed by {@link java.util.zip.CRC32}. About five times faster than the JDK's PNG writer on
 * an 800 x 800 render (docs/performance.md). Rows are written unfiltered, as the JDK's writer
 * does for RGB images; the pixels a reader decodes are the image's exactly.
 */
final class PngImageWriter extends ImageWriter {

    /** Rows read from the image at a time. */
    private static final int BAND = 16;

    PngImageWriter(PngImageWriterSpi spi) {
        super(spi);
    }

    @Override
    public ImageWriteParam getDefaultWriteParam() {
        return new Param();
    }

    @Override
    public void write(IIOMetadata streamMetadata, IIOImage iioImage, ImageWriteParam param) throws IOException {
        if (!(getOutput() instanceof ImageOutputStream stream)) {
            throw new IllegalStateException("no output stream set");
        }
        RenderedImage image = iioImage.getRenderedImage();
        if (image == null || !originatingProvider.canEncodeImage(image)) {
            throw new IllegalArgumentException("not an RGB or RGBA image of 8 or 16 bits a sample");
        }
        int w = image.getWidth(), h = image.getHeight();
        int bands = image.getSampleModel().getNumBands();
        int bits = image.getSampleModel().getSampleSize(0);
        ImageInfo info = new ImageInfo(w, h, bits, bands == 4);
        PngWriter png = new PngWriter(new Out(stream), info);
        png.setShouldCloseStream(false);
        png.setCompLevel(level(param));
        png.setFilterType(FilterType.FILTER_NONE);
        processImageStarted(0);
        try {
            ImageLineByte bytes = bits == 8 ? new ImageLineByte(info) : null;
            ImageLineInt ints = bits == 16 ? new ImageLineInt(info) : null;
            int[] samples = null;
            short[] shorts = null;
            for (int y0 = image.getMinY(); y0 < image.getMinY() + h; y0 += BAND) {
                if (abortRequested()) {
                    processWriteAborted();
                    return;
                }
                int n = Math.min(BAND, image.getMinY() + h - y0);
                Raster band = image instanceof BufferedImage b ? b.getRaster()
                        : image.getData(new Rectangle(image.getMinX(), y0, w, n));
                // Samples in band order a pixel, as the data elements of a component raster are.
                boolean elements = band.getSampleModel() instanceof ComponentSampleModel
                        && band.getSampleModel().getNumDataElements() == bands;
                for (int y = y0; y < y0 + n; y++) {
                    if (bits == 8 && elements && band.getTransferType() == DataBuffer.TYPE_BYTE) {
                        band.getDataElements(image.getMinX(), y, w, 1, bytes.getScanline());
                    } else if (bits == 16 && elements && band.getTransferType() == DataBuffer.TYPE_USHORT) {
                        shorts = (short[]) band.getDataElements(image.getMinX(), y, w, 1, shorts);
                        int[] line = ints.getScanline();
                        for (int i = 0; i < line.length; i++) {
                            line[i] = shorts[i] & 0xffff;
                        }
                    } else {
                        samples = band.getPixels(image.getMinX(), y, w, 1, samples);
                        if (bits == 8) {
                            byte[] line = bytes.getScanline();
                            for (int i = 0; i < line.length; i++) {
                                line[i] = (byte) samples[i];
                            }
                        } else {
                            System.arraycopy(samples, 0, ints.getScanline(), 0, samples.length);
                        }
                    }
                    png.writeRow(bits == 8 ? bytes : ints);
                }
                processImageProgress(100f * (y0 + n - image.getMinY()) / h);
            }
            png.end();
        } catch (PngjException e) {
            // PNGJ wraps the stream's IOException in its own unchecked exception.
            throw e.getCause() instanceof IOException io ? io : new IOException(e.getMessage(), e);
        } finally {
            png.close();
        }
        processImageComplete();
    }

    /**
     * The deflate level: {@code 9 - round(9 quality)}, from 9 for quality 0 (the smallest file) to
     * 0 for 1, and 4 without an explicit quality, as the JDK's PNG writer maps them.
     */
    private static int level(ImageWriteParam param) {
        if (param == null || param.getCompressionMode() != ImageWriteParam.MODE_EXPLICIT) {
            return 4;
        }
        return Math.max(0, Math.min(9, 9 - Math.round(9 * param.getCompressionQuality())));
    }

    @Override
    public IIOMetadata getDefaultStreamMetadata(ImageWriteParam param) {
        return null;
    }

    @Override
    public IIOMetadata getDefaultImageMetadata(ImageTypeSpecifier type, ImageWriteParam param) {
        return null;
    }

    @Override
    public IIOMetadata convertStreamMetadata(IIOMetadata in, ImageWriteParam param) {
        return null;
    }

    @Override
    public IIOMetadata convertImageMetadata(IIOMetadata in, ImageTypeSpecifier type, ImageWriteParam param) {
        return null;
    }

    /** Deflate's level as ImageIO's compression quality; "Deflate" is the only type, always set. */
    private static final class Param extends ImageWriteParam {
        Param() {
            canWriteCompressed = true;
            compressionTypes = new String[] {"Deflate"};
            compressionType = "Deflate";
            compressionQuality = 0.5f;
        }

        @Override
        public void unsetCompression() {
            super.unsetCompression();
            compressionType = "Deflate";
            compressionQuality = 0.5f;
        }
    }

    /** The ImageIO stream as the output stream PNGJ writes to; closing it is the caller's business. */
    private static final class Out extends OutputStream {
        private final ImageOutputStream stream;

        Out(ImageOutputStream stream) {
            this.stream = stream;
        }

        @Override
        public void write(int b) throws IOException {
            stream.write(b);
        }

        @Override
        public void write(byte[] b, int off, int len) throws IOException {
            stream.write(b, off, len);
        }

        @Override
        public void flush() throws IOException {
            stream.flush();
        }

        @Override
        public void close() {
        }
    }
}
