package raytracer.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import raytracer.image.ImageFiles;
import raytracer.lang.SceneParser;
import raytracer.render.Renderer;
import raytracer.scene.Scene;

/** The program run end to end, as a user runs it, on the scenes of the repository. */
class CommandLineTest {

    @TempDir
    Path dir;

    record Run(int code, String out, String err) {
    }

    private static Run run(String... args) {
        StringWriter out = new StringWriter(), err = new StringWriter();
        int code = Main.run(args, new PrintWriter(out, true), new PrintWriter(err, true));
        return new Run(code, out.toString(), err.toString());
    }

    static Stream<Path> scenes() throws IOException {
        try (Stream<Path> s = Files.walk(Path.of("scenes"))) {
            // scenes/hard/invalid holds files that must fail to parse (hard case 11).
            return s.filter(p -> p.toString().endsWith(".scene") && !p.getParent().endsWith("invalid"))
                    .sorted().toList().stream();
        }
    }

    @Test
    void renderWritesTheImageTheRendererComputesAndReportsItsFigures() throws Exception {
        Path out = dir.resolve("sphere.png");
        Run r = run("render", "scenes/sphere.scene", "-o", out.toString(), "--width", "64", "--height", "48",
                "--threads", "2");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.err().contains("64 x 48"), r.err());
        for (String word : new String[] {"parse", "prepare", "render", "rays", "per second"}) {
            assertTrue(r.err().contains(word), "missing '" + word + "' in: " + r.err());
        }
        Scene scene = SceneParser.parse(Path.of("scenes/sphere.scene"));
        Scene small = scene.withSettings(scene.settings().withSize(64, 48));
        BufferedImage expected = ImageFiles.toImage(Renderer.render(small, 1).framebuffer());
        BufferedImage got = ImageIO.read(out.toFile());
        for (int y = 0; y < 48; y++) {
            for (int x = 0; x < 64; x++) {
                assertEquals(expected.getRGB(x, y), got.getRGB(x, y), "pixel " + x + "," + y);
            }
        }
    }

    @Test
    void ppmOutputAndDepthOption() throws IOException {
        Path out = dir.resolve("m.ppm");
        Run r = run("render", "scenes/mirrors.scene", "-o", out.toString(), "--width", "40", "--height", "30",
                "--depth", "0");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.err().contains("depth 0"), r.err());
        assertEquals('6', Files.readAllBytes(out)[1]);
    }

    @Test
    void aSceneErrorExitsWith2AndListsEveryErrorWithItsPosition() throws IOException {
        Path bad = dir.resolve("bad.scene");
        Files.writeString(bad, "sphere { center <0, 0, 0>  radius -1 }\nsphear { }\n");
        Path out = dir.resolve("never.png");
        Run r = run("render", bad.toString(), "-o", out.toString());
        assertEquals(2, r.code());
        assertTrue(r.err().contains(bad + ":1:"), r.err());
        assertTrue(r.err().contains(bad + ":2:1:"), r.err());
        assertTrue(r.err().contains("^"), r.err());
        assertTrue(!r.err().contains("Exception") && !r.err().contains("\tat "), "no stack trace: " + r.err());
        assertTrue(Files.notExists(out));
    }

    /** Ten lossless glass slabs at depth 20: the default cutoff cannot settle them, and says so; without cutoff it is silent. */
    @Test
    void pixelsTheCutoffCannotSettleAreNamed() throws IOException {
        StringBuilder slabs = new StringBuilder("image { width 4  height 4 }\nrender { depth 20 }\n"
                + "camera { position <0.5, 0.5, 3>  look_at <0, 0, -8>  fov 20 }\n"
                + "light directional { direction <1, 1, 2>  intensity 0.8 }\n"
                + "material glass { kd 0  ks 0.1  n 200  kt 0.9  ior 1.5 }\n");
        for (int k = 0; k < 10; k++) {
            double front = -1 - 0.5 * k;
            slabs.append("plane { point <0, 0, ").append(front).append(">  normal <0, 0, 1>  material glass }\n");
            slabs.append("plane { point <0, 0, ").append(front - 0.25).append(">  normal <0, 0, -1>  material glass }\n");
        }
        Path scene = dir.resolve("slabs.scene");
        Files.writeString(scene, slabs);
        Run r = run("render", scene.toString(), "-o", dir.resolve("slabs.png").toString(), "--quiet");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.err().contains("note     16 pixels may differ from the model"), r.err());
        assertTrue(r.err().contains("--cutoff off renders the model exactly"), r.err());
        Run strict = run("render", scene.toString(), "-o", dir.resolve("strict.png").toString(), "--width", "1",
                "--height", "1", "--cutoff", "off");
        assertEquals(0, strict.code(), strict.err());
        assertTrue(!strict.err().contains("may differ"), strict.err());
    }

    @Test
    void aMissingSceneFileIsASceneError() {
        Run r = run("render", dir.resolve("nope.scene").toString(), "-o", dir.resolve("x.png").toString());
        assertEquals(2, r.code());
        assertTrue(r.err().contains("nope.scene:1:1:"), r.err());
    }

    @Test
    void anUnknownOutputFormatIsRefusedBeforeRendering() {
        // (A .gif is an output since animations: one looping GIF.)
        Run r = run("render", "scenes/sphere.scene", "-o", dir.resolve("x.xyz").toString());
        assertEquals(2, r.code());
        assertTrue(r.err().contains("png, ppm"), r.err());
        assertTrue(Files.notExists(dir.resolve("x.xyz")));
    }

    @Test
    void helpDocumentsEveryOption() {
        Run r = run("render", "--help");
        assertEquals(0, r.code());
        for (String option : new String[] {"--output", "--width", "--height", "--depth", "--threads", "--samples"}) {
            assertTrue(r.out().contains(option), "help lacks " + option);
        }
    }

    @Test
    void theProgramsHelpListsEverySubcommandAndEachSubcommandIsReachable() {
        Run r = run("--help");
        assertEquals(0, r.code(), r.err());
        for (String command : new String[] {"render", "bench", "accuracy"}) {
            assertTrue(r.out().contains("  " + command + " "), "help lacks " + command + ": " + r.out());
            Run sub = run(command, "--help");
            assertEquals(0, sub.code(), sub.err());
            assertTrue(sub.out().startsWith("Usage: raytracer " + command + " "), sub.out());
        }
        // A misspelt subcommand gets the right one suggested.
        Run typo = run("rendr", "scenes/sphere.scene", "-o", "x.png");
        assertEquals(2, typo.code());
        assertTrue(typo.err().contains("Did you mean") && typo.err().contains("raytracer render"), "[" + typo.err() + "][" + typo.out() + "]");
        // An error in a subcommand's options names the subcommand by its full name.
        Run bad = run("bench", "--runs", "x");
        assertEquals(2, bad.code());
        assertTrue(bad.err().contains("raytracer bench"), bad.err());
    }

    @Test
    void badUsageExitsWith2() {
        assertEquals(2, run("render", "scenes/sphere.scene").code()); // no -o
        assertEquals(2, run("render", "scenes/sphere.scene", "-o", "x.png", "--width", "0").code());
        Run r = run("render", "scenes/sphere.scene", "-o", "x.png", "--threads", "0");
        assertEquals(2, r.code());
        assertTrue(r.err().contains("--threads must be at least 1, got 0"), r.err());
    }

    @ParameterizedTest
    @MethodSource("scenes")
    void everySceneParsesAndRendersWithoutError(Path scene) throws Exception {
        Scene s = SceneParser.parse(scene);
        Scene small = s.withSettings(s.settings().withSize(48, 36));
        var result = Renderer.render(small, 2);
        assertTrue(result.stats().completed());
        assertEquals(0, result.framebuffer().nonFiniteCount());
    }
}
