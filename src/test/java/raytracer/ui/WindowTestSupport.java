package raytracer.ui;

import static org.junit.jupiter.api.Assumptions.assumeFalse;

import java.awt.GraphicsEnvironment;
import java.awt.Point;
import java.awt.Rectangle;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.UUID;
import java.util.concurrent.Callable;
import java.util.function.BooleanSupplier;
import java.util.prefs.BackingStoreException;
import java.util.prefs.Preferences;
import org.assertj.swing.core.BasicRobot;
import org.assertj.swing.core.Robot;
import org.assertj.swing.edt.GuiActionRunner;
import org.assertj.swing.fixture.FrameFixture;
import org.assertj.swing.timing.Condition;
import org.assertj.swing.timing.Pause;
import org.assertj.swing.timing.Timeout;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.io.TempDir;

/**
 * Opens a window for each test, with preferences of its own (removed afterwards) so that the
 * user's are never touched, and skips the test where there is no display.
 */
abstract class WindowTestSupport {

    static final Timeout RENDER_TIMEOUT = Timeout.timeout(30_000);

    /** A small scene: one orange sphere seen head-on, lit from the camera's side. */
    static final String HEAD_ON = """
            image  { width 63  height 47 }
            camera { distance 5  fov 60 }
            render { depth 5 }
            ambient 0.2
            light directional { direction <0, 0, 1>  intensity 1 }
            material orange { color rgb(1, 0.5, 0.25)  kd 0.5  ks 0.5  n 10 }
            sphere { center <0, 0, 0>  radius 1  material orange }
            """;

    /** A scene that takes seconds to render: large, supersampled, with reflections. */
    static final String HEAVY = """
            image  { width 1600  height 1200 }
            camera { distance 6  fov 55 }
            render { depth 5  samples 4 }
            ambient 0.15
            light directional { direction <-1, 1.6, 1.2>  intensity rgb(0.85, 0.8, 0.7) }
            light directional { direction <1.5, 0.8, 0.4>  intensity rgb(0.15, 0.2, 0.35) }
            material chrome { color rgb(0.92, 0.92, 0.95)  kd 0.1  ks 0.85  n 300 }
            material floor  { color rgb(0.75, 0.75, 0.72)  kd 0.75  ks 0.25  n 20 }
            plane  { point <0, -1, 0>  normal <0, 1, 0>  material floor }
            sphere { center <0, 0.2, -2>  radius 1.2  material chrome }
            sphere { center <-2, -0.4, -0.5>  radius 0.6  material chrome }
            sphere { center <2, -0.4, -0.5>  radius 0.6  material chrome }
            sphere { center <0.9, -0.7, 0.9>  radius 0.3  material chrome }
            sphere { center <-0.9, -0.7, 1.1>  radius 0.3  material chrome }
            """;

    @TempDir
    Path dir;

    Robot robot;
    FrameFixture window;
    MainFrame frame;
    Preferences prefs;

    /** Fails a test in which Swing components are painted or changed off the event thread. */
    @org.junit.jupiter.api.BeforeAll
    static void checkThreads() {
        if (!GraphicsEnvironment.isHeadless()) {
            org.assertj.swing.edt.FailOnThreadViolationRepaintManager.install();
        }
    }

    @BeforeEach
    void openWindow() {
        assumeFalse(GraphicsEnvironment.isHeadless(), "no display");
        prefs = Preferences.userRoot().node("raytracer-tests/" + UUID.randomUUID());
        robot = BasicRobot.robotWithNewAwtHierarchy();
        robot.settings().delayBetweenEvents(10);
        frame = GuiActionRunner.execute(() -> {
            RaytracerWindow.installLookAndFeel();
            MainFrame f = new MainFrame(new MainFrame.Options(prefs, compiler()));
            f.setBounds(20, 20, 1100, 720);
            f.setVisible(true);
            return f;
        });
        window = new FrameFixture(robot, frame);
        robot.waitForIdle();
    }

    @AfterEach
    void closeWindow() throws BackingStoreException {
        if (window != null) {
            GuiActionRunner.execute(() -> frame.close());
            window.cleanUp();
        }
        if (prefs != null) {
            prefs.removeNode();
        }
    }

    /** How the window builds scenes: the scene language; a test may build them its own way. */
    RenderController.SceneCompiler compiler() {
        return RenderController.SceneCompiler::standard;
    }

    Path scene(String name, String text) throws IOException {
        Path p = dir.resolve(name);
        Files.writeString(p, text, StandardCharsets.UTF_8);
        return p;
    }

    void open(Path p) {
        GuiActionRunner.execute(() -> frame.openFile(p));
    }

    static <T> T edt(Callable<T> c) {
        return GuiActionRunner.execute(c);
    }

