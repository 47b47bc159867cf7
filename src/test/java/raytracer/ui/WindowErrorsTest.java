package raytracer.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.assertj.swing.fixture.JListFixture;
import org.fife.ui.rsyntaxtextarea.parser.ParserNotice;
import org.junit.jupiter.api.Test;
import raytracer.lang.SceneError;

class WindowErrorsTest extends WindowTestSupport {

    private static final String BROKEN = HEAD_ON
            .replace("sphere { center <0, 0, 0>  radius 1  material orange }",
                    "sphere { center <0, 0, 0>  radius -1  material orange }\n"
                            + "sphere { center <0, 0 0>  radius 1  material orange }");

    @Test
    void brokenSceneShowsItsErrorsAndKeepsTheLastGoodImage() throws Exception {
        Path p = scene("head-on.scene", HEAD_ON);
        Rendering good = openAndRender(p);

        run(() -> frame.editor().textArea().setText(BROKEN));
        window.menuItem("menu.saveScene").click();
        await("the errors to be listed", () -> edt(() -> frame.problems().count()) == 2, RENDER_TIMEOUT);

        assertThat(Files.readString(p, StandardCharsets.UTF_8)).isEqualTo(BROKEN);
        List<SceneError> errors = edt(() -> List.of(frame.problems().errorList().getModel().getElementAt(0),
                frame.problems().errorList().getModel().getElementAt(1)));
        assertThat(errors).extracting(SceneError::line, SceneError::column)
                .containsExactly(org.assertj.core.groups.Tuple.tuple(7, 35), org.assertj.core.groups.Tuple.tuple(8, 23));
        assertThat(errors.get(0).file()).isEqualTo(p.toString());
        assertThat(ProblemsPanel.label(errors.get(0)))
                .isEqualTo(p.getFileName() + ":7:35:  radius must be positive, found -1");

        // marked in the editor, on the offending text
        await("the editor to mark them", () -> edt(() -> frame.editor().errorNotices().size()) == 2, RENDER_TIMEOUT);
        List<ParserNotice> notices = edt(() -> frame.editor().errorNotices());
        int offset = edt(() -> frame.editor().offsetOf(7, 35));
        assertThat(notices).anySatisfy(n -> {
            assertThat(n.getLine()).isEqualTo(6);
            assertThat(n.getOffset()).isEqualTo(offset);
            assertThat(n.getLength()).isEqualTo(2);
            assertThat(n.getLevel()).isEqualTo(ParserNotice.Level.ERROR);
        });
        assertThat(BROKEN.substring(offset, offset + 2)).isEqualTo("-1");

        // the last good image stays on screen
        assertThat(edt(frame::shown)).isSameAs(good);
        assertThat(edt(() -> frame.view().image())).isSameAs(good.image);
        assertThat(edt(() -> frame.status().message.getText())).isEqualTo("2 errors in the scene: the last image is kept");

        // clicking an error puts the cursor on it
        JListFixture list = window.list("problems");
        list.clickItem(1);
        await("the caret to move", () -> edt(() -> frame.editor().caretLineColumn()[0]) == 8, RENDER_TIMEOUT);
        assertThat(edt(() -> frame.editor().caretLineColumn())).containsExactly(8, 23);

        // fixing the scene clears the list and renders again
        run(() -> frame.editor().textArea().setText(HEAD_ON));
        window.menuItem("menu.saveScene").click();
        Rendering fixed = awaitRenderAfter(good);
        assertThat(fixed.stats().completed()).isTrue();
        assertThat(edt(() -> frame.problems().count())).isZero();
        await("the marks to go", () -> edt(() -> frame.editor().errorNotices().isEmpty()), RENDER_TIMEOUT);
    }

    @Test
    void errorsAreFoundAsOneTypesWithoutRendering() throws Exception {
        Rendering good = openAndRender(scene("typed.scene", HEAD_ON));

        run(() -> frame.editor().textArea().setText(BROKEN));
        await("the errors of the text typed", () -> edt(() -> frame.problems().count()) == 2, RENDER_TIMEOUT);
        await("their marks", () -> edt(() -> frame.editor().errorNotices().size()) == 2, RENDER_TIMEOUT);
        assertThat(edt(() -> frame.problems().errorList().getModel().getElementAt(0).line())).isEqualTo(7);
        assertThat(edt(() -> frame.bottomTabTitle())).isEqualTo("Problems (2)");

        run(() -> frame.editor().textArea().setText(HEAD_ON.replace("radius 1", "radius 0.9")));
        await("the errors to go", () -> edt(() -> frame.problems().count()) == 0, RENDER_TIMEOUT);
        await("the marks to go", () -> edt(() -> frame.editor().errorNotices().isEmpty()), RENDER_TIMEOUT);
        // checking is not rendering: the image is still the first one, and nothing renders
        assertThat(edt(frame::shown)).isSameAs(good);
        assertThat(edt(() -> frame.renderAction.isEnabled())).isTrue();
        assertThat(edt(() -> frame.cancelAction.isEnabled())).isFalse();
    }

    /** Columns count code points: after an emoji (two chars of the document) the marks still fall on the text. */
    @Test
    void errorsAfterAstralCharactersAreMarkedOnTheirText() throws Exception {
        openAndRender(scene("emoji.scene", HEAD_ON));
        String text = HEAD_ON + "\n\uD83D\uDE00\uD83D\uDE00 $\n";
        run(() -> frame.editor().textArea().setText(text));
        await("the errors of the text typed", () -> edt(() -> frame.problems().count()) == 2, RENDER_TIMEOUT);
        await("their marks", () -> edt(() -> frame.editor().errorNotices().size()) == 2, RENDER_TIMEOUT);
        List<ParserNotice> notices = edt(() -> frame.editor().errorNotices());
        assertThat(notices).extracting(n -> text.substring(n.getOffset(), n.getOffset() + n.getLength()))
                .containsExactlyInAnyOrder("\uD83D\uDE00\uD83D\uDE00", "$");
        SceneError dollar = edt(() -> frame.problems().errorList().getModel().getElementAt(1));
        assertThat(dollar.column()).isEqualTo(4); // emoji, emoji, space, '$'
        run(() -> frame.editor().goTo(dollar.line(), dollar.column(), dollar.length()));
        assertThat(edt(() -> frame.editor().caretLineColumn())).containsExactly(dollar.line(), 4);
    }

    @Test
    void sceneWithErrorsAsFirstSceneShowsNoImage() throws Exception {
        Path p = scene("broken.scene", BROKEN);
        open(p);
        await("the errors to be listed", () -> edt(() -> frame.problems().count()) == 2, RENDER_TIMEOUT);
        assertThat(edt(frame::shown)).isNull();
        assertThat(edt(() -> frame.status().message.getText())).isEqualTo("2 errors in the scene");
        assertThat(edt(() -> frame.editor().text())).isEqualTo(BROKEN);
    }
}
