package raytracer.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.metadata.IIOMetadataNode;
import javax.imageio.stream.ImageInputStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;
import raytracer.lang.FrameScenes;
import raytracer.math.Vec3;
import raytracer.render.Renderer;
import raytracer.render.TestScenes;
import raytracer.scene.Animation;
import raytracer.scene.Camera;
import raytracer.scene.Frame;
import raytracer.scene.Scene;

/**
 * Animations on the command line: numbered frames, resuming, the animated GIF, and the refusals.
 * The animations here are built in code (the camera moves from frame to frame); a scene file that
 * moves with the language's {@code clock} is in LanguageCommandTest.
 */
class AnimationCommandTest {

    @TempDir
    Path dir;

    /** Six frames of {@link TestScenes#mirrors} with the camera sliding to the right. */
    static final FrameScenes SLIDING = frame -> {
        Scene s = TestScenes.mirrors(48, 36, 2, 1);
        Camera c = new Camera(new Vec3(frame.clock() * 2, 0, 2), new Vec3(0, 0, -3), Vec3.Y, 60);
        return new Scene(s.settings().withAnimation(new Animation(6, 10)), c, s.ambient(), s.background(), s.lights(),
                s.objects());
    };

    private static RenderOptions options(String... args) {
        RenderOptions o = new RenderOptions();
        new CommandLine(o).parseArgs(args);
        return o;
    }

    private record Run(int code, String err) {
    }

    private static Run frames(String... args) throws RenderPlan.PlanException {
        RenderOptions o = options(args);
        StringWriter err = new StringWriter();
        int code = RenderCommand.renderFrames(RenderPlan.make(SLIDING, "sliding", o), 2, o.resume, false,
                new PrintWriter(err, true));
        return new Run(code, err.toString());
    }

    private static int[] pixels(BufferedImage image) {
        return image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
    }

    private static int[] expected(int frame) throws Exception {
        BufferedImage image = raytracer.image.ImageFiles.toImage(
                Renderer.render(SLIDING.scene(new Frame(frame, 6)), 1).framebuffer());
        return pixels(image);
    }

    @Test
    void numberedFramesAreWrittenEachUnderItsNumber() throws Exception {
        Run r = frames("x", "-o", dir.resolve("out-###.png").toString(), "--frames", "2-4");
        assertEquals(0, r.code(), r.err());
        assertFalse(Files.exists(dir.resolve("out-001.png")));
        assertFalse(Files.exists(dir.resolve("out-005.png")));
        for (int k = 2; k <= 4; k++) {
            Path f = dir.resolve(String.format("out-%03d.png", k));
            assertArrayEquals(expected(k), pixels(ImageIO.read(f.toFile())), f.toString());
        }
        assertFalse(Arrays.equals(pixels(ImageIO.read(dir.resolve("out-002.png").toFile())),
                pixels(ImageIO.read(dir.resolve("out-004.png").toFile()))), "the frames differ");
        assertTrue(r.err().contains("frames per minute"), r.err());
        try (var files = Files.list(dir)) {
            assertEquals(3, files.count(), "no temporary file is left");
        }
    }

