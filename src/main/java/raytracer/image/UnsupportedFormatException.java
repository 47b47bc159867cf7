package raytracer.image;

import java.io.IOException;
import java.nio.file.Path;

/** An output file whose extension names no format the program writes. */
public final class UnsupportedFormatException extends IOException {
    public UnsupportedFormatException(Path file) {
        super("cannot tell the image format of '" + file + "': use one of the extensions "
                + ImageFormat.supported());
    }
}
