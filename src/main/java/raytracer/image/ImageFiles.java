package raytracer.image;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.Iterator;
import javax.imageio.ImageIO;
import javax.imageio.ImageWriter;
import javax.imageio.stream.ImageOutputStream;
import raytracer.render.Framebuffer;

/**
 * Writes images safely: the picture goes to a temporary file in the target folder, which is
 * flushed to disk and then moved over the target in one step. A failure at any point (a full
 * disk, an I/O error, an exception in the encoder) deletes the temporary file and leaves any
 * existing file at the target untouched, so no failure leaves a truncated image. Stateless;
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

    public static void write(Framebuffer fb, Path target) throws IOException {
        write(toImage(fb), target);
    }

    /**
     * Writes {@code image} to {@code target} in the format its extension names.
     *
     * @throws UnsupportedFormatException if the extension is not one of {@link ImageFormat#supported()}
     * @throws IOException                if the file cannot be written; the target is then unchanged
     */
    public static void write(BufferedImage image, Path target) throws IOException {
        ImageFormat format = ImageFormat.of(target).orElseThrow(() -> new UnsupportedFormatException(target));
        write(image, target, format);
    }

    public static void write(BufferedImage image, Path target, ImageFormat format) throws IOException {
        Path absolute = target.toAbsolutePath();
        Path dir = absolute.getParent();
        if (dir == null || !Files.isDirectory(dir)) {
            throw new IOException("the folder " + (dir == null ? target : dir) + " does not exist");
        }
        if (Files.isDirectory(absolute)) {
            throw new IOException(target + " is a folder");
        }
        Path tmp = Files.createTempFile(dir, "." + absolute.getFileName() + ".", ".part");
        boolean moved = false;
        try {
            encode(image, tmp, format);
            try {
                Files.move(tmp, absolute, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(tmp, absolute, StandardCopyOption.REPLACE_EXISTING);
            }
            moved = true;
        } finally {
            if (!moved) {
                Files.deleteIfExists(tmp);
            }
        }
    }

    private static void encode(BufferedImage image, Path file, ImageFormat format) throws IOException {
        Iterator<ImageWriter> writers = ImageIO.getImageWritersByFormatName(format.imageIoName());
        if (!writers.hasNext()) {
            throw new IOException("no ImageIO writer for " + format.extension() + " is installed");
        }
        ImageWriter writer = writers.next();
        try (OutputStream out = Files.newOutputStream(file);
             ImageOutputStream stream = ImageIO.createImageOutputStream(out)) {
            writer.setOutput(stream);
            writer.write(image);
            stream.flush();
            out.flush();
        } finally {
            writer.dispose();
        }
        // Make the bytes durable before the rename makes them visible.
        try (var channel = java.nio.channels.FileChannel.open(file, java.nio.file.StandardOpenOption.WRITE)) {
            channel.force(true);
        }
    }
}
