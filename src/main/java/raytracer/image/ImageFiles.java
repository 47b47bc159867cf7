package raytracer.image;

import java.awt.image.BufferedImage;
import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.Iterator;
import java.util.Locale;
import javax.imageio.IIOImage;
import javax.imageio.ImageIO;
import javax.imageio.ImageWriteParam;
import javax.imageio.ImageWriter;
import javax.imageio.stream.FileImageOutputStream;
import javax.imageio.stream.ImageOutputStream;
import javax.imageio.stream.MemoryCacheImageOutputStream;
import raytracer.render.Framebuffer;
import raytracer.render.PixelRows;

/**
 * Writes images safely ({@link AtomicOutput}: a temporary file moved over the target, never a
 * truncated file) in the format the file's extension names, from a render's linear values. The
 * pixels are converted as the writer reads them, a few rows at a time ({@link RowsImage}): the
 * image is never held converted in memory beside the framebuffer, except by the writers that ask
 * for the whole raster at once (PPM, JPEG, TGA: {@link ImageFormat#streamsRows()}). Stateless;
 * safe to call from any thread.
 */
public final class ImageFiles {

    private ImageFiles() {
    }

    /** The framebuffer's 8-bit image (clamped, rounded, no gamma), as the model defines it. */
    public static BufferedImage toImage(Framebuffer fb) {
        BufferedImage image = new BufferedImage(fb.width(), fb.height(), BufferedImage.TYPE_INT_RGB);
        image.setRGB(0, 0, fb.width(), fb.height(), fb.toRgb8(), 0, fb.width());
        return image;
    }

    /** Writes the framebuffer in the format of the target's extension, 8-bit linear. */
    public static void write(Framebuffer fb, Path target) throws IOException {
        write(PixelRows.of(fb), target, OutputOptions.DEFAULT);
    }

    /**
     * Writes {@code rows} to {@code target} in the format its extension names, as {@code options} say.
     *
     * @throws UnsupportedFormatException if the extension is not one of {@link ImageFormat#supported()}
     * @throws IllegalArgumentException   if the format cannot hold what the options ask
     * @throws IOException                if the file cannot be written; the target is then unchanged
     */
    public static void write(PixelRows rows, Path target, OutputOptions options) throws IOException {
        ImageFormat format = ImageFormat.of(target).orElseThrow(() -> new UnsupportedFormatException(target));
        write(rows, target, format, options);
    }

    public static void write(PixelRows rows, Path target, ImageFormat format, OutputOptions options) throws IOException {
        String problem = options.problemWith(format);
        if (problem != null) {
            throw new IllegalArgumentException(problem);
        }
        if (format == ImageFormat.PFM) {
            AtomicOutput.write(target, file -> writePfm(rows, file));
        } else {
            RowsImage rowsImage = new RowsImage(rows, options.bitsFor(format), options.gamma(),
                    options.alpha() && rows.hasCoverage(), options.alpha(), options.background());
            // A writer that does not read rows asks for the whole raster anyway (and some read
            // only the first tile of an image that is not a BufferedImage): convert it once.
            java.awt.image.RenderedImage image = format.streamsRows() ? rowsImage
                    : format == ImageFormat.TGA ? rowsImage.toStandardBufferedImage() : rowsImage.toBufferedImage();
            AtomicOutput.write(target, file -> encode(image, file, format, options));
        }
    }

    /**
     * Writes {@code image} (8-bit pixels) to {@code target} in the format its extension names.
     *
     * @throws UnsupportedFormatException if the extension is not one of {@link ImageFormat#supported()}
     * @throws IOException                if the file cannot be written; the target is then unchanged
     */
    public static void write(BufferedImage image, Path target) throws IOException {
        ImageFormat format = ImageFormat.of(target).orElseThrow(() -> new UnsupportedFormatException(target));
        write(image, target, format);
    }

    public static void write(BufferedImage image, Path target, ImageFormat format) throws IOException {
        if (format == ImageFormat.PFM) {
            throw new IllegalArgumentException("PFM holds linear float values: write it from the framebuffer");
        }
        AtomicOutput.write(target, file -> encode(image, file, format, OutputOptions.DEFAULT));
    }

    /** The side of the image {@link #prepare} encodes. */
    private static final int PREPARE_SIZE = 192;

    /**
     * Loads and initialises what writing {@code format} with {@code options} needs (ImageIO's
     * registry of writers, the writer, AWT's colour models and rasters) by encoding a 192 x 192 image
     * into memory, and discards it. For a command that knows its output from the start: called
     * on a thread of its own while the scene is read, it takes the classes' loading and
     * initialisation off the path to the written file. Writes no file; safe to call from any thread.
     */
    public static void prepare(ImageFormat format, OutputOptions options) {
        if (format == ImageFormat.PFM || options.problemWith(format) != null) {
            return;
        }
        try {
            // Large enough (110,592 samples) for the JIT to compile the conversion of the rows
            // and the encoder's loops while the scene is read, small enough to take a few
            // milliseconds once they are.
            RowsImage image = new RowsImage(PixelRows.of(new Framebuffer(PREPARE_SIZE, PREPARE_SIZE)), options.bitsFor(format),
                    options.gamma(), false, options.alpha(), options.background());
            java.awt.image.RenderedImage converted = format.streamsRows() ? image
                    : format == ImageFormat.TGA ? image.toStandardBufferedImage() : image.toBufferedImage();
            ImageWriter writer = writerFor(format);
            try (ImageOutputStream stream = new MemoryCacheImageOutputStream(OutputStream.nullOutputStream())) {
                writer.setOutput(stream);
                writer.write(null, new IIOImage(converted, null, null), param(writer, format, options));
            } finally {
                writer.dispose();
            }
        } catch (IOException | RuntimeException e) {
            // Only a head start: the real write reports any problem.
        }
    }

