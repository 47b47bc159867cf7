package raytracer.lang;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static raytracer.lang.SceneSources.errors;
import static raytracer.lang.SceneSources.positioned;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The whole report: every error of a file in file order, each formatted with its line and caret. */
class ErrorReportTest {

    @Test
    void everyErrorOfAFileIsReportedInFileOrder() {
        String source = """
                image { width 0 }
                sphear { radius 1 }
                sphere { center <0, 0, 0> radius -2 $ }
                material m { kd 2 }
                plane { point <0, 0, 0> normal <0, 1, 0> material gold }
                light directional { direction <0, 0, 0> intensity rgb(1, 1.5, 1) }
                camera { fov 30
                render { depth 3 samples 0 }
                triangle { vertices <0, 0, 0> <1, 1, 1> <2, 2, 2> }
                ambient 0.1
                ambient 0.2 /* not closed
                """;
        // Lexer errors ($, the comment) are found first and semantic ones last: the report is in file order.
        assertEquals(List.of(
                        "1:15: width must lie in [1, 16384], found 0",
                        "2:1: unknown statement 'sphear' (did you mean 'sphere'?)",
                        "3:34: radius must be positive, found -2",
                        "3:37: unexpected character '$'",
                        "4:17: kd must lie in [0, 1], found 2",
                        "5:51: unknown material 'gold'",
                        "6:31: direction must not be the zero vector",
                        "6:58: intensity channel must lie in [0, 1], found 1.5",
                        "8:1: expected '}' but found 'render'",
                        "8:26: samples must lie in [1, 64], found 0",
                        "9:12: degenerate triangle: its vertices are collinear or coincide",
                        "11:1: duplicate ambient statement: a scene has at most one (the first is at 10:1)",
                        "11:13: unterminated comment: this /* has no closing */"),
                positioned(source));
    }

    /** The example of docs/scene-language.md, whose output the page shows. */
    @Test
    void theDocumentedExampleGivesTheDocumentedReport() throws Exception {
        Path file = Path.of("src/test/resources/raytracer/lang/mistakes.scene");
        String source = Files.readString(file);
        SceneException e = assertThrows(SceneException.class, () -> SceneParser.parse(source, "mistakes.scene", Path.of(".")));
        assertEquals("""
                mistakes.scene:2:26: fov must lie strictly between 0 and 180 degrees, found 200
                    camera { distance 6  fov 200 }
                                             ^^^
                mistakes.scene:3:52: intensity must lie in [0, 1], found 1.2
                    light directional { direction <1, 1, 1>  intensity 1.2 }
                                                                       ^^^
                mistakes.scene:5:48: unknown material 'glod' (did you mean 'gold'?)
                    sphere { center <0, 0, -3>  radius 1  material glod }
                                                                   ^^^^
                mistakes.scene:6:10: unknown field 'centre' in sphere (did you mean 'center'?)
                    sphere { centre <2, 0, -3>  radius 0.5 }
                             ^^^^^^
                mistakes.scene:7:12: degenerate triangle: its vertices are collinear or coincide
                    triangle { vertices <0, 0, 0> <1, 1, 1> <2, 2, 2> }
                               ^^^^^^^^
                mistakes.scene:8:8: this '{' is never closed: expected '}' before the end of the file
                    plane  { point <0, -1, 0>  normal <0, 1, 0>
                           ^""", e.getMessage());
    }

    @Test
    void aSemanticErrorIsFormattedWithItsLineAndACaretUnderTheValue() {
        List<SceneError> e = errors("ambient 0.1\nsphere { center <0, 0, 0> radius -2 }\n");
        assertEquals(1, e.size());
        assertEquals("""
                test.scene:2:34: radius must be positive, found -2
                    sphere { center <0, 0, 0> radius -2 }
                                                     ^^""", e.get(0).format());
    }

    @Test
    void aCaretUnderlinesAWholeVector() {
        assertEquals("""
                test.scene:1:31: direction must not be the zero vector
                    light directional { direction <0, 0, 0> }
                                                  ^^^^^^^^^""",
                errors("light directional { direction <0, 0, 0> }").get(0).format());
    }

