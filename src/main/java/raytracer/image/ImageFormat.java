package raytracer.image;

import java.nio.file.Path;
import java.util.Arrays;
import java.util.Locale;
import java.util.Optional;
import java.util.stream.Collectors;

/** The image formats the program writes, chosen by file extension. */
public enum ImageFormat {
    PNG("png", "PNG image"),
    /** Binary PPM (P6), written by the TwelveMonkeys ImageIO plugin. */
    PPM("ppm", "PPM image (binary P6)");

    private final String extension;
    private final String description;

    ImageFormat(String extension, String description) {
        this.extension = extension;
        this.description = description;
    }

    public String extension() {
        return extension;
    }

    public String description() {
        return description;
    }

    /** The ImageIO format name. */
    String imageIoName() {
        return extension;
    }

    /** The format named by the extension of {@code file}, if it is one of ours. */
    public static Optional<ImageFormat> of(Path file) {
        String name = file.getFileName() == null ? "" : file.getFileName().toString();
        int dot = name.lastIndexOf('.');
        if (dot < 0) {
            return Optional.empty();
        }
        String ext = name.substring(dot + 1).toLowerCase(Locale.ROOT);
        return Arrays.stream(values()).filter(f -> f.extension.equals(ext)).findFirst();
    }

    /** "png, ppm": for messages. */
    public static String supported() {
        return Arrays.stream(values()).map(ImageFormat::extension).collect(Collectors.joining(", "));
    }
}
