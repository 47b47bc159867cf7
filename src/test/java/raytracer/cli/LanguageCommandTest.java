package raytracer.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The command line on scenes that are programs: their warnings, and errors with the chain that led to them. */
class LanguageCommandTest {

    @TempDir
    Path dir;

    private record Run(int code, String err) {
    }

    private static Run run(String... args) {
        StringWriter out = new StringWriter(), err = new StringWriter();
        int code = Main.run(args, new PrintWriter(out, true), new PrintWriter(err, true));
        return new Run(code, err.toString());
    }

    @Test
    void aSceneWithWarningsRendersAndPrintsThem() throws Exception {
        Path scene = dir.resolve("warn.scene");
        Files.writeString(scene, "let r = 0.5\nfor i in 1 .. 2 {\n  let r = 0.25\n  sphere { center <i, 0, -3>  radius r }\n}\n");
        Run r = run("render", scene.toString(), "-o", dir.resolve("w.png").toString(), "--width", "16", "--height", "12");
        assertThat(r.code()).isZero();
        assertThat(Files.exists(dir.resolve("w.png"))).isTrue();
        assertThat(r.err()).startsWith(scene + ":3:7: warning: 'r' shadows the 'r' defined at 1:5: here and in what "
                + "follows, 'r' is this one\n      let r = 0.25\n          ^\n");
    }

    @Test
    void anErrorInAnIncludedMacroIsPrintedWithItsChainAndNothingIsWritten() throws Exception {
        Files.writeString(dir.resolve("pillars.scene"), "macro pillar(x, h) {\n"
                + "    sphere { center <x, -1 + h, -4>  radius h - 3.2 }\n}\n");
        Path scene = dir.resolve("scene.scene");
        Files.writeString(scene, "include \"pillars.scene\"\npillar(-2, 3)\n");
        Run r = run("render", scene.toString(), "-o", dir.resolve("p.png").toString());
        assertThat(r.code()).isEqualTo(Main.SCENE_ERROR);
        assertThat(Files.exists(dir.resolve("p.png"))).isFalse();
        assertThat(r.err()).isEqualTo(dir.resolve("pillars.scene") + ":2:45: radius must be positive, found -0.20000000000000018\n"
                + "        sphere { center <x, -1 + h, -4>  radius h - 3.2 }\n"
                + "                                                ^^^^^^^\n"
                + "  in macro 'pillar' called from " + scene + ":2:1 (x = -2, h = 3)\n"
                + "  in file included from " + scene + ":1:1\n"
                + "1 error in " + scene + "\n");
    }

    @Test
    void anOutputThatIsAnIncludedFileIsRefused() throws Exception {
        Path materials = Files.writeString(dir.resolve("materials.scene"), "material chrome { ks 0.8 }\n");
        Path scene = Files.writeString(dir.resolve("scene.scene"), "include \"materials.scene\"\n"
                + "sphere { center <0, 0, -3>  radius 1  material chrome }\n");
        // an image name that is the included file under another name (a hard link)
        Path output = Files.createLink(dir.resolve("out.png"), materials);
        Run r = run("render", scene.toString(), "-o", output.toString(), "--width", "16", "--height", "12");
        assertThat(r.code()).isEqualTo(Main.SCENE_ERROR);
        assertThat(r.err()).isEqualTo("error: the output " + output + " is a file the scene reads (" + materials
                + "): writing the image would destroy it; choose another output file\n");
        assertThat(Files.readString(materials)).isEqualTo("material chrome { ks 0.8 }\n");
    }

    /** The 8-bit red and green of the pixel at (0, 0) of an image file. */
    private static int[] redGreen(Path image) throws java.io.IOException {
        int rgb = javax.imageio.ImageIO.read(image.toFile()).getRGB(0, 0);
        return new int[] {(rgb >> 16) & 0xff, (rgb >> 8) & 0xff};
    }

    @Test
    void theFramesOfAnAnimatedSceneFileFollowItsClockAndFrameNumber() throws Exception {
        // Nothing but the background: every pixel is rgb(clock, frame / 4, 0). With 3 frames, clock is
        // (frame - 1) / 2: 0, 0.5, 1; so red is round(255 (k - 1) / 2) and green round(255 k / 4).
        Path scene = Files.writeString(dir.resolve("anim.scene"), "animation { frames 3  fps 12 }\n"
                + "image { width 4  height 2 }\nbackground rgb(clock, frame / 4, 0)\n");
        Run r = run("render", scene.toString(), "-o", dir.resolve("f-#.png").toString(), "--quiet");
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(redGreen(dir.resolve("f-1.png"))).containsExactly(0, 64);    // 63.75
        assertThat(redGreen(dir.resolve("f-2.png"))).containsExactly(128, 128); // 127.5, 127.5
        assertThat(redGreen(dir.resolve("f-3.png"))).containsExactly(255, 191); // 255, 191.25
        // --frames renders a frame with the clock of its place in the whole animation
        Run second = run("render", scene.toString(), "-o", dir.resolve("only-#.png").toString(), "--frames", "2",
                "--quiet");
        assertThat(second.code()).as(second.err()).isZero();
        assertThat(redGreen(dir.resolve("only-2.png"))).containsExactly(128, 128);
    }

    @Test
    void aLoopOfTenMillionSpheresStopsAtItsStatementBeforeTheHeapIsFull() throws Exception {
        // In a JVM of 256 MB: three quarters of it at 512 bytes an object hold about 390,000 objects
        // (Runtime.maxMemory() is a little less than -Xmx). The scene stops there with an error, well
        // before the heap is full, instead of running out of memory somewhere in the build.
        Path scene = Files.writeString(dir.resolve("many.scene"),
                "for i in 1 .. 10000000 {\n  sphere { center <i, 0, -3>  radius 0.5 }\n}\n");
        String javaBin = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        Process p = new ProcessBuilder(javaBin, "-Xmx256m", "-cp", System.getProperty("java.class.path"),
                Main.class.getName(), "render", scene.toString(), "-o", dir.resolve("many.png").toString())
                .redirectErrorStream(true).start();
        String output = new String(p.getInputStream().readAllBytes(), java.nio.charset.StandardCharsets.UTF_8);
        assertThat(p.waitFor()).as(output).isEqualTo(Main.SCENE_ERROR);
        assertThat(output).startsWith(scene + ":2:3: the scene makes more than ")
                .contains(" objects (a mesh counts its triangles), more than Java's memory of ")
                .contains(" MB holds with their render: give it more, e.g. java -Xmx8g -jar ...\n")
                .endsWith("1 error in " + scene + "\n")
                .doesNotContain("OutOfMemoryError").doesNotContain("Exception");
        long limit = Long.parseLong(output.substring(output.indexOf("more than ") + 10, output.indexOf(" objects")));
        assertThat(limit).isBetween(300_000L, 393_216L);
        assertThat(Files.exists(dir.resolve("many.png"))).isFalse();
    }
}
