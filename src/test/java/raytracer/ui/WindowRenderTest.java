package raytracer.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import org.assertj.swing.timing.Timeout;
import org.junit.jupiter.api.Test;
import raytracer.lang.SceneParser;
import raytracer.render.Framebuffer;
import raytracer.render.RenderStats;
import raytracer.render.Renderer;

class WindowRenderTest extends WindowTestSupport {

    @Test
    void displayedImageIsTheRenderersImage() throws Exception {
        Path p = scene("mirrors.scene", """
                image  { width 64  height 48 }
                camera { distance 8  fov 50 }
                render { depth 4 }
                ambient 0.2
                light directional { direction <0.3, 1, 0.8>  intensity 0.8 }
                material mirror { color rgb(0.95, 0.95, 0.95)  kd 0.05  ks 0.9  n 500 }
                material red    { color rgb(0.9, 0.2, 0.15)  kd 0.9  ks 0.1  n 30 }
                plane  { point <0, -1, 0>  normal <0, 1, 0>  material red }
                plane  { point <-3, 0, 0>  normal <1, 0, 0>  material mirror }
                sphere { center <0, 0, -1>  radius 1  material mirror }
                """);
        Rendering r = openAndRender(p);

        assertThat(r.stats().outcome()).isEqualTo(RenderStats.Outcome.COMPLETED);
        Framebuffer expected = Renderer.render(SceneParser.parse(p), 1).framebuffer();
        BufferedImage shown = edt(() -> frame.view().image());
        assertThat(shown.getWidth()).isEqualTo(64);
        assertThat(shown.getHeight()).isEqualTo(48);
        int differing = 0;
        for (int y = 0; y < 48; y++) {
            for (int x = 0; x < 64; x++) {
                if (!r.rendered(x, y) || (shown.getRGB(x, y) & 0xFFFFFF) != expected.rgb8(x, y)) {
                    differing++;
                }
            }
        }
        assertThat(differing).as("pixels that differ from the renderer's image").isZero();

        // and what reaches the screen, at 100 %, is those pixels too
        run(() -> frame.view().actualSize());
        robot.waitForIdle();
        assertThat(screenPixelsDifferingFrom(expected)).as("screen pixels that differ from the renderer's image")
                .isZero();
        assertThat(edt(() -> frame.status().message.getText()))
                .startsWith("Rendered 64 × 48 in ")
                .contains(String.format("%,d rays", r.stats().rays()))
                .contains("rays/s");
        assertThat(edt(() -> frame.getTitle())).matches("mirrors\\.scene — [0-9.]+ s — Raytracer");
    }

    /** As the program starts: the scene is opened in the same event as the window is shown. */
    @Test
    void aRenderStartedAsTheWindowAppearsReachesTheScreenWhole() throws Exception {
        Path p = scene("start.scene", HEAD_ON.replace("width 63  height 47", "width 200  height 150"));
        run(() -> frame.close());
        window.cleanUp();
        robot = org.assertj.swing.core.BasicRobot.robotWithNewAwtHierarchy();
        frame = edt(() -> {
            MainFrame f = new MainFrame(new MainFrame.Options(prefs, RenderController.SceneCompiler::standard));
            f.setBounds(20, 20, 1100, 720);
            f.setVisible(true);
            f.openFile(p);
            return f;
        });
        window = new org.assertj.swing.fixture.FrameFixture(robot, frame);
        Rendering r = awaitRenderAfter(null);
        Framebuffer expected = r.framebuffer();
        run(() -> frame.view().actualSize());
        robot.waitForIdle();
        assertThat(screenPixelsDifferingFrom(expected)).isZero();
    }

    private int screenPixelsDifferingFrom(Framebuffer expected) throws Exception {
        java.awt.Rectangle onScreen = edt(() -> {
            java.awt.Rectangle rect = frame.view().toScreen(0, 0, expected.width(), expected.height());
            java.awt.Point origin = frame.view().getLocationOnScreen();
            rect.translate(origin.x, origin.y);
            return rect;
        });
        assertThat(onScreen.getSize()).isEqualTo(new java.awt.Dimension(expected.width(), expected.height()));
        BufferedImage screen = new java.awt.Robot().createScreenCapture(onScreen);
        int differing = 0;
        for (int y = 0; y < expected.height(); y++) {
            for (int x = 0; x < expected.width(); x++) {
                if ((screen.getRGB(x, y) & 0xFFFFFF) != expected.rgb8(x, y)) {
                    differing++;
                }
            }
        }
        return differing;
    }

