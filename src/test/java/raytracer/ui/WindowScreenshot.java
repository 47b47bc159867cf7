package raytracer.ui;

import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.UUID;
import java.util.prefs.Preferences;
import javax.imageio.ImageIO;
import javax.swing.SwingUtilities;

/**
 * Takes the screenshots of docs/window.md: opens the window on the bundled scene with
 * preferences of its own, waits for the render, optionally clicks a pixel or breaks a line of
 * the scene, and saves the window as PNG. Run under a display (Xvfb) with:
 *
 * <pre>
 * java -cp TEST_CLASSPATH raytracer.ui.WindowScreenshot OUT.png [inspect X Y | error | compare | animation]
 * java -cp TEST_CLASSPATH raytracer.ui.WindowScreenshot OUT.png inspect-file SCENE X Y
 * </pre>
 *
 * <p>{@code inspect-file} opens {@code SCENE} instead of the bundled scene, then clicks pixel
 * {@code (X, Y)} as {@code inspect} does.
 */
public final class WindowScreenshot {

    private WindowScreenshot() {
    }

    public static void main(String[] args) throws Exception {
        Path out = Path.of(args[0]);
        String mode = args.length > 1 ? args[1] : "";
        Preferences prefs = Preferences.userRoot().node("raytracer-screenshot/" + UUID.randomUUID());
        MainFrame[] frame = new MainFrame[1];
        SwingUtilities.invokeAndWait(() -> {
            RaytracerWindow.installLookAndFeel();
            frame[0] = new MainFrame(new MainFrame.Options(prefs, RenderController.SceneCompiler::standard));
            frame[0].setBounds(0, 0, 1360, 860);
            frame[0].setVisible(true);
            if (mode.equals("inspect-file")) {
                frame[0].openFile(Path.of(args[2]));
            } else {
                frame[0].openDefaultScene();
            }
        });
        MainFrame f = frame[0];
        waitFor(() -> f.shown() != null && f.shown().finished());
        if (mode.equals("inspect") || mode.equals("inspect-file")) {
            int at = mode.equals("inspect") ? 2 : 3;
            int x = Integer.parseInt(args[at]), y = Integer.parseInt(args[at + 1]);
            SwingUtilities.invokeAndWait(() -> f.inspect(x, y));
            waitFor(() -> f.inspector().shown() != null);
            SwingUtilities.invokeAndWait(() -> {
                f.showPixelForTests(x, y);
                f.setEditorShare(0.34);
            });
        } else if (mode.equals("compare")) {
            // a second render with brighter light in a region, compared with the first by a split
            Rendering first = f.shown();
            SwingUtilities.invokeAndWait(() -> {
                f.editor().textArea().setText(f.editor().text().replace("ambient    rgb(0.08, 0.08, 0.11)", "ambient    rgb(0.3, 0.3, 0.35)"));
                f.setRegion(new raytracer.render.Region(120, 60, 520, 400));
            });
            waitFor(() -> f.shown() != first && f.shown().finished());
            SwingUtilities.invokeAndWait(() -> {
                f.history().select(1);
                f.view().setSplit(0.5);
                f.setView(0.5, false, true);
                f.showHistogramForTests();
                f.setEditorShare(0.45);
            });
        } else if (mode.equals("animation")) {
            // the scene made an animation of 24 frames, 15 of them rendered (Render Animation, then Esc)
            SwingUtilities.invokeAndWait(() -> {
                f.editor().textArea().setText(f.editor().text().replace("image      { width 640  height 480 }",
                        "image      { width 640  height 480 }\nanimation  { frames 24  fps 12 }"));
                f.render();
            });
            waitFor(() -> f.animation().frames() == 24 && f.shown().finished() && !f.controller().busy());
            SwingUtilities.invokeAndWait(f::renderAnimation);
            waitFor(() -> f.frames().count() >= 15);
            SwingUtilities.invokeAndWait(() -> f.cancelAction.actionPerformed(null));
            waitFor(() -> !f.renderingAnimation() && !f.controller().busy() && f.shown().finished());
            SwingUtilities.invokeAndWait(() -> {
                f.chooseFrame(9);
                f.editor().goTo(11, 1, 0);
                f.setEditorShare(0.6);
            });
        } else if (mode.equals("error")) {
            SwingUtilities.invokeAndWait(() -> {
                String text = f.editor().text().replace("radius 0.6 ", "radius -0.6")
                        .replace("material jade }", "material jadee }");
                f.editor().textArea().setText(text);
                f.render();
            });
            waitFor(() -> f.problems().count() > 0);
            SwingUtilities.invokeAndWait(() -> f.problems().errorList().setSelectedIndex(0));
            SwingUtilities.invokeAndWait(() -> {
                var e = f.problems().errorList().getModel().getElementAt(0);
                f.editor().goTo(e.line(), e.column(), e.length());
            });
        }
        Thread.sleep(700); // let the last paints reach the screen
        BufferedImage[] shot = new BufferedImage[1];
        SwingUtilities.invokeAndWait(() -> {
            try {
                Rectangle b = f.getBounds();
                shot[0] = new Robot().createScreenCapture(b);
            } catch (java.awt.AWTException e) {
                throw new IllegalStateException(e);
            }
        });
        Files.createDirectories(out.toAbsolutePath().getParent());
        ImageIO.write(shot[0], "png", out.toFile());
        SwingUtilities.invokeAndWait(f::close);
        prefs.removeNode();
        System.exit(0);
    }

    private static void waitFor(java.util.function.BooleanSupplier done) throws Exception {
        long end = System.nanoTime() + 60_000_000_000L;
        while (System.nanoTime() < end) {
            boolean[] ok = new boolean[1];
            SwingUtilities.invokeAndWait(() -> ok[0] = done.getAsBoolean());
            if (ok[0]) {
                return;
            }
            Thread.sleep(50);
        }
        throw new IllegalStateException("timed out");
    }
}