    @Test
    void resumeSkipsTheFramesWrittenCompletelyAndRedoesTheOthers() throws Exception {
        String pattern = dir.resolve("f-#.png").toString();
        assertEquals(0, frames("x", "-o", pattern).code());
        Files.delete(dir.resolve("f-3.png"));
        byte[] five = Files.readAllBytes(dir.resolve("f-5.png"));
        Files.write(dir.resolve("f-5.png"), Arrays.copyOf(five, five.length - 40)); // cut short
        Files.write(dir.resolve("f-6.png"), new byte[0]);
        Files.setLastModifiedTime(dir.resolve("f-1.png"), java.nio.file.attribute.FileTime.fromMillis(1000));
        Run r = frames("x", "-o", pattern, "--resume");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.err().contains("3 of 6 frames already written"), r.err());
        assertEquals(3, r.err().lines().filter(l -> l.startsWith("frame ")).count(), r.err());
        assertEquals(1000, Files.getLastModifiedTime(dir.resolve("f-1.png")).toMillis(), "frame 1 was not rewritten");
        for (int k = 1; k <= 6; k++) {
            assertArrayEquals(expected(k), pixels(ImageIO.read(dir.resolve("f-" + k + ".png").toFile())));
        }
    }

    @Test
    void aGifHoldsEveryFrameWithTheDelayOfTheFrameRateAndLoops() throws Exception {
        Path gif = dir.resolve("anim.gif");
        Run r = frames("x", "-o", gif.toString());
        assertEquals(0, r.code(), r.err());
        ImageReader reader = ImageIO.getImageReadersByFormatName("gif").next();
        try (ImageInputStream in = ImageIO.createImageInputStream(gif.toFile())) {
            reader.setInput(in);
            assertEquals(6, reader.getNumImages(true));
            for (int i = 0; i < 6; i++) {
                assertEquals(48, reader.getWidth(i));
                assertEquals(36, reader.getHeight(i));
                IIOMetadataNode root = (IIOMetadataNode) reader.getImageMetadata(i).getAsTree("javax_imageio_gif_image_1.0");
                IIOMetadataNode control = (IIOMetadataNode) root.getElementsByTagName("GraphicControlExtension").item(0);
                assertEquals("10", control.getAttribute("delayTime")); // 10 fps: 10 hundredths of a second
            }
            IIOMetadataNode first = (IIOMetadataNode) reader.getImageMetadata(0).getAsTree("javax_imageio_gif_image_1.0");
            IIOMetadataNode app = (IIOMetadataNode) first.getElementsByTagName("ApplicationExtension").item(0);
            assertEquals("NETSCAPE", app.getAttribute("applicationID"));
            assertArrayEquals(new byte[] {1, 0, 0}, (byte[]) app.getUserObject()); // loop forever
        } finally {
            reader.dispose();
        }
    }

    @Test
    void anAnimationWithoutAPlaceForTheFrameNumberIsRefusedWithTheReason() {
        RenderPlan.PlanException e = assertThrows(RenderPlan.PlanException.class,
                () -> RenderPlan.make(SLIDING, "sliding", options("x", "-o", dir.resolve("one.png").toString())));
        assertEquals(2, e.exitCode());
        assertTrue(e.getMessage().contains("is an animation of 6 frames"), e.getMessage());
        assertTrue(e.getMessage().contains("# signs"), e.getMessage());
    }

    @Test
    void badFrameRangesAndAResumedGifAreRefused() {
        String out = dir.resolve("f-##.png").toString();
        for (String range : new String[] {"0-3", "4-2", "a-b", "1-7", "-3"}) {
            RenderPlan.PlanException e = assertThrows(RenderPlan.PlanException.class,
                    () -> RenderPlan.make(SLIDING, "sliding", options("x", "-o", out, "--frames", range)), range);
            assertTrue(e.getMessage().startsWith("error: --frames " + range), e.getMessage());
        }
        RenderPlan.PlanException gif = assertThrows(RenderPlan.PlanException.class, () -> RenderPlan.make(SLIDING,
                "sliding", options("x", "-o", dir.resolve("a.gif").toString(), "--resume")));
        assertTrue(gif.getMessage().contains("--resume"), gif.getMessage());
    }

    @Test
    void anAnimatedSceneFileRendersToNumberedFramesAndNotToOneImage() throws Exception {
        Path file = dir.resolve("anim.scene");
        Files.writeString(file, "animation { frames 4 }\nimage { width 32  height 24 }\n"
                + "light directional { direction <1, 1, 1>  intensity 1 }\nsphere { center <0, 0, -3>  radius 1 }\n");
        StringWriter out = new StringWriter(), err = new StringWriter();
        int code = Main.run(new String[] {"render", file.toString(), "-o", dir.resolve("one.png").toString()},
                new PrintWriter(out, true), new PrintWriter(err, true));
        assertEquals(2, code);
        assertTrue(err.toString().contains("is an animation of 4 frames"), err.toString());
        assertFalse(Files.exists(dir.resolve("one.png")));
        code = Main.run(new String[] {"render", file.toString(), "-o", dir.resolve("a-#.png").toString(), "--frames", "2-3",
                "--threads", "1"}, new PrintWriter(out, true), new PrintWriter(err, true));
        assertEquals(0, code, err.toString());
        assertFalse(Files.exists(dir.resolve("a-1.png")));
        assertTrue(Files.exists(dir.resolve("a-2.png")) && Files.exists(dir.resolve("a-3.png")));
        assertFalse(Files.exists(dir.resolve("a-4.png")));
    }

    @Test
    void aStillHasNoFramesToChooseFrom() {
        StringWriter out = new StringWriter(), err = new StringWriter();
        int code = Main.run(new String[] {"render", "scenes/sphere.scene", "-o", dir.resolve("s-##.png").toString(),
                "--frames", "1-2"}, new PrintWriter(out, true), new PrintWriter(err, true));
        assertEquals(2, code);
        assertTrue(err.toString().contains("scenes/sphere.scene is a still"), err.toString());
        assertFalse(Files.exists(dir.resolve("s-01.png")));
    }

    @Test
    void aStillToANumberedNameIsFrameOne() {
        StringWriter out = new StringWriter(), err = new StringWriter();
        int code = Main.run(new String[] {"render", "scenes/sphere.scene", "-o", dir.resolve("s-##.png").toString(),
                "--width", "40", "--height", "30"}, new PrintWriter(out, true), new PrintWriter(err, true));
        assertEquals(0, code, err.toString());
        assertTrue(Files.exists(dir.resolve("s-01.png")));
    }
}
