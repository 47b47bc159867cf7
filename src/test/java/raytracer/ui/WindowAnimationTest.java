package raytracer.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.metadata.IIOMetadataNode;
import javax.imageio.stream.ImageInputStream;
import org.assertj.swing.core.MouseButton;
import org.junit.jupiter.api.Test;
import raytracer.image.ImageFormat;
import raytracer.lang.SceneException;
import raytracer.lang.SceneParser;
import raytracer.render.Framebuffer;
import raytracer.render.Region;
import raytracer.render.Renderer;
import raytracer.scene.Frame;
import raytracer.scene.Scene;

/**
 * The frame bar of an animated scene: Render Frame, Render Animation and its cancel, playing,
 * exporting, and the inspector and the region on the frame shown. Until the scene language has
 * names for the frame, the scenes are made to differ per frame here: the window builds each frame
 * through a compiler that writes the frame's sphere position and colour into the text.
 */
class WindowAnimationTest extends WindowTestSupport {

    /** Six frames: the sphere moves from x = -1.5 to 1.5 and its red goes from 0.2 to 1. */
    static final String MOVING = """
            animation { frames 6  fps 12 }
            image  { $SIZE }
            camera { distance 5  fov 60 }
            render { depth 2  samples $S }
            ambient 0.2
            light directional { direction <0, 0, 1>  intensity 1 }
            material m { color rgb($R, 0.5, 0.25)  kd 0.5  ks 0.5  n 10 }
            sphere { center <$X, 0, 0>  radius 1  material m }
            """;
    static final int W = 48, H = 36;

    /** While set, frame 4 is 1600 x 1200 with 4 x 4 samples: seconds to render. */
    final AtomicBoolean heavyFourth = new AtomicBoolean();

    /** The text of frame {@code f}: the test's definition of the animation. */
    String frameText(String source, Frame f) {
        double t = f.clock();
        boolean heavy = heavyFourth.get() && f.number() == 4;
        return source.replace("$SIZE", heavy ? "width 1600  height 1200" : "width " + W + "  height " + H)
                .replace("$S", heavy ? "4" : "1")
                .replace("$X", String.format(Locale.ROOT, "%.4f", -1.5 + 3 * t))
                .replace("$R", String.format(Locale.ROOT, "%.4f", 0.2 + 0.8 * t));
    }

    @Override
    RenderController.SceneCompiler compiler() {
        return (source, name, dir, f) -> RenderController.SceneCompiler.standard(frameText(source, f), name, dir, f);
    }

    /** Frame {@code k} of 6 rendered straight from its text, not through the window. */
    Framebuffer expected(int k) throws SceneException {
        Frame f = new Frame(k, 6);
        Scene s = SceneParser.parse(frameText(MOVING, f), "moving.scene", dir);
        return Renderer.render(s, 1).framebuffer();
    }

    static void assertSamePixels(Framebuffer actual, Framebuffer expected, String what) {
        assertThat(actual.width()).as(what).isEqualTo(expected.width());
        for (int y = 0; y < expected.height(); y++) {
            for (int x = 0; x < expected.width(); x++) {
                for (int c = 0; c < 3; c++) {
                    assertThat(actual.get(x, y, c)).as("%s, pixel %d,%d channel %d", what, x, y, c)
                            .isEqualTo(expected.get(x, y, c));
                }
            }
        }
    }

    static boolean samePixels(Framebuffer a, Framebuffer b) {
        for (int y = 0; y < a.height(); y++) {
            for (int x = 0; x < a.width(); x++) {
                if (a.rgb8(x, y) != b.rgb8(x, y)) {
                    return false;
                }
            }
        }
        return true;
    }

    Set<Integer> kept() {
        return edt(() -> new HashSet<>(frame.frames().asMap().keySet()));
    }

    void awaitRunEnd() {
        await("Render Animation to end", () -> edt(() -> !frame.renderingAnimation() && frame.shown() != null
                && frame.shown().finished() && !frame.controller().busy()), RENDER_TIMEOUT);
    }

    /** Opens the animation (its first frame renders) and renders every other frame. */
    void openAndRenderAll() throws Exception {
        openAndRender(scene("moving.scene", MOVING));
        shortcutShift(KeyEvent.VK_R);
        await("every frame", () -> kept().size() == 6, RENDER_TIMEOUT);
        awaitRunEnd();
    }