    /**
     * Gives the keyboard focus to the image view. Without a window manager a frame is activated
     * only by a click, so the status bar (where a click does nothing) is clicked first.
     */
    void focusView() {
        for (int attempt = 0; attempt < 10; attempt++) {
            robot.waitForIdle();
            if (edt(() -> frame.view().isFocusOwner())) {
                // a dialog that just closed may still be handing the focus back: check it stays
                Pause.pause(150);
                robot.waitForIdle();
                if (edt(() -> frame.view().isFocusOwner())) {
                    return;
                }
            }
            robot.click(frame.status());
            run(() -> frame.view().requestFocusInWindow());
        }
        throw new AssertionError("the image view did not get the keyboard focus");
    }

    /** Presses Ctrl (the menu shortcut key) + {@code key} in the window. */
    void shortcut(int key) {
        focusView();
        robot.pressKey(java.awt.event.KeyEvent.VK_CONTROL);
        try {
            robot.pressAndReleaseKey(key);
        } finally {
            robot.releaseKey(java.awt.event.KeyEvent.VK_CONTROL);
        }
    }

    /** Presses Ctrl+Shift+{@code key} in the window. */
    void shortcutShift(int key) {
        focusView();
        robot.pressKey(java.awt.event.KeyEvent.VK_CONTROL);
        robot.pressKey(java.awt.event.KeyEvent.VK_SHIFT);
        try {
            robot.pressAndReleaseKey(key);
        } finally {
            robot.releaseKey(java.awt.event.KeyEvent.VK_SHIFT);
            robot.releaseKey(java.awt.event.KeyEvent.VK_CONTROL);
        }
    }

    /**
     * Answers the option pane showing with its button {@code text}, and waits for it to close.
     * The button is pressed on the event thread: without a window manager a dialog just shown
     * may still be moving on the screen, and a robot's click there can miss it.
     */
    void answer(String text) {
        org.assertj.swing.fixture.JButtonFixture button =
                org.assertj.swing.finder.JOptionPaneFinder.findOptionPane().using(robot).buttonWithText(text);
        run(() -> button.target().doClick());
        awaitNoDialog();
    }

    /**
     * Presses a button of a dialog on the event thread, as a click would (same listeners). Robot
     * clicks into a dialog just shown are unreliable without a window manager: the dialog may
     * still be moving, or take the first click to become active.
     */
    static void press(javax.swing.AbstractButton b) {
        run(b::doClick);
    }

    /** Approves a file chooser with the name {@code path} typed in its name field. */
    static void approve(org.assertj.swing.fixture.JFileChooserFixture chooser, Path path) {
        if (chooser.target().getAccessory() != null
                && chooser.target().getUI() instanceof javax.swing.plaf.basic.BasicFileChooserUI ui) {
            // the accessory has text fields of its own: set the name field through the chooser's UI
            run(() -> ui.setFileName(path.toString()));
        } else {
            chooser.fileNameTextBox().setText(path.toString());
        }
        press(chooser.approveButton().target());
    }

    /** Waits until no dialog is showing (one that was just closed may still be on screen). */
    void awaitNoDialog() {
        await("the dialog to close", () -> edt(() -> java.util.Arrays.stream(java.awt.Window.getWindows())
                .noneMatch(w -> w instanceof java.awt.Dialog && w.isShowing())), RENDER_TIMEOUT);
        robot.waitForIdle();
    }

    /** Runs {@code r} on the event thread and waits for it. */
    static void run(Runnable r) {
        GuiActionRunner.execute(() -> {
            r.run();
            return null;
        });
    }

    static void await(String what, BooleanSupplier done, Timeout timeout) {
        Pause.pause(new Condition(what) {
            @Override
            public boolean test() {
                return done.getAsBoolean();
            }
        }, timeout);
    }

    /** Waits for a render other than {@code previous} to be shown and to end; returns it. */
    Rendering awaitRenderAfter(Rendering previous) {
        try {
            await("a new render to finish", () -> edt(() -> {
                Rendering r = frame.shown();
                return r != null && r != previous && r.finished();
            }), RENDER_TIMEOUT);
        } catch (RuntimeException | Error e) {
            throw new AssertionError("no new render; the window's status: '"
                    + edt(() -> frame.status().message.getText()) + "', file " + edt(frame::file) + ", dialogs "
                    + edt(() -> java.util.Arrays.stream(java.awt.Window.getWindows())
                            .filter(w -> w instanceof java.awt.Dialog d && d.isShowing())
                            .map(w -> ((java.awt.Dialog) w).getTitle()).toList()), e);
        }
        return edt(frame::shown);
    }

    /** Opens {@code p} and waits for its render to end. */
    Rendering openAndRender(Path p) {
        Rendering before = edt(frame::shown);
        open(p);
        return awaitRenderAfter(before);
    }

    /** The screen point (relative to the image view) at the centre of image pixel (x, y). */
    Point pointOf(int x, int y) {
        return edt(() -> {
            Rectangle r = frame.view().toScreen(x, y, 1, 1);
            return new Point(r.x + r.width / 2, r.y + r.height / 2);
        });
    }
}
