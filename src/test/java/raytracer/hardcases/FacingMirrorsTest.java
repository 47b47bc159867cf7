package raytracer.hardcases;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import raytracer.geometry.Ray;
import raytracer.lang.SceneParser;
import raytracer.render.Framebuffer;
import raytracer.render.PreparedScene;
import raytracer.render.PrimaryRays;
import raytracer.render.RenderJob;
import raytracer.render.Renderer;
import raytracer.render.Tracer;
import raytracer.scene.Cutoff;
import raytracer.scene.Scene;

/**
 * Hard case 10: two parallel mirrors facing each other. Every ray bounces from one to the other
 * until the bound stops it, at every depth the language accepts (0 to 1000): the number of rays
 * is exactly one per pixel and bounce, each pixel has the value of the geometric series the
 * model gives, and tracing needs no stack.
 */
class FacingMirrorsTest {

    static Scene scene(int depth) throws Exception {
        Scene s = SceneParser.parse(Path.of("scenes/hard/facing-mirrors.scene"));
        return s.withSettings(s.settings().withDepth(depth));
    }

    /**
     * Each bounce adds {@code kd Ia C} weighted by {@code (ks C)^i}: with q = ks C, the pixel is
     * {@code kd Ia C (1 - q^(depth+1)) / (1 - q)} per channel.
     */
    static double series(double c, int depth) {
        double q = 0.9 * c;
        return 0.1 * c * (1 - Math.pow(q, depth + 1)) / (1 - q);
    }

    @ParameterizedTest(name = "depth {0}")
    @ValueSource(ints = {0, 1, 5, 100, 1000})
    void theBoundHoldsAndEveryPixelIsTheSeries(int depth) throws Exception {
        Scene scene = scene(depth);
        RenderJob.Result result = Renderer.render(scene, 2);
        assertEquals(0, result.framebuffer().nonFiniteCount());
        int pixels = scene.settings().width() * scene.settings().height();
        // No light, so no shadow ray: one ray per pixel and bounce, exactly.
        assertEquals((long) pixels * (depth + 1), result.stats().rays());
        Image img = Image.of(result.framebuffer());
        double[] colour = {1, 0.9, 0.8};
        for (int i = 0; i < pixels; i++) {
            for (int c = 0; c < 3; c++) {
                assertEquals(series(colour[c], depth), img.value(i, c), 1e-13, "pixel " + i);
            }
        }
    }

    /**
     * With the default automatic contribution cutoff, paths stop once what they could still add
     * is below half an 8-bit step: fewer rays, and every 8-bit value within one step of the series.
     */
    @Test
    void theAutomaticCutoffStopsEarlierWithinAStep() throws Exception {
        Scene scene = scene(1000).withSettings(scene(1000).settings().withCutoff(Cutoff.AUTO));
        RenderJob.Result result = Renderer.render(scene, 2);
        int pixels = scene.settings().width() * scene.settings().height();
        assertTrue(result.stats().rays() < (long) pixels * 1001, "rays " + result.stats().rays());
        Image img = Image.of(result.framebuffer());
        double[] colour = {1, 0.9, 0.8};
        for (int i = 0; i < pixels; i++) {
            for (int c = 0; c < 3; c++) {
                int expected = Framebuffer.toByte(series(colour[c], 1000));
                assertTrue(Math.abs(img.byteOf(i, c) - expected) <= 1, "pixel " + i);
            }
        }
    }

    /**
     * The tracer is a loop: it runs at depth 1000 in a thread with the smallest stack the JVM
     * gives. A textbook recursive tracer overflows that stack.
     */
    @Test
    void tracingNeedsNoStack() throws Exception {
        Scene scene = scene(1000);
        Ray ray = new PrimaryRays(scene.camera(), scene.settings().width(), scene.settings().height()).through(10.5, 7.5);
        double[] ours = new double[3], textbook = new double[3];
        assertNull(runWithSmallStack(() -> new Tracer(new PreparedScene(scene)).trace(ray, ours)));
        assertEquals(series(0.9, 1000), ours[1], 1e-13);
        assertInstanceOf(StackOverflowError.class,
                runWithSmallStack(() -> new TextbookTracer(Textbook.of(scene)).trace(ray, 1000, textbook)));
    }

    static Throwable runWithSmallStack(Runnable r) throws InterruptedException {
        AtomicReference<Throwable> failure = new AtomicReference<>();
        Thread t = new Thread(null, () -> {
            try {
                r.run();
            } catch (Throwable e) {
                failure.set(e);
            }
        }, "small-stack", 64 * 1024);
        t.start();
        t.join();
        return failure.get();
    }
}