    @Test
    void theFrameBarAppearsOnlyForAnAnimation() throws Exception {
        openAndRender(scene("head-on.scene", HEAD_ON));
        assertThat(edt(() -> frame.frameBar().isShowing())).isFalse();
        assertThat(edt(frame.renderAnimationAction::isEnabled)).isFalse();
        assertThat(edt(frame.playAction::isEnabled)).isFalse();
        assertThat(edt(() -> frame.renderAction.getValue(javax.swing.Action.NAME))).isEqualTo("Render");

        Rendering first = openAndRender(scene("moving.scene", MOVING));
        assertThat(edt(() -> frame.frameBar().isShowing())).isTrue();
        assertThat(edt(() -> frame.frameBar().slider().getMinimum())).isEqualTo(1);
        assertThat(edt(() -> frame.frameBar().slider().getMaximum())).isEqualTo(6);
        assertThat(edt(() -> frame.frameBar().slider().getValue())).isEqualTo(1);
        assertThat(edt(frame.renderAnimationAction::isEnabled)).isTrue();
        assertThat(edt(() -> frame.renderAction.getValue(javax.swing.Action.NAME))).isEqualTo("Render Frame");
        // the frame rendered on opening is frame 1 of 6, kept and marked
        assertThat(first.frame).isEqualTo(new Frame(1, 6));
        assertThat(kept()).containsExactly(1);
        assertThat(edt(() -> frame.frameBar().rendered().stream().boxed().toList())).containsExactly(1);
        assertThat(edt(() -> frame.frameBar().info())).isEqualTo("12 fps  ·  1 of 6 rendered");

        // the animation statement typed away: checking the text hides the bar
        run(() -> frame.editor().textArea().setText(MOVING.replace("animation { frames 6  fps 12 }", "")));
        await("the bar to go", () -> !edt(() -> frame.frameBar().isShowing()), RENDER_TIMEOUT);
        assertThat(edt(() -> frame.renderAction.getValue(javax.swing.Action.NAME))).isEqualTo("Render");
        // and back: 8 frames now
        run(() -> frame.editor().textArea().setText(MOVING.replace("frames 6", "frames 8")));
        await("the bar to come back", () -> edt(() -> frame.frameBar().isShowing()), RENDER_TIMEOUT);
        assertThat(edt(() -> frame.frameBar().slider().getMaximum())).isEqualTo(8);
    }

    @Test
    void renderFrameRendersTheFrameOfTheSlider() throws Exception {
        Rendering first = openAndRender(scene("moving.scene", MOVING));
        window.slider("frameSlider").slideTo(4);
        await("frame 4 chosen", () -> edt(frame::currentFrame) == 4, RENDER_TIMEOUT);
        assertThat(edt(() -> frame.frameBar().spinner().getValue())).isEqualTo(4);
        // not rendered yet: the image shown says so
        assertThat(edt(() -> frame.status().message.getText())).isEqualTo("Frame 4 of 6 is not rendered yet");
        shortcut(KeyEvent.VK_R);
        Rendering fourth = awaitRenderAfter(first);
        assertThat(fourth.frame).isEqualTo(new Frame(4, 6));
        assertSamePixels(fourth.framebuffer(), expected(4), "frame 4");
        assertThat(samePixels(expected(4), expected(1))).as("frames 1 and 4 differ").isFalse();
        assertThat(kept()).containsExactlyInAnyOrder(1, 4);
        assertThat(edt(() -> frame.frameBar().rendered().stream().boxed().toList())).containsExactly(1, 4);
        // going back to frame 1 shows the frame kept, without rendering
        run(() -> frame.chooseFrame(1));
        assertThat(edt(frame::shown)).isSameAs(first);
        assertThat(edt(() -> frame.view().image())).isSameAs(first.image);
        assertThat(edt(() -> frame.controller().busy())).isFalse();
    }