    /**
     * Bytes a writer of {@code format} allocates beyond the pixels it is given: the whole
     * converted raster for a writer that reads it at once, a few rows for the others.
     */
    public static long writerBytes(ImageFormat format, OutputOptions options, int width, int height) {
        if (format.streamsRows()) {
            return 64L * width * 16;
        }
        int bits = options.bitsFor(format);
        int bands = options.alpha() ? 4 : 3;
        return (long) width * height * bands * (bits / 8);
    }

    /** ImageIO's PNG quality: 1 is the fastest deflate level, 0 the smallest file. */
    private static final float PNG_COMPRESSION_QUALITY = 0.75f;

    /**
     * The writer for each format: for PNG the project's own ({@link PngImageWriter}, through
     * PNGJ); else the JDK's where it has one that writes what we need, else TwelveMonkeys'.
     */
    private static ImageWriter writerFor(ImageFormat format) throws IOException {
        String name = switch (format) {
            case PNG -> "png";
            case PPM -> "ppm";
            case TIFF -> "tiff";
            case JPEG -> "jpeg";
            case BMP -> "bmp";
            case TGA -> "tga";
            case PFM -> throw new IllegalArgumentException("PFM has no ImageIO writer");
        };
        // The JDK's TIFF writer writes 16-bit and float samples (TwelveMonkeys' does not), and its
        // BMP writer takes any RGB image (TwelveMonkeys' only 4-byte ABGR).
        String preferred = format == ImageFormat.PNG ? "raytracer.image."
                : format == ImageFormat.PPM || format == ImageFormat.TGA ? "com.twelvemonkeys." : "com.sun.imageio.";
        ImageWriter first = null;
        for (Iterator<ImageWriter> it = ImageIO.getImageWritersByFormatName(name); it.hasNext(); ) {
            ImageWriter w = it.next();
            if (w.getClass().getName().startsWith(preferred)) {
                if (first != null) {
                    first.dispose();
                }
                return w;
            }
            if (first == null) {
                first = w;
            } else {
                w.dispose();
            }
        }
        if (first == null) {
            throw new IOException("no ImageIO writer for " + format.extension() + " is installed");
        }
        return first;
    }

    /** The writer's parameters for {@code format}: compression level and kind. */
    private static ImageWriteParam param(ImageWriter writer, ImageFormat format, OutputOptions options) {
        ImageWriteParam param = writer.getDefaultWriteParam();
        if (format == ImageFormat.PNG && param.canWriteCompressed()) {
            // Deflate at a low level: about twice as fast as the default, files a few percent
            // larger; PNG is lossless whatever the level.
            param.setCompressionMode(ImageWriteParam.MODE_EXPLICIT);
            param.setCompressionQuality(PNG_COMPRESSION_QUALITY);
        } else if (format == ImageFormat.JPEG) {
            param.setCompressionMode(ImageWriteParam.MODE_EXPLICIT);
            param.setCompressionQuality((float) options.qualityOrDefault());
        } else if (format == ImageFormat.TIFF && param.canWriteCompressed()) {
            // lossless and read by every TIFF reader
            param.setCompressionMode(ImageWriteParam.MODE_EXPLICIT);
            param.setCompressionType("LZW");
        }
        return param;
    }

    private static void encode(java.awt.image.RenderedImage image, Path file, ImageFormat format, OutputOptions options)
            throws IOException {
        ImageWriter writer = writerFor(format);
        // TIFF's writer goes back to the start of the file to write the offsets of its directory:
        // it writes to the file itself. The others write forward through a buffer in memory
        // (ImageIO.createImageOutputStream would cache the whole image in a temporary file of its
        // own first).
        boolean seeks = format == ImageFormat.TIFF;
        OutputStream out = seeks ? null : new BufferedOutputStream(Files.newOutputStream(file, StandardOpenOption.WRITE), 1 << 16);
        try (ImageOutputStream stream = seeks ? new FileImageOutputStream(file.toFile()) : new MemoryCacheImageOutputStream(out)) {
            writer.setOutput(stream);
            writer.write(null, new IIOImage(image, null, null), param(writer, format, options));
            stream.flush();
            if (out != null) {
                out.flush();
            }
        } finally {
            writer.dispose();
            if (out != null) {
                out.close();
            }
        }
    }

    /**
     * A portable float map: {@code PF}, the size, {@code -1.0} (little-endian floats, scale 1),
     * then the rows from the bottom up, three 32-bit floats per pixel, the linear values as
     * rendered (unclamped).
     */
    private static void writePfm(PixelRows rows, Path file) throws IOException {
        int w = rows.width(), h = rows.height();
        try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(file, StandardOpenOption.WRITE), 1 << 16)) {
            out.write(String.format(Locale.ROOT, "PF\n%d %d\n-1.0\n", w, h).getBytes(StandardCharsets.US_ASCII));
            double[] rgb = new double[3 * w];
            ByteBuffer row = ByteBuffer.allocate(12 * w).order(ByteOrder.LITTLE_ENDIAN);
            for (int y = h - 1; y >= 0; y--) {
                rows.read(y, rgb, null);
                row.clear();
                for (double v : rgb) {
                    row.putFloat((float) v);
                }
                out.write(row.array(), 0, row.position());
            }
        }
    }
}
