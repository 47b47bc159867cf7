package raytracer.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.List;
import org.fife.ui.rsyntaxtextarea.parser.ParserNotice;
import org.junit.jupiter.api.Test;
import raytracer.lang.SceneError;

/**
 * An error in an included file is listed under that file's name, marked in the editor at the
 * include that led to it, and a click on it opens the included file at the error.
 */
class WindowIncludesTest extends WindowTestSupport {

    private static final String MATERIALS = """
            // shared materials
            material orange { color rgb(1, 0.5, 0.25)  kd 2  ks 0.5  n 10 }
            """;

    private static final String MAIN = HEAD_ON.replace("material orange { color rgb(1, 0.5, 0.25)  kd 0.5  ks 0.5  n 10 }",
            "include \"materials.scene\"");

    @Test
    void anErrorInAnIncludedFileIsMarkedAtTheIncludeAndOpensTheFileOnAClick() throws Exception {
        Path materials = scene("materials.scene", MATERIALS);
        Path main = scene("main.scene", MAIN);
        open(main);
        await("the error to be listed", () -> edt(() -> frame.problems().count()) == 1, RENDER_TIMEOUT);
        SceneError e = edt(() -> frame.problems().errorList().getModel().getElementAt(0));
        assertThat(e.file()).isEqualTo(materials.toString());
        assertThat(e.line()).isEqualTo(2);
        assertThat(e.column()).isEqualTo(47);
        assertThat(e.message()).isEqualTo("kd must lie in [0, 1], found 2");
        assertThat(e.chain()).extracting(SceneError.Origin::describe)
                .containsExactly("in file included from " + main + ":6:1");
        assertThat(ProblemsPanel.label(e)).isEqualTo("materials.scene:2:47:  kd must lie in [0, 1], found 2");

        // marked at the include line of the file in the editor
        await("the include to be marked", () -> edt(() -> frame.editor().errorNotices().size()) == 1, RENDER_TIMEOUT);
        ParserNotice n = edt(() -> frame.editor().errorNotices().get(0));
        assertThat(n.getLine()).isEqualTo(5);
        assertThat(n.getOffset()).isEqualTo(edt(() -> frame.editor().offsetOf(6, 1)));
        assertThat(n.getLength()).isEqualTo("include \"materials.scene\"".length());
        assertThat(n.getMessage()).isEqualTo("in " + materials + ":2:47: kd must lie in [0, 1], found 2");

        // a click on the error opens the included file, with the caret on the error
        window.list("problems").clickItem(0);
        await("the included file to be opened", () -> materials.equals(edt(frame::file)), RENDER_TIMEOUT);
        assertThat(edt(() -> frame.editor().text())).isEqualTo(MATERIALS);
        await("the caret to be on the error", () -> edt(() -> frame.editor().caretLineColumn()[0]) == 2,
                RENDER_TIMEOUT);
        assertThat(edt(() -> frame.editor().caretLineColumn())).containsExactly(2, 47);
        // the included file on its own has the same error, now marked where it is
        await("the error to be marked in its file", () -> edt(() -> {
            List<ParserNotice> marks = frame.editor().errorNotices();
            return marks.size() == 1 && marks.get(0).getLine() == 1;
        }), RENDER_TIMEOUT);
    }
}