    @Test
    void renderAnimationRendersEveryFrameAndEscKeepsTheFramesDone() throws Exception {
        heavyFourth.set(true);
        openAndRender(scene("moving.scene", MOVING));
        shortcutShift(KeyEvent.VK_R);
        await("frame 4 to be rendering", () -> edt(() -> frame.shown() != null && frame.shown().frame.number() == 4
                && !frame.shown().finished()), RENDER_TIMEOUT);
        assertThat(edt(frame::renderingAnimation)).isTrue();
        // each frame is shown as it completes: 2 and 3 are done, and the slider is on frame 4
        assertThat(kept()).containsExactlyInAnyOrder(1, 2, 3);
        assertThat(edt(() -> frame.frameBar().slider().getValue())).isEqualTo(4);
        assertThat(edt(() -> frame.frameBar().slider().isEnabled())).isFalse();
        focusView();
        robot.pressAndReleaseKey(KeyEvent.VK_ESCAPE);
        awaitRunEnd();
        assertThat(kept()).containsExactlyInAnyOrder(1, 2, 3);
        assertThat(edt(() -> frame.status().message.getText()))
                .isEqualTo("Render Animation stopped at frame 4: 3 of 6 frames are rendered and kept");
        assertThat(edt(() -> frame.frameBar().slider().isEnabled())).isTrue();
        Map<Integer, Rendering> before = edt(() -> Map.copyOf(frame.frames().asMap()));
        for (int k = 1; k <= 3; k++) {
            assertSamePixels(before.get(k).framebuffer(), expected(k), "frame " + k);
        }

        // again: only the frames missing are rendered, and the frames done stay as they are
        heavyFourth.set(false);
        shortcutShift(KeyEvent.VK_R);
        await("every frame", () -> kept().size() == 6, RENDER_TIMEOUT);
        awaitRunEnd();
        Map<Integer, Rendering> after = edt(() -> Map.copyOf(frame.frames().asMap()));
        for (int k = 1; k <= 3; k++) {
            assertThat(after.get(k)).as("frame %d kept", k).isSameAs(before.get(k));
        }
        for (int k = 1; k <= 6; k++) {
            assertSamePixels(after.get(k).framebuffer(), expected(k), "frame " + k);
            assertThat(after.get(k).frame).isEqualTo(new Frame(k, 6));
        }
        assertThat(edt(() -> frame.status().message.getText())).startsWith("Rendered 3 frames of 48 × 36 in ")
                .endsWith("6 of 6 frames rendered");
        // the frames kept let go of their scenes (the one shown keeps its own)
        assertThat(after.get(2).prepared()).isNull();
        assertThat(edt(() -> frame.history().entries())).hasSize(1);
    }

    @Test
    void anEditRendersTheFramesAgain() throws Exception {
        openAndRenderAll();
        // an edit: the next render lets the frames go, and Render Animation renders them all
        run(() -> frame.editor().textArea().setText(MOVING.replace("ambient 0.2", "ambient 0.3")));
        shortcut(KeyEvent.VK_R);
        await("the frames of the old text to go", () -> kept().size() == 1, RENDER_TIMEOUT);
        awaitRunEnd();
        assertThat(kept()).containsExactly(6);
        shortcutShift(KeyEvent.VK_R);
        await("every frame", () -> kept().size() == 6, RENDER_TIMEOUT);
        awaitRunEnd();
        Framebuffer brighter = edt(() -> frame.frames().get(1).framebuffer());
        assertThat(samePixels(brighter, expected(1))).isFalse();
    }