    @Test
    void aSyntaxErrorIsFormattedTheSameWay() {
        assertEquals("""
                test.scene:2:1: expected '}' but found 'plane'
                    plane { point <0, 0, 0> normal <0, 1, 0> }
                    ^^^^^""",
                errors("sphere { center <0, 0, 0> radius 1\nplane { point <0, 0, 0> normal <0, 1, 0> }").get(0).format());
    }

    @Test
    void tabsInTheSourceLineAreShownAsSpacesSoThatTheCaretStaysAligned() {
        assertEquals("""
                test.scene:1:3: unknown statement 'sphear' (did you mean 'sphere'?)
                      sphear { }
                      ^^^^^^""",
                errors("\t\tsphear { }").get(0).format());
    }

    @Test
    void theExceptionMessageIsEveryFormattedErrorOnePerLine() {
        SceneException e = assertThrows(SceneException.class,
                () -> SceneSources.parse("ambient 2\nbackground 3"));
        assertEquals("""
                test.scene:1:9: ambient must lie in [0, 1], found 2
                    ambient 2
                            ^
                test.scene:2:12: background must lie in [0, 1], found 3
                    background 3
                               ^""", e.getMessage());
    }

    @Test
    void aSceneNestedTooDeeplyIsOneErrorNotAStackOverflow() {
        int levels = 200_000;
        String source = "sphere { center <0, 0, 0> radius 1 material " + "{ kd ".repeat(levels) + "}".repeat(levels) + " }";
        List<SceneError> e = errors(source);
        assertEquals(1, e.size());
        // The sphere's '{' is level 1 and the text before the material's block is 44 characters: the
        // block of level 101 is the 100th "{ kd ", at column 45 + 5 * 99.
        assertEquals("1:540: the scene is nested too deeply to be read: blocks may be nested at most 100 deep, and "
                + "this '{' opens one more", e.get(0).line() + ":" + e.get(0).column() + ": " + e.get(0).message());
    }

    @Test
    void nestingUpToTheLimitIsRead() {
        // 100 levels: the sphere's block and 99 blocks inside it. The error is the material's kd, whose
        // value (a block) starts at column 50, as in the test below.
        String source = "sphere { center <0, 0, 0> radius 1 material " + "{ kd ".repeat(98) + "{ kd 1 }"
                + "}".repeat(98) + " }";
        assertEquals(List.of("1:50: kd must be a number, found a block"), positioned(source));
    }

    @Test
    void deepButReasonableNestingIsAnOrdinaryTypeError() {
        assertEquals(List.of("1:50: kd must be a number, found a block"),
                positioned("sphere { center <0, 0, 0> radius 1 material { kd { kd { kd 1 } } } }"));
    }

    // ------------------------------------------------------------------- a bounded report

    @Test
    void errorsOfOneLineQuoteItOnceWithACaretUnderEach() {
        SceneException e = assertThrows(SceneException.class,
                () -> SceneSources.parse("sphere { center <0, 0, -3>  radius -1  material chrome }\nsphear { }"));
        assertEquals("""
                test.scene:1:36: radius must be positive, found -1
                test.scene:1:49: unknown material 'chrome'
                    sphere { center <0, 0, -3>  radius -1  material chrome }
                                                       ^^           ^^^^^^
                test.scene:2:1: unknown statement 'sphear' (did you mean 'sphere'?)
                    sphear { }
                    ^^^^^^""", e.getMessage());
    }

    @Test
    void aLongLineIsCutToTheColumnsAroundTheError() {
        String line = "ambient 0.5 " + "// " + "x".repeat(300) + "\n" + "a".repeat(200) + " $ " + "b".repeat(200);
        SceneError e = errors(line).stream().filter(x -> x.message().contains("'$'")).findFirst().orElseThrow();
        assertEquals(2, e.line());
        assertEquals(202, e.column());
        // 120 code points from 40 before the column, "..." at each cut end; the caret under the '$'
        assertEquals("test.scene:2:202: unexpected character '$'\n"
                + "    ..." + "a".repeat(39) + " $ " + "b".repeat(78) + "...\n"
                + "    " + " ".repeat(3 + 40) + "^", e.format());
    }

