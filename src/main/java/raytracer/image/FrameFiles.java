package raytracer.image;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.imageio.ImageIO;

/**
 * The files of an animation's frames: an output name such as {@code out/frame-####.png} in which
 * every run of {@code #} signs stands for the frame number, padded with zeros to the run's length
 * ({@code frame-0007.png}; a number longer than the run is written whole). Stateless.
 */
public final class FrameFiles {

    private static final Pattern RUN = Pattern.compile("#+");

    private FrameFiles() {
    }

    /** Whether {@code output} has a place for the frame number: a {@code #}. */
    public static boolean isPattern(String output) {
        return output.indexOf('#') >= 0;
    }

    /** The name of frame {@code frame} (from 1) in {@code pattern}. */
    public static String name(String pattern, int frame) {
        if (frame < 0) {
            throw new IllegalArgumentException("frame " + frame);
        }
        Matcher m = RUN.matcher(pattern);
        StringBuilder out = new StringBuilder();
        while (m.find()) {
            String digits = Integer.toString(frame);
            String padded = "0".repeat(Math.max(0, m.group().length() - digits.length())) + digits;
            m.appendReplacement(out, padded);
        }
        m.appendTail(out);
        return out.toString();
    }

    /** The file of frame {@code frame} in {@code pattern}. */
    public static Path path(Path pattern, int frame) {
        return Path.of(name(pattern.toString(), frame));
    }

    /**
     * Whether {@code file} holds a whole image of {@code width x height} pixels: it exists and
     * decodes to the end. The frames this program writes appear whole or not at all; this also
     * turns away a file cut short by something else, or left from a render of another size.
     */
    public static boolean isComplete(Path file, int width, int height) {
        if (!Files.isRegularFile(file)) {
            return false;
        }
        try (InputStream in = Files.newInputStream(file)) {
            return isComplete(in, width, height);
        } catch (IOException e) {
            return false;
        }
    }

    /** As {@link #isComplete(Path, int, int)}, on the bytes of a file. */
    public static boolean isComplete(InputStream in, int width, int height) {
        try {
            BufferedImage image = ImageIO.read(in);
            return image != null && image.getWidth() == width && image.getHeight() == height;
        } catch (IOException | RuntimeException e) {
            return false;
        }
    }
}
