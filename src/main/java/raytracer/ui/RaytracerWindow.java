package raytracer.ui;

import java.nio.file.Path;

/** The desktop window (being written). */
public final class RaytracerWindow {
    private RaytracerWindow() {
    }

    public static void open(Path scene) {
        throw new UnsupportedOperationException("the window is not written yet");
    }
}
