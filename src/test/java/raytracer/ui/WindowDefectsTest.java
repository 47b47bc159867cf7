package raytracer.ui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.awt.event.KeyEvent;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import org.assertj.swing.timing.Timeout;
import org.junit.jupiter.api.Test;
import raytracer.render.Framebuffer;
import raytracer.render.RenderMemory;
import raytracer.render.RenderStats;

/** The window's defects of memory, settings, saving and errors, each reproduced and checked fixed. */
class WindowDefectsTest extends WindowTestSupport {

    /** The largest size the language accepts does not fit this JVM's heap: refused in words, and the window goes on. */
    @Test
    void aRenderTooLargeForTheMemoryIsRefusedAndTheWindowStaysUsable() throws Exception {
        long needed = RenderController.bytesFor(raytracer.scene.RenderSettings.DEFAULT.withSize(16384, 16384), null, false);
        assumeTrue(needed > Runtime.getRuntime().maxMemory(), "this JVM could render 16384 x 16384");
        Rendering first = openAndRender(scene("small.scene", HEAD_ON));
        open(scene("huge.scene", HEAD_ON.replace("width 63  height 47", "width 16384  height 16384")));
        await("the refusal", () -> edt(() -> frame.status().message.getText()).contains("needs"), RENDER_TIMEOUT);
        String message = edt(() -> frame.status().message.getText());
        assertThat(message).startsWith("A 16384 × 16384 render needs 7.0 GB of memory, and ").contains("is available")
                .contains("-Xmx");
        assertThat(edt(() -> frame.controller().busy())).isFalse();
        assertThat(edt(() -> frame.cancelAction.isEnabled())).isFalse();
        // usable: Ctrl+R on a small text renders
        run(() -> frame.editor().textArea().setText(HEAD_ON));
        shortcut(KeyEvent.VK_R);
        Rendering next = awaitRenderAfter(first);
        assertThat(next.stats().completed()).isTrue();
        assertThat(RenderMemory.check(needed).message("x")).contains("needs 7.0 GB");
    }

    @Test
    void overridesShowInTheStatusBarAndTitleAndOneClickClearsThem() throws Exception {
        Rendering first = openAndRender(scene("head-on.scene", HEAD_ON));
        assertThat(edt(() -> frame.status().overrides.isVisible())).isFalse();
        run(() -> frame.applySettings(frame.settings().with(Setting.WIDTH, 40).with(Setting.DEPTH, 2)));
        Rendering second = awaitRenderAfter(first);
        assertThat(second.image.getWidth()).isEqualTo(40);
        assertThat(edt(() -> frame.status().overrides.isVisible())).isTrue();
        assertThat(edt(() -> frame.status().overrides.getText())).isEqualTo("Overrides: 40 × scene's, recursion depth 2  ✕");
        assertThat(edt(frame::getTitle)).contains("(settings overridden)");
        robot.click(frame.status().overrides);
        Rendering third = awaitRenderAfter(second);
        assertThat(third.image.getWidth()).isEqualTo(63);
        assertThat(edt(() -> frame.settings().hasOverrides())).isFalse();
        assertThat(edt(() -> frame.status().overrides.isVisible())).isFalse();
        assertThat(edt(frame::getTitle)).doesNotContain("overridden");
    }

    @Test
    void anOutOfRangeValueIsMarkedWithItsRangeAndRenderIsDisabled() throws Exception {
        openAndRender(scene("head-on.scene", HEAD_ON));
        run(() -> javax.swing.SwingUtilities.invokeLater(() -> frame.settingsAction.actionPerformed(null)));
        var dialog = org.assertj.swing.finder.WindowFinder.findDialog("settingsDialog").using(robot);
        press(dialog.checkBox("setting.width.fromScene").target());
        var field = dialog.spinner("setting.width").target();
        javax.swing.JFormattedTextField text = ((javax.swing.JSpinner.DefaultEditor) field.getEditor()).getTextField();
        run(() -> text.setText("20000"));
        await("the mark", () -> !edt(() -> dialog.button("settings.ok").target().isEnabled()), Timeout.timeout(5000));
        assertThat(edt(() -> dialog.label("settings.invalid").target().getText()))
                .isEqualTo("Width must lie in 1 to 16384 (a whole number): '20000' is not");
        assertThat(edt(() -> text.getClientProperty("JComponent.outline"))).isEqualTo("error");
        run(() -> text.setText("320"));
        await("Render enabled again", () -> edt(() -> dialog.button("settings.ok").target().isEnabled()), Timeout.timeout(5000));
        // presets and the aspect lock
        run(() -> dialog.comboBox("settings.presets").target().setSelectedItem("1280 × 720 (HD)"));
        assertThat(edt(() -> field.getValue())).isEqualTo(1280);
        assertThat(edt(() -> dialog.spinner("setting.height").target().getValue())).isEqualTo(720);
        press(dialog.checkBox("settings.aspectLock").target());
        run(() -> field.setValue(640));
        assertThat(edt(() -> dialog.spinner("setting.height").target().getValue())).isEqualTo(360);
        press(dialog.button("settings.cancel").target());
        awaitNoDialog();
    }

