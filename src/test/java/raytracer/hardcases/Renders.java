package raytracer.hardcases;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import raytracer.render.RenderJob;
import raytracer.render.Renderer;
import raytracer.scene.Scene;

/** Renders for the hard cases, each checked for NaN and infinite values before quantisation. */
final class Renders {

    private Renders() {
    }

    /** The project's render of {@code scene} on two threads; fails if any value is not finite. */
    static Image project(Scene scene) {
        RenderJob.Result result = Renderer.render(scene, 2);
        assertTrue(result.stats().completed(), "render did not complete");
        assertEquals(0, result.framebuffer().nonFiniteCount(), "NaN or infinite values in the render");
        return Image.of(result.framebuffer());
    }

    /** The textbook tracer's render of the textbook version of {@code scene} (not checked). */
    static Image textbook(Scene scene) {
        return TextbookTracer.render(Textbook.of(scene));
    }

    /** The same with no epsilon at all: hits at any t > 0 count. */
    static Image textbookWithoutEpsilon(Scene scene) {
        return TextbookTracer.render(Textbook.of(scene, 0));
    }

    /** The project's renderer with textbook shapes: primary-ray cases (not checked). */
    static Image textbookShapes(Scene scene) {
        RenderJob.Result result = Renderer.render(Textbook.of(scene), 2);
        return Image.of(result.framebuffer());
    }
}