    @Test
    void escapeCancelsPromptlyAndKeepsWhatWasDrawn() throws Exception {
        Path p = scene("heavy.scene", HEAVY);
        Rendering before = edt(frame::shown);
        open(p);
        await("the render to start and draw a few tiles", () -> edt(() -> {
            Rendering r = frame.shown();
            return r != null && r != before && r.tilesDone() >= 3;
        }), RENDER_TIMEOUT);
        Rendering r = edt(frame::shown);
        window.focus();
        window.pressAndReleaseKeys(KeyEvent.VK_ESCAPE);
        await("the render to stop", r::finished, Timeout.timeout(5_000));

        RenderStats s = r.stats();
        assertThat(s.outcome()).isEqualTo(RenderStats.Outcome.CANCELLED);
        assertThat(s.tilesDone()).isBetween(3, s.tilesTotal() - 1);
        // every finished tile is on screen with the renderer's pixels; the rest is empty
        Framebuffer fb = r.framebuffer();
        long drawn = 0;
        for (int y = 0; y < r.image.getHeight(); y++) {
            for (int x = 0; x < r.image.getWidth(); x++) {
                if (r.rendered(x, y)) {
                    drawn++;
                    assertThat(r.image.getRGB(x, y) & 0xFFFFFF).isEqualTo(fb.rgb8(x, y));
                }
            }
        }
        assertThat(r.activeTiles()).as("no tile is marked as in progress any more").isEmpty();
        assertThat(drawn).isGreaterThanOrEqualTo(3L * 32 * 32).isLessThan((long) fb.width() * fb.height());
        String message = edt(() -> frame.status().message.getText());
        assertThat(message).startsWith("Cancelled at ");
        // the bar and the message say the same share: the whole percent of the tiles done, not rounded up
        int pct = 100 * s.tilesDone() / s.tilesTotal();
        assertThat(message).startsWith("Cancelled at " + pct + " % ").endsWith("(" + s.tilesDone() + " of "
                + s.tilesTotal() + " tiles)");
        assertThat(edt(() -> frame.status().progress.getString())).isEqualTo(pct + " %");
        double bar = edt(() -> frame.status().progress.getPercentComplete());
        assertThat(bar).isCloseTo(s.tilesDone() / (double) s.tilesTotal(), org.assertj.core.api.Assertions.within(0.001));
        assertThat(edt(() -> frame.view().image())).isSameAs(r.image);
    }

    @Test
    void ctrlRRendersTheEditorsTextAndSettingsOverrideTheScene() throws Exception {
        Rendering first = openAndRender(scene("head-on.scene", HEAD_ON));
        assertThat(first.image.getWidth()).isEqualTo(63);

        run(() -> frame.applySettings(frame.settings().with(Setting.WIDTH, 40)
                .with(Setting.HEIGHT, 30).withThreads(1)));
        Rendering second = awaitRenderAfter(first);
        assertThat(second.image.getWidth()).isEqualTo(40);
        assertThat(second.image.getHeight()).isEqualTo(30);
        assertThat(second.threads).isEqualTo(1);
        assertThat(second.written.width()).as("the scene's own value").isEqualTo(63);
        // remembered: a new window on the same preferences starts with them
        assertThat(WindowSettings.load(prefs)).isEqualTo(frame.settings());

        // edit the text (without saving) and render it with Ctrl+R
        run(() -> frame.editor().textArea().setText(HEAD_ON.replace("depth 5", "depth 0")));
        shortcut(KeyEvent.VK_R);
        Rendering third = awaitRenderAfter(second);
        assertThat(third.settings.depth()).isZero();
        assertThat(edt(() -> frame.getTitle())).startsWith("• head-on.scene");
    }
}
