package raytracer.reference;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import javax.imageio.ImageIO;
import raytracer.lang.SceneParser;
import raytracer.render.Framebuffer;
import raytracer.render.Renderer;
import raytracer.scene.Scene;

/**
 * Writes the images of docs/test-scenes.md: for every scene of {@code scenes/} (at 320 x 240) and
 * {@code scenes/hard/} (at its own size), one sample per pixel, the image the program gives
 * ({@code NAME.png}), the image the {@link ReferenceTracer} says it should give
 * ({@code NAME-expected.png}) and, where they differ, the pixels that differ
 * ({@code NAME-difference.png}: yellow one 8-bit step, red more), into {@code docs/images/scenes/};
 * and the table of differences into {@code target/test-scenes-report.md}. Run from the repository
 * root: {@code mvn -B -q test-compile dependency:build-classpath -Dmdep.outputFile=target/cp.txt},
 * then {@code java -cp target/classes:target/test-classes:$(cat target/cp.txt) raytracer.reference.TestScenesReport},
 * with an argument to render only the scenes whose path contains it ({@code ... TestScenesReport csg}).
 */
final class TestScenesReport {

    private static final Path OUT = Path.of("docs", "images", "scenes");

    private TestScenesReport() {
    }

    public static void main(String[] args) throws Exception {
        Files.createDirectories(OUT);
        StringBuilder table = new StringBuilder("| scene | size | pixels that differ | by more than one step | largest difference |\n"
                + "|---|---|---:|---:|---:|\n");
        for (Path file : ReferenceImagesTest.scenes()) {
            if (args.length > 0 && !file.toString().contains(args[0])) {
                continue;
            }
            boolean hard = file.getParent().getFileName().toString().equals("hard");
            Scene s = SceneParser.parse(file);
            if (!hard) {
                s = s.withSettings(s.settings().withSize(320, 240));
            }
            s = s.withSettings(s.settings().withSampling(1, 0, s.settings().maxSamples()));
            int w = s.settings().width(), h = s.settings().height();
            String name = (hard ? "hard-" : "") + file.getFileName().toString().replace(".scene", "");
            ReferenceTracer reference = new ReferenceTracer(s);
            Framebuffer actual = Renderer.render(s, Renderer.defaultThreads()).framebuffer();
            long t0 = System.nanoTime();
            double[] expected = reference.render(w, h);
            long t1 = System.nanoTime();
            Comparison c = Comparison.of(expected, actual);
            ImageIO.write(Comparison.image(expected, w, h), "png", OUT.resolve(name + "-expected.png").toFile());
            raytracer.image.ImageFiles.write(actual, OUT.resolve(name + ".png"));
            Path diff = OUT.resolve(name + "-difference.png");
            if (c.differ() > 0) {
                ImageIO.write(c.differenceImage(actual), "png", diff.toFile());
            } else {
                Files.deleteIfExists(diff);
            }
            table.append(String.format(Locale.ROOT, "| `%s` | %d x %d | %d (%.2f%%) | %d | %d |%n", file, w, h,
                    c.differ(), 100.0 * c.differShare(), c.beyondOne(), c.max()));
            System.out.printf(Locale.ROOT, "%s: %d of %d pixels differ, %d by more than one step, at most %d"
                    + " (reference %.1f s)%n", file, c.differ(), c.pixels(), c.beyondOne(), c.max(), (t1 - t0) / 1e9);
        }
        Files.createDirectories(Path.of("target"));
        Files.writeString(Path.of("target", "test-scenes-report.md"), table);
        System.out.print(table);
    }
}