    @Test
    void atMostAHundredErrorsAreListedAndTheOthersCounted() {
        StringBuilder source = new StringBuilder();
        for (int i = 0; i < 250; i++) {
            source.append("ambient 2\n");
        }
        SceneException e = assertThrows(SceneException.class, () -> SceneSources.parse(source.toString()));
        // the first ambient is out of range; each other one is a duplicate and out of range too
        assertEquals(1 + 2 * 249, e.count());
        assertEquals(499, e.errors().size());
        String[] lines = e.getMessage().split("\n");
        assertEquals("... and 399 more errors not listed", lines[lines.length - 1]);
        // The first 100 errors: line 1's one, two on each of lines 2 to 50, the first of line 51; each of
        // those 51 lines quoted once (two lines: the text and the carets).
        assertEquals(100 + 2 * 51, lines.length - 1);
    }

    @Test
    void onlyTheFirstThousandErrorsInFileOrderAreKeptButAllAreCounted() {
        SceneException e = assertThrows(SceneException.class, () -> SceneSources.parse("$ ".repeat(5000)));
        assertEquals(5000, e.count());
        assertEquals(ErrorLog.KEPT, e.errors().size());
        assertEquals(1, e.errors().get(0).column());
        assertEquals(2 * ErrorLog.KEPT - 1, e.errors().get(ErrorLog.KEPT - 1).column());
    }

    @Test
    void aMillionUnexpectedCharactersAreOneError() {
        List<SceneError> e = errors("$".repeat(1_000_000));
        assertEquals(1, e.size());
        assertEquals("unexpected characters '" + "$".repeat(32) + "...' (1000000 of them)", e.get(0).message());
        assertEquals(1_000_000, e.get(0).length());
        // the line cut to its first 120 code points, all of them underlined
        assertEquals(e.get(0).header() + "\n    " + "$".repeat(120) + "...\n    " + "^".repeat(120), e.get(0).format());
    }

    @Test
    void controlCharactersInMessagesAreEscaped() {
        SceneError e = errors("mesh { file \"x.obj\"  shading \"\u001b]0;title\u0007\" }").get(0);
        assertEquals("shading must be \"flat\" or \"smooth\", found \"\\x1b]0;title\\x07\"", e.message());
        assertEquals("    mesh { file \"x.obj\"  shading \"?]0;title?\" }", e.format().split("\n")[1]);
    }

    @Test
    void aVeryLongMessageLosesItsMiddle() {
        SceneError e = errors("x".repeat(10_000) + " { }").get(0);
        assertEquals(SceneError.MAX_MESSAGE, e.message().length());
        assertEquals("unknown statement 'xxxx", e.message().substring(0, 23));
        assertEquals("xxx'", e.message().substring(SceneError.MAX_MESSAGE - 4));
    }

    @Test
    void columnsCountCodePoints() {
        List<SceneError> e = errors("\uD83D\uDE00\uD83D\uDE00 = sphere { center <0, 0, 0>  radius -1 }");
        assertEquals(List.of("1:1: unexpected characters '\uD83D\uDE00\uD83D\uDE00'", "1:4: unexpected character '='",
                        "1:40: radius must be positive, found -1"),
                e.stream().map(x -> x.line() + ":" + x.column() + ": " + x.message()).toList());
        assertEquals(2, e.get(0).length());
    }

    @Test
    void theEndOfAFileWhoseLastLineEndsInABareCarriageReturnIsAtTheEndOfThatLine() {
        // The line's text leaves its '\r' out; the end of the file is just past the text (found by
        // the fuzz test: the column was one past that).
        List<SceneError> e = errors("ambient\r");
        assertEquals(1, e.size());
        assertEquals("test.scene:1:8: expected a value after 'ambient' but found end of file\n"
                + "    ambient\n"
                + "           ^", e.get(0).format());
    }
}
