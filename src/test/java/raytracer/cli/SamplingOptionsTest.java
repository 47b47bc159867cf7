package raytracer.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import raytracer.image.ImageFiles;
import raytracer.lang.SceneParser;
import raytracer.render.Renderer;
import raytracer.scene.Cutoff;
import raytracer.scene.Scene;

/** The render command's sampling and cutoff options, and the accuracy command. */
class SamplingOptionsTest {

    @TempDir
    Path dir;

    record Run(int code, String out, String err) {
    }

    private static Run run(String... args) {
        StringWriter out = new StringWriter(), err = new StringWriter();
        int code = Main.run(args, new PrintWriter(out, true), new PrintWriter(err, true));
        return new Run(code, out.toString(), err.toString());
    }

    @Test
    void adaptiveAndCutoffOptionsGiveTheImageOfTheSameSettings() throws Exception {
        Path out = dir.resolve("a.png");
        Run r = run("render", "scenes/mirrors.scene", "-o", out.toString(), "--width", "48", "--height", "36",
                "--adaptive", "0.05", "--max-samples", "3", "--cutoff", "off");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.err().contains("adaptive threshold 0.05, up to 9 samples"), r.err());
        assertTrue(r.err().contains("cutoff   off"), r.err());
        Scene parsed = SceneParser.parse(Path.of("scenes/mirrors.scene"));
        Scene expected = parsed.withSettings(parsed.settings().withSize(48, 36).withSampling(1, 0.05, 3)
                .withCutoff(Cutoff.OFF));
        Path same = dir.resolve("b.png");
        ImageFiles.write(Renderer.render(expected, 2).framebuffer(), same);
        BufferedImage a = ImageIO.read(out.toFile()), b = ImageIO.read(same.toFile());
        for (int y = 0; y < 36; y++) {
            for (int x = 0; x < 48; x++) {
                assertEquals(b.getRGB(x, y), a.getRGB(x, y), "pixel " + x + "," + y);
            }
        }
    }

    @Test
    void badSamplingOptionsAreUsageErrors() {
        Path out = dir.resolve("x.png");
        Run r = run("render", "scenes/sphere.scene", "-o", out.toString(), "--cutoff", "sometimes");
        assertEquals(2, r.code());
        assertTrue(r.err().contains("cutoff must be 'auto', 'off' or a weight"), r.err());
        r = run("render", "scenes/sphere.scene", "-o", out.toString(), "--samples", "6", "--adaptive", "0.1");
        assertEquals(2, r.code());
        assertTrue(r.err().contains("max_samples (4) must be at least samples (6)"), r.err());
        assertEquals(2, run("render", "scenes/sphere.scene", "-o", out.toString(), "--adaptive", "2").code());
        assertTrue(Files.notExists(out));
    }

    @Test
    void helpDocumentsTheQualityOptions() {
        Run r = run("render", "--help");
        for (String option : new String[] {"--adaptive", "--max-samples", "--cutoff"}) {
            assertTrue(r.out().contains(option), "help lacks " + option);
        }
        Run a = run("accuracy", "--help");
        assertEquals(0, a.code());
        for (String option : new String[] {"--out", "--width", "--height", "--scenes", "--runs"}) {
            assertTrue(a.out().contains(option), "accuracy help lacks " + option);
        }
    }

    @Test
    void accuracyWritesTheReportTheTableAndThePlots() throws Exception {
        Run r = run("accuracy", "--out", dir.toString(), "--width", "24", "--height", "18", "--scenes", "edges",
                "--runs", "1", "--seconds-per-setting", "0", "--quiet");
        assertEquals(0, r.code(), r.err());
        String md = Files.readString(dir.resolve("speed-vs-error.md"));
        for (String part : new String[] {"## Targets", "## Recommended default", "### edges", "| 4x4 |",
                "| adaptive 0.05 max 4x4 |", "| depth 1 cutoff auto |", "Pareto front", "24 x 18 pixels",
                "images/speed-vs-error-edges-plot.png"}) {
            assertTrue(md.contains(part), "report lacks " + part);
        }
        List<String> csv = Files.readAllLines(dir.resolve("speed-vs-error.csv"));
        assertTrue(csv.get(0).startsWith("scene,family,setting,depth,seconds"), csv.get(0));
        assertTrue(csv.stream().anyMatch(l -> l.startsWith("edges,uniform,1x1,5,")), "no 1x1 row");
        // The reference itself is not a row, and a 16x16 setting would have no error: 1x1 must have some.
        String oneByOne = csv.stream().filter(l -> l.startsWith("edges,uniform,1x1,")).findFirst().orElseThrow();
        assertTrue(Double.parseDouble(oneByOne.split(",")[8]) > 0, oneByOne);
        BufferedImage plot = ImageIO.read(dir.resolve("images/speed-vs-error-edges-plot.png").toFile());
        assertEquals(900, plot.getWidth());
        assertEquals(600, plot.getHeight());
        BufferedImage reference = ImageIO.read(dir.resolve("images/speed-vs-error-edges-reference.png").toFile());
        assertEquals(48, reference.getWidth()); // shown at twice its size
        assertTrue(Files.exists(dir.resolve("images/speed-vs-error-edges-samples.png")));
    }

    @Test
    void accuracyRefusesAnUnknownScene() {
        Run r = run("accuracy", "--out", dir.toString(), "--scenes", "nope");
        assertEquals(2, r.code());
        assertTrue(r.err().contains("unknown scene"), r.err());
    }
}