    @Test
    void savingKeepsTheFilesPermissionsAndSaveAsElsewhereKeepsMeshNamesWorking() throws Exception {
        assumeTrue(dir.getFileSystem().supportedFileAttributeViews().contains("posix"));
        Files.createDirectories(dir.resolve("models"));
        Files.writeString(dir.resolve("models/tri.obj"), "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n");
        Path p = scene("mesh.scene", HEAD_ON + "mesh { file \"models/tri.obj\"  translate <0, 0, -2>  material orange }\n");
        Files.setPosixFilePermissions(p, PosixFilePermissions.fromString("rw-rw----"));
        Rendering first = openAndRender(p);
        run(() -> frame.editor().textArea().append("\n"));
        shortcut(KeyEvent.VK_S); // Ctrl+S saves the scene text
        Rendering second = awaitRenderAfter(first);
        assertThat(Files.readString(p)).endsWith("\n\n");
        assertThat(PosixFilePermissions.toString(Files.getPosixFilePermissions(p))).isEqualTo("rw-rw----");

        Path elsewhere = Files.createDirectories(dir.resolve("saved/deeper")).resolve("copy.scene");
        String saved = edt(() -> {
            frame.saveSceneAsForTests(elsewhere);
            return frame.status().message.getText();
        });
        assertThat(saved).isEqualTo("Saved copy.scene; 1 file name rewritten for the new folder: models/tri.obj → ../../models/tri.obj");
        Rendering third = awaitRenderAfter(second);
        assertThat(Files.readString(elsewhere)).contains("file \"../../models/tri.obj\"");
        assertThat(edt(() -> frame.problems().count())).isZero();
        assertThat(third.stats().completed()).isTrue();
        Path probe = Files.createFile(dir.resolve("probe"));
        assertThat(Files.getPosixFilePermissions(elsewhere)).isEqualTo(Files.getPosixFilePermissions(probe));
    }

    /** Until the user moves it, the divider leaves the editor four fifths of the side: the empty Problems list a fifth. */
    @Test
    void theEmptyProblemsListTakesAFifthOfTheSide() throws Exception {
        openAndRender(scene("small.scene", HEAD_ON));
        java.awt.Component tabs = window.tabbedPane("bottomTabs").target();
        double share = edt(() -> tabs.getHeight() / (double) tabs.getParent().getHeight());
        // the divider's few pixels lie between the two
        assertThat(share).isBetween(0.17, 0.21);
    }

    @Test
    void problemsShowTheFilesNameAndTheFirstHundred() throws Exception {
        StringBuilder text = new StringBuilder();
        for (int i = 0; i < 150; i++) {
            text.append("sphere { radius -1 }\n");
        }
        Path p = scene("many-errors-with-a-long-name.scene", text.toString());
        open(p);
        await("the errors", () -> edt(() -> frame.problems().count()) > 0, RENDER_TIMEOUT);
        assertThat(edt(() -> frame.problems().count())).isEqualTo(100);
        assertThat(edt(() -> frame.problems().total())).isGreaterThan(150);
        assertThat(edt(() -> frame.problems().moreText())).startsWith("… and ").contains("more errors");
        String row = edt(() -> ProblemsPanel.label(frame.problems().errorList().getModel().getElementAt(0)));
        assertThat(row).startsWith("many-errors-with-a-long-name.scene:1:").doesNotContain(dir.toString());
    }

    @Test
    void aFileThatIsNotTextIsSaidToBeSoAndAFailedOpenMarksTheOldImage() throws Exception {
        Rendering good = openAndRender(scene("good.scene", HEAD_ON));
        Path png = dir.resolve("picture.png");
        Files.write(png, new byte[] {(byte) 0x89, 'P', 'N', 'G', 13, 10, 26, 10, 0, 0, 0, 13, (byte) 0xFF, (byte) 0xFE});
        run(() -> javax.swing.SwingUtilities.invokeLater(() -> frame.openFile(png)));
        var pane = org.assertj.swing.finder.JOptionPaneFinder.findOptionPane().using(robot);
        assertThat(edt(() -> String.valueOf(pane.target().getMessage()))).contains("picture.png is not a text file");
        answer("OK");
        assertThat(edt(frame::file).getFileName().toString()).isEqualTo("good.scene");

        open(scene("broken.scene", "sphere { radius -1 }\n"));
        await("the errors", () -> edt(() -> frame.problems().count()) > 0, RENDER_TIMEOUT);
        assertThat(edt(() -> frame.view().banner()))
                .isEqualTo("Not this scene's image: this is good.scene; broken.scene has errors and was not rendered");
        assertThat(edt(frame::shown)).isSameAs(good);
    }
}
