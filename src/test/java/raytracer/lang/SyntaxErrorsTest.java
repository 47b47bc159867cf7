package raytracer.lang;

import static org.junit.jupiter.api.Assertions.assertAll;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static raytracer.lang.SceneSources.errors;
import static raytracer.lang.SceneSources.positioned;

import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/** Syntax errors: readable messages at the right place, and parsing that goes on after them. */
class SyntaxErrorsTest {

    private static Arguments error(String marked, String message) {
        return Arguments.of(marked, message);
    }

    @ParameterizedTest(name = "{1}")
    @MethodSource
    void eachSyntaxErrorIsOneReadableMessageAtTheMarkedText(String marked, String message) {
        MarkedSource m = MarkedSource.of(marked);
        List<SceneError> errors = errors(m.text());
        assertEquals(1, errors.size(), () -> new SceneException(errors).getMessage());
        SceneError e = errors.get(0);
        assertAll(
                () -> assertEquals(message, e.message()),
                () -> assertEquals(m.line(), e.line(), "line"),
                () -> assertEquals(m.column(), e.column(), "column"),
                () -> assertEquals(m.length(), e.length(), "length of the underline"));
    }

    static Stream<Arguments> eachSyntaxErrorIsOneReadableMessageAtTheMarkedText() {
        return Stream.of(
                // a block left open: found at the next statement, or at the end of the file
                error("sphere { center <0, 0, 0> radius 1\n[[plane]] { point <0, 0, 0> normal <0, 1, 0> }",
                        "expected '}' but found 'plane'"),
                error("image { width 10\n\n[[camera]] { fov 30 }\n", "expected '}' but found 'camera'"),
                error("sphere [[{]] center <0, 0, 0> radius 1\n",
                        "this '{' is never closed: expected '}' before the end of the file"),
                error("sphere { center <0, 0, 0> radius 1 material [[{]] kd 0.5",
                        "this '{' is never closed: expected '}' before the end of the file"),
                error("sphere [[radius]] 1 }", "expected '{' but found 'radius'"),
                error("material chrome [[sphere]] { }", "expected '{' but found 'sphere'"),
                // values
                error("sphere { center <0, 0, 0> radius [[}]]", "expected a value after 'radius' but found '}'"),
                error("ambient [[sphere]] { }", "expected a value after 'ambient' but found 'sphere'"),
                error("sphere { center <0, 0, [[>]] radius 1 }", "expected a number but found '>' (a vector is written <x, y, z>)"),
                error("sphere { center <0 [[0]] 0> radius 1 }", "expected ',' but found '0' (a vector is written <x, y, z>)"),
                error("material m { color rgb(1, 0, 0 [[}]]", "expected ')' but found '}' (a colour is written rgb(r, g, b))"),
                error("sphere { center <0, 0, 0> [[,]] radius 1 }", "expected a field name or '}' but found ','"),
                error("sphere { [[1]] center <0, 0, 0> radius 1 }", "expected a field name or '}' but found '1'"),
                // top level
                error("sphere { center <0, 0, 0> radius 1 } [[}]]", "expected a statement or end of file but found '}'"),
                error("[[5]]\nambient 0.5", "expected a statement or end of file but found '5'"),
                // characters that start no token
                error("sphere { center <0, 0, 0> [[$$]] radius 1 }", "unexpected characters '$$'"),
                error("image { width [[=]] 640 }", "unexpected character '='"),
                error("image { width 640[[;]] }", "unexpected character ';'"),
                error("ambient 0.5 [[\u0007]]", "unexpected character '\\x07'"),
                // unterminated comment and string: reported once, not again at the end of the file
                error("sphere { center <0, 0, 0> radius 1 }\n[[/*]] sphere { center <1, 0, 0> radius 1 }\n",
                        "unterminated comment: this /* has no closing */"),
                error("sphere { center <0, 0, 0> [[/*]] radius 1 }", "unterminated comment: this /* has no closing */"),
                error("sphere { center <0, 0, 0> radius [[\"1 }]]", "unterminated string: no closing \" on this line"));
    }

    @Test
    void unknownStatementsAreSkippedWholeAndTheNextStatementIsStillRead() {
        assertEquals(List.of(
                        "1:1: unknown statement 'sphear' (did you mean 'sphere'?)",
                        "2:34: radius must be positive, found -1"),
                positioned("sphear { center <0, 0, 0> radius 1 material chrome }\n"
                        + "sphere { center <0, 0, 0> radius -1 }"));
    }

    @Test
    void eachOfTwoMisspeltStatementsIsReported() {
        assertEquals(List.of(
                        "1:1: unknown statement 'sphear' (did you mean 'sphere'?)",
                        "2:1: unknown statement 'planee' (did you mean 'plane'?)"),
                positioned("sphear { }\nplanee { }"));
        assertEquals(List.of(
                        "1:1: unknown statement 'sphear' (did you mean 'sphere'?)",
                        "1:39: unknown statement 'planee' (did you mean 'plane'?)"),
                positioned("sphear { center <0, 0, 0> radius 1 }  planee { point <0, 0, 0> }"));
        // A misspelt light keeps its kind: one statement, one error.
        assertEquals(List.of("1:1: unknown statement 'ligth' (did you mean 'light'?)", "2:1: unknown statement 'fog'"),
                positioned("ligth directional { direction <0, 1, 0> }\nfog 0.5"));
    }

    @Test
    void theStatementAfterAnUnclosedBlockIsStillChecked() {
        assertEquals(List.of(
                        "2:1: expected '}' but found 'plane'",
                        "2:32: normal must not be the zero vector"),
                positioned("sphere { center <0, 0, 0> radius 1\nplane { point <0, 0, 0> normal <0, 0, 0> }"));
    }

    @Test
    void aStatementWithASyntaxErrorIsNotCheckedFurther() {
        // radius -1 would be an error, but the broken vector already makes the sphere unreadable.
        assertEquals(List.of("1:34: expected a number but found '>' (a vector is written <x, y, z>)"),
                positioned("sphere { radius -1 center <0, 0, > }"));
    }

    @Test
    void aMaterialWithASyntaxErrorIsNotAlsoReportedAsUnknown() {
        assertEquals(List.of("1:22: expected a value after 'kd' but found '}'"),
                positioned("material chrome { kd }\nsphere { center <0, 0, 0> radius 1 material chrome }"));
    }

    @Test
    void separateRunsOfBadCharactersAreSeparateErrors() {
        assertEquals(List.of("1:9: unexpected characters '@@'", "1:16: unexpected character '@'", "2:1: unexpected character '?'"),
                positioned("ambient @@ 0.5 @\n?"));
    }

    @Test
    void aValueMissingAtTheEndOfTheFileIsReportedJustPastTheLastCharacter() {
        List<SceneError> errors = errors("ambient");
        assertEquals(1, errors.size());
        assertEquals("test.scene:1:8: expected a value after 'ambient' but found end of file\n"
                + "    ambient\n"
                + "           ^", errors.get(0).format());
    }

    @Test
    void aVectorWithSeveralMistakesIsOneError() {
        assertEquals(List.of("1:20: expected ',' but found '0' (a vector is written <x, y, z>)"),
                positioned("sphere { center <0 0 0> radius 1 }"));
    }

    @Test
    void tabsCountAsOneColumn() {
        assertEquals(List.of("2:3: unexpected character '$'"), positioned("image {\n\t\t$ width 10 }"));
    }
}
