package raytracer.lang;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import raytracer.input.LinearWork;

/**
 * The inputs the fuzz test found ({@code src/test/resources/raytracer/lang/fuzz-findings}), kept
 * as regression tests of its own checks: each ends in a scene or in well-formed errors, and some
 * cost more work than their size ({@link LinearWork}); and the cases behind them: a chain of
 * operators, blocks and expressions nested deeply.
 */
class FuzzFindingsTest {

    private static final Path FUZZ_INPUTS = Path.of("src/test/resources/raytracer/lang/fuzz-findings");

    /** Reads a text as the fuzz test's check of linear work does (no loop runs). */
    private static void read(byte[] data) {
        SceneTextFuzzTest.check(new String(data, StandardCharsets.UTF_8), SceneTextFuzzTest.STRAIGHT_LINE,
                SceneTextFuzzTest.NO_FILES);
    }

    private static byte[] finding(String name) {
        try {
            return Files.readAllBytes(FUZZ_INPUTS.resolve(name));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    @Test
    void everyFindingEndsInASceneOrInWellFormedErrors() throws IOException {
        try (var files = Files.list(FUZZ_INPUTS)) {
            for (Path f : files.sorted().toList()) {
                SceneTextFuzzTest.check(new String(Files.readAllBytes(f), StandardCharsets.UTF_8));
            }
        }
    }

    /** An {@code if} whose body the parser's recovery left empty (no '{' where one was expected): nothing to run. */
    @Test
    void aBodyLeftEmptyByASyntaxErrorRunsNothing() {
        // (before, a NullPointerException, reported as an internal error)
        SceneTextFuzzTest.check(new String(finding("empty-body.bin"), StandardCharsets.UTF_8));
    }

    /**
     * {@code mEsfi {h ?e "out-<0, 0, -3>  radi} repeated: blocks opened and never closed, in which
     * each {@code out - <0, 0, -3>} made the prediction of the operator loop follow both ways
     * (one more operand, or the end of the value and a signed next value) to the end of the file.
     */
    @Test
    void unclosedBlocksFullOfValuesAreReadInLinearWork() {
        LinearWork.assertLinear(FuzzFindingsTest::read, finding("unclosed-blocks.bin"));
    }

    /** A mesh file name, a loop and runs of {@code <}: vectors opened inside one another. */
    @Test
    void runsOfOpenedVectorsAreReadInLinearWork() {
        LinearWork.assertLinear(FuzzFindingsTest::read, finding("opened-vectors.bin"));
    }

    /**
     * A mesh whose file name string is not closed, a call in its block, and a loop left open:
     * copies of it nest loops inside one another (10^31 iterations), which the limits stop; the
     * text itself is read in linear work.
     */
    @Test
    void nestedLoopsLeftOpenAreReadInLinearWork() {
        LinearWork.assertLinear(FuzzFindingsTest::read, finding("open-loops.bin"));
        // and run within the fuzz test's limits, they end at once in errors
        SceneTextFuzzTest.check(new String(finding("open-loops.bin"), StandardCharsets.UTF_8).repeat(31));
    }

    /**
     * Copies of a text whose strings, split across the copies, make {@code mesh} statements that
     * read a mesh of the fixtures: work in proportion to the mesh, not to the text, so the check
     * reads no file.
     */
    @Test
    void meshStatementsMadeByRepeatingATextAreReadInLinearWork() {
        LinearWork.assertLinear(FuzzFindingsTest::read, finding("mesh-names.bin"));
    }

    /**
     * {@code mesh} statements naming files that cannot be read, with names of invalid UTF-8
     * (each byte a replacement character), repeated: each error is reported once.
     */
    @Test
    void meshFilesThatCannotBeReadAreReportedInLinearWork() {
        LinearWork.assertLinear(FuzzFindingsTest::read, finding("mesh-files.bin"));
    }

    /** The work of reading {@code let a = 1 + 1 + ... + 1} with {@code n} operators. */
    private static long chain(int n) {
        byte[] text = ("let a = 1" + " + 1".repeat(n) + "\nsphere { center <0, 0, 0>  radius a }\n")
                .getBytes(StandardCharsets.UTF_8);
        LinearWork.allocated(FuzzFindingsTest::read, text); // classes loaded, caches warm
        return LinearWork.allocated(b -> {
            try {
                SceneParser.parse(new String(b, StandardCharsets.UTF_8), "chain.scene", Path.of("."));
            } catch (SceneException e) {
                throw new AssertionError(e.getMessage());
            }
        }, text);
    }

    @Test
    void aLongChainOfOperatorsIsReadInWorkInProportionToItsLength() {
        long small = chain(2_000), large = chain(16_000);
        if (small < 0) {
            return; // no allocation counter in this JVM
        }
        // 8 times the operators: at most 2 x 8 times the work (each operator was once a prediction
        // that read to the end of the chain: 64 times the work)
        assertTrue(large < 16 * small, () -> "2,000 operators: " + small + " bytes, 16,000: " + large);
    }

    @Test
    void aChainOfAHundredThousandOperatorsIsEvaluatedWithoutRecursion() throws Exception {
        raytracer.scene.Scene s = SceneParser.parse("let a = 0" + " + 1".repeat(100_000) + "\nlet b = a / 100000"
                + " * 1".repeat(100_000) + "\nif a > 0" + " and a > 0".repeat(100_000) + " {\n"
                + "sphere { center <0, 0, 0>  radius b }\n}\n", "chain.scene", Path.of("."));
        assertEquals(1.0, ((raytracer.geometry.Sphere) s.objects().get(0).shape()).radius());
    }

    @Test
    void expressionsNestedMoreThanAHundredDeepAreAnErrorAtTheOneTooMany() throws Exception {
        // 100 levels: the outer expression and 99 parentheses inside it, (((...(1)...)))
        String ok = "sphere { center <0, 0, 0>  radius " + "(".repeat(99) + "1" + ")".repeat(99) + " }";
        assertEquals(1, SceneParser.parse(ok, "t.scene", Path.of(".")).objects().size());
        String deep = "sphere { center <0, 0, 0>  radius " + "(".repeat(100) + "1" + ")".repeat(100) + " }";
        List<SceneError> e = assertThrows(SceneException.class, () -> SceneParser.parse(deep, "t.scene", Path.of(".")))
                .errors();
        assertEquals(List.of("1:135: the expression is nested too deeply to be read: expressions may be nested at most 100"
                + " deep (parentheses, vectors, signs, ^ and calls inside one another)"),
                e.stream().map(x -> x.line() + ":" + x.column() + ": " + x.message()).toList());
        // the radius's value is the first expression, each '(' opens one more: the 101st is the 1 in
        // the 100 parentheses. "sphere { center <0, 0, 0>  radius " is 34 characters, then 100 '('.
        assertEquals(34 + 100 + 1, e.get(0).column());
        // a right-leaning chain (^ groups to the right) and signs nest too
        assertThrows(SceneException.class, () -> SceneParser.parse("let a = 1" + " ^ 1".repeat(200), "t.scene",
                Path.of(".")));
        assertThrows(SceneException.class, () -> SceneParser.parse("let a = " + "-".repeat(200) + "1", "t.scene",
                Path.of(".")));
    }
}
