package raytracer.input;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

/** Named pipes for the tests of reading what is not a regular file. */
public final class Fifos {

    private Fifos() {
    }

    /** Makes a named pipe at {@code p} with {@code mkfifo}; false where that cannot be done (the test then skips). */
    public static boolean make(Path p) {
        try {
            Process mk = new ProcessBuilder("mkfifo", p.toString()).redirectErrorStream(true).start();
            return mk.waitFor() == 0 && Files.exists(p);
        } catch (IOException e) {
            return false;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return false;
        }
    }
}
