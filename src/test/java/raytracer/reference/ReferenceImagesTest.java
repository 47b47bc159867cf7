package raytracer.reference;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import raytracer.lang.SceneParser;
import raytracer.render.Framebuffer;
import raytracer.render.Renderer;
import raytracer.scene.Scene;

/**
 * Every scene of {@code scenes/} and {@code scenes/hard/}, small, against the image the
 * independent {@link ReferenceTracer} says it should give: the report of docs/test-scenes.md in
 * miniature (TestScenesReport writes it at full size).
 */
class ReferenceImagesTest {

    static List<Path> scenes() throws Exception {
        List<Path> out = new java.util.ArrayList<>();
        for (Path dir : List.of(Path.of("scenes"), Path.of("scenes", "hard"))) {
            if (Files.isDirectory(dir)) {
                try (Stream<Path> s = Files.list(dir)) {
                    s.filter(p -> p.toString().endsWith(".scene")).sorted().forEach(out::add);
                }
            }
        }
        return out;
    }

    /** The scene at most {@code maxWidth} wide (keeping its shape), one sample per pixel. */
    static Scene sized(Path file, int maxWidth) throws Exception {
        Scene s = SceneParser.parse(file);
        int w = s.settings().width(), h = s.settings().height();
        int nw = Math.min(w, maxWidth), nh = Math.max(1, (int) Math.round((double) h * nw / w));
        return s.withSettings(s.settings().withSize(nw, nh).withSampling(1, 0, s.settings().maxSamples()));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("scenes")
    void theProgramGivesTheImageTheReferenceTracerSaysItShould(Path file) throws Exception {
        assumeTrue(Files.isRegularFile(file));
        Scene s = sized(file, 64);
        Framebuffer actual = Renderer.render(s, 2).framebuffer();
        ReferenceTracer reference;
        try {
            reference = new ReferenceTracer(s);
        } catch (IllegalArgumentException unknown) {
            // Shapes it does not trace (boxes, cylinders, CSG, instances...) are checked by SceneImagesTest.
            org.junit.jupiter.api.Assumptions.abort(file + ": the reference tracer does not trace " + unknown.getMessage());
            return;
        }
        double[] expected = reference.render(s.settings().width(), s.settings().height());
        Comparison c = Comparison.of(expected, actual);
        System.out.printf("%s: %d of %d pixels differ, %d by more than one step, at most %d%n", file, c.differ(),
                c.pixels(), c.beyondOne(), c.max());
        // Where two surfaces are given by different numbers of one plane, which of them a pixel shows
        // is decided by the rounding of each method's t (hard case 9): there the two tracers differ.
        double allowed = file.getFileName().toString().equals("coplanar.scene") ? 0.05 : 0.02;
        assertThat(c.differShare()).as(file + ": pixels that differ").isLessThan(allowed);
    }
}
