package raytracer.cluster;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import raytracer.render.Framebuffer;
import raytracer.render.Renderer;
import raytracer.scene.Scene;

/** Comparisons of written frames with the desktop renderer's, for the tests. */
final class Frames {

    private Frames() {
    }

    static int[] pixels(BufferedImage image) {
        return image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
    }

    /** The 8-bit pixels of {@code scene} rendered on this machine, on one thread. */
    static int[] local(Scene scene) {
        Framebuffer fb = Renderer.render(scene, 1).framebuffer();
        int[] rgb = fb.toRgb8();
        for (int i = 0; i < rgb.length; i++) {
            rgb[i] |= 0xFF000000; // as BufferedImage.getRGB reports an opaque pixel
        }
        return rgb;
    }

    /** Asserts that {@code file} holds exactly the local render of {@code scene}. */
    static void assertSameAsLocal(Scene scene, Path file) throws IOException {
        BufferedImage got = ImageIO.read(file.toFile());
        assertNotNull(got, file + " is no image");
        assertEquals(scene.settings().width(), got.getWidth(), file.toString());
        assertEquals(scene.settings().height(), got.getHeight(), file.toString());
        assertArrayEquals(local(scene), pixels(got), file + " differs from the local render");
    }
}