    @Test
    void playAdvancesThroughTheFramesRendered() throws Exception {
        openAndRenderAll();
        run(() -> frame.chooseFrame(1));
        List<Integer> seen = new java.util.ArrayList<>();
        run(() -> frame.playAction.actionPerformed(null));
        assertThat(edt(frame::playing)).isTrue();
        assertThat(edt(() -> frame.playAction.getValue(javax.swing.Action.NAME))).isEqualTo("Pause");
        await("the frames to advance", () -> {
            int k = edt(() -> {
                // what is shown is the frame the slider is on
                Rendering r = frame.frames().get(frame.currentFrame());
                return frame.view().image() == r.image && frame.frameBar().slider().getValue() == frame.currentFrame()
                        ? frame.currentFrame() : -1;
            });
            assertThat(k).as("the image shown is the frame of the slider").isPositive();
            if (seen.isEmpty() || seen.get(seen.size() - 1) != k) {
                seen.add(k);
            }
            return seen.size() >= 8;
        }, RENDER_TIMEOUT);
        // forward, going round from 6 to 1 (a look may miss a frame or two on a busy machine)
        for (int i = 1; i < seen.size(); i++) {
            int prev = seen.get(i - 1), k = seen.get(i);
            assertThat(Math.floorMod(k - prev, 6)).as("from frame %d to %d", prev, k).isBetween(1, 3);
        }
        assertThat(seen.stream().anyMatch(k -> k <= 2)).isTrue();
        focusView();
        robot.pressAndReleaseKey(KeyEvent.VK_SPACE);
        await("playing to pause", () -> !edt(frame::playing), RENDER_TIMEOUT);
        int at = edt(frame::currentFrame);
        org.assertj.swing.timing.Pause.pause(300);
        assertThat(edt(frame::currentFrame)).isEqualTo(at);
        assertThat(edt(() -> frame.status().message.getText())).startsWith("Frame " + at + " of 6");
        // the arrows step through the frames on the image
        robot.pressAndReleaseKey(KeyEvent.VK_HOME);
        robot.pressAndReleaseKey(KeyEvent.VK_RIGHT);
        await("frame 2", () -> edt(frame::currentFrame) == 2, RENDER_TIMEOUT);
        assertThat(edt(() -> frame.view().image())).isSameAs(edt(() -> frame.frames().get(2).image));
    }

    @Test
    void exportWritesNumberedFilesAndAGif() throws Exception {
        openAndRenderAll();
        Path pattern = dir.resolve("out").resolve("walk.png");
        AnimationExport.Target numbered = AnimationExport.choose(pattern, ImageFormat.PNG, false, 6);
        assertThat(numbered.path().getFileName().toString()).isEqualTo("walk-####.png");
        edt(() -> frame.exportAnimationTo(numbered)).get(30, TimeUnit.SECONDS);
        for (int k = 1; k <= 6; k++) {
            Path p = dir.resolve("out").resolve(String.format(Locale.ROOT, "walk-%04d.png", k));
            BufferedImage read = ImageIO.read(p.toFile());
            assertThat(read).as("%s", p).isNotNull();
            Framebuffer want = expected(k);
            assertThat(read.getWidth()).isEqualTo(W);
            for (int y = 0; y < H; y++) {
                for (int x = 0; x < W; x++) {
                    assertThat(read.getRGB(x, y) & 0xFFFFFF).as("frame %d pixel %d,%d", k, x, y).isEqualTo(want.rgb8(x, y));
                }
            }
        }
        try (var files = Files.list(dir.resolve("out"))) {
            assertThat(files.count()).isEqualTo(6);
        }
        assertThat(edt(() -> frame.status().message.getText()))
                .isEqualTo("Exported 6 frames: walk-0001.png … walk-0006.png (PNG, 8-bit)");

        Path gif = dir.resolve("walk.gif");
        AnimationExport.Target target = AnimationExport.choose(gif, ImageFormat.PNG, false, 6);
        assertThat(target.gif()).isTrue();
        edt(() -> frame.exportAnimationTo(target)).get(30, TimeUnit.SECONDS);
        try (ImageInputStream in = ImageIO.createImageInputStream(gif.toFile())) {
            ImageReader reader = ImageIO.getImageReaders(in).next();
            reader.setInput(in);
            assertThat(reader.getNumImages(true)).isEqualTo(6);
            for (int i = 0; i < 6; i++) {
                BufferedImage f = reader.read(i);
                assertThat(f.getWidth()).isEqualTo(W);
                assertThat(f.getHeight()).isEqualTo(H);
                IIOMetadataNode root = (IIOMetadataNode) reader.getImageMetadata(i).getAsTree("javax_imageio_gif_image_1.0");
                IIOMetadataNode control = (IIOMetadataNode) root.getElementsByTagName("GraphicControlExtension").item(0);
                // 12 fps: 100 / 12 = 8.3 hundredths of a second, rounded
                assertThat(control.getAttribute("delayTime")).isEqualTo("8");
            }
            reader.dispose();
        }
        assertThat(edt(() -> frame.status().message.getText())).isEqualTo("Exported walk.gif: 6 frames at 12 fps");
    }

    @Test
    void exportAnimationAsksForTheFilesInADialog() throws Exception {
        openAndRenderAll();
        // the dialog is modal: opened from a later event, as a click on the menu does
        javax.swing.SwingUtilities.invokeLater(() -> frame.exportAnimationAction.actionPerformed(null));
        var chooser = org.assertj.swing.finder.JFileChooserFinder.findFileChooser("exportAnimationChooser")
                .using(robot);
        approve(chooser, dir.resolve("clip"));
        await("the files", () -> Files.exists(dir.resolve("clip-0006.png")), RENDER_TIMEOUT);
        for (int k = 1; k <= 6; k++) {
            assertThat(dir.resolve(String.format(Locale.ROOT, "clip-%04d.png", k))).isRegularFile();
        }
    }

    @Test
    void theInspectorAndTheRegionWorkOnTheFrameShown() throws Exception {
        openAndRenderAll();
        run(() -> frame.chooseFrame(2));
        Rendering second = edt(() -> frame.frames().get(2));
        assertThat(edt(frame::shown)).isSameAs(second);
        assertThat(second.prepared()).as("let go of while frame 6 was shown").isNull();
        // the reddest pixel of frame 2 is on its sphere
        Framebuffer want = expected(2);
        int bx = 0, by = 0;
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                if (want.get(x, y, 0) > want.get(bx, by, 0)) {
                    bx = x;
                    by = y;
                }
            }
        }
        int cx = bx, py = by;
        robot.click(frame.view(), pointOf(cx, py), MouseButton.LEFT_BUTTON, 1);
        await("the inspector", () -> edt(() -> frame.inspector().shown()) != null
                && edt(() -> frame.inspector().shown().x()) == cx, RENDER_TIMEOUT);
        InspectorReport.Pixel p = edt(() -> frame.inspector().shown());
        Framebuffer fb = second.framebuffer();
        // the terms of frame 2's scene add up to frame 2's pixel
        assertThat(p.trace().sum()).isEqualTo(new raytracer.math.Rgb(fb.get(cx, py, 0), fb.get(cx, py, 1), fb.get(cx, py, 2)));
        assertThat(p.trace().bounces().get(0).kind()).isEqualTo("sphere");
        // frame 2's material: red 0.2 + 0.8 * 0.2 = 0.36
        String text = edt(() -> frame.inspector().text()).replaceAll("[\\s\\u00a0]+", " ");
        assertThat(text).contains("C 0.3600 0.5000 0.2500");

        // a region on frame 5: rendered over frame 5's own pixels, and kept as frame 5
        run(() -> frame.chooseFrame(5));
        Rendering fifth = edt(() -> frame.frames().get(5));
        Region r = new Region(5, 5, 30, 25);
        run(() -> frame.setRegion(r));
        Rendering region = awaitRenderAfter(fifth);
        assertThat(region.frame).isEqualTo(new Frame(5, 6));
        assertThat(region.region).isEqualTo(r);
        assertSamePixels(region.framebuffer(), expected(5), "frame 5 with a region");
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                assertThat(region.image.getRGB(x, y) & 0xFFFFFF).isEqualTo(fifth.image.getRGB(x, y) & 0xFFFFFF);
            }
        }
        assertThat(edt(() -> frame.frames().get(5))).isSameAs(region);
    }

    @Test
    void anAnimationTooLargeToKeepIsRefusedWithTheMemoryItNeeds() throws Exception {
        openAndRender(scene("moving.scene", MOVING));
        // 100000 frames of 1000 x 1000: 28 MB each to keep, far more than any heap of a test
        run(() -> frame.editor().textArea().setText(MOVING.replace("frames 6", "frames 100000")
                .replace("$SIZE", "width 1000  height 1000")));
        await("the new frame count", () -> edt(() -> frame.frameBar().slider().getMaximum()) == 100000, RENDER_TIMEOUT);
        Rendering before = edt(frame::shown);
        shortcutShift(KeyEvent.VK_R);
        await("the refusal", () -> edt(() -> frame.status().message.getText()).startsWith("Render Animation not started"),
                RENDER_TIMEOUT);
        assertThat(edt(() -> frame.status().message.getText()))
                .matches("Render Animation not started: keeping 100000 frames of 1000 × 1000 needs [0-9.]+ GB of memory,"
                        + " and .* is available \\(of -Xmx .*\\): .*");
        assertThat(edt(frame::renderingAnimation)).isFalse();
        assertThat(edt(frame::shown)).isSameAs(before);
        assertThat(kept()).containsExactly(1);
    }
}
