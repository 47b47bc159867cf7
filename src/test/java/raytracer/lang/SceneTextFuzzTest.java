package raytracer.lang;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.code_intelligence.jazzer.junit.DictionaryEntries;
import com.code_intelligence.jazzer.junit.FuzzTest;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import raytracer.input.HostileCorpus;
import raytracer.input.InputFiles;
import raytracer.input.LinearWork;
import raytracer.input.Printable;
import raytracer.scene.Frame;

/**
 * Fuzzes the scene parser with Jazzer, coverage-guided, from the hostile-input corpus
 * ({@code src/test/resources/hostile}) and the language's words. The oracle: every text ends in a
 * scene or in scene errors, never another exception; the errors are positioned inside the text,
 * in file order, never an "internal error", their messages free of control characters and
 * short; the report is bounded; and the work is linear in the size of the text
 * ({@link LinearWork}).
 *
 * <p>{@code mvn test} fuzzes for a fixed short time in an execution of its own; see
 * docs/reliability.md for a longer run. Run alone in an IDE (no {@code JAZZER_FUZZ}), it checks
 * the corpus only.
 */
class SceneTextFuzzTest {

    /** Meshes a fuzzed scene can name (all-forms.obj, tiny.obj.gz, bad-number.obj ...). */
    private static final Path FIXTURES = Path.of("src/test/resources/obj");
    private static final String FILE = "fuzz.scene";

    /**
     * The most characters a report may have: 100 errors of a 240-code-point message and a
     * 120-code-point excerpt, and 120 lines of chains (then two per error) of at most 242.
     */
    static final int MAX_REPORT = 128 * 1024;

    /**
     * The limits of running a fuzzed scene: far below the program's (a loop of ten million
     * spheres runs for a minute, which a fuzzer must not wait for), so that every input is read in
     * milliseconds; the program's limits themselves are tested in ProgramTest and LimitsTest.
     */
    static final SceneBuilder.Limits LIMITS = new SceneBuilder.Limits(10_000, 200_000, 10_000);

    /**
     * The limits of the check of linear work: no loop iteration or macro call. A loop multiplies
     * the work of its body by design (ten copies of a loop nested in the one before run 10^10
     * times, bounded by {@link #LIMITS}); what must be linear in the text is reading it and running
     * the code that does not repeat. That check also reads no file: a mesh's work is in proportion
     * to the mesh, not to the text that names it (the OBJ reader has its own fuzz test).
     */
    static final SceneBuilder.Limits STRAIGHT_LINE = new SceneBuilder.Limits(0, 200_000, 10_000);

    static Stream<Arguments> corpus() {
        return HostileCorpus.files(".scene").map(p -> Arguments.of((Object) read(p)));
    }

    @MethodSource("corpus")
    @DictionaryEntries({"sphere", "plane", "triangle", "mesh", "material", "light", "directional", "camera",
        "image", "render", "ambient", "background", "center", "radius", "file", "shading", "\"smooth\"",
        "\"all-forms.obj\"", "\"tiny.obj.gz\"", "\"bad-number.obj\"", "rgb(", "<0, 0, 0>", "<1, 2, 3>", "{", "}",
        "/*", "*/", "//", "#ff0000", "1e400", "scale", "rotate", "translate", "vertices", "normal", "point",
        "color", "kd", "ks", "n", "width", "height", "depth", "samples", "adaptive", "max_samples", "cutoff",
        "\"auto\"", "fov", "distance", "position", "look_at", "up", "direction", "intensity", "\u001b[2J",
        "\uD83D\uDE00", "\uFEFF", "NaN", "let", "include", "for", "in", "..", "step", "if", "else", "macro",
        "and", "or", "not", "==", "<=", "^", "sin(", "max(", "clock", "frame", "pi", "\"fuzz.scene\"",
        "include \"all-forms.obj\"", ".x", "m(", "m(1, 2)", "macro m(a, b) {", "for i in 0 .. 9 {", "let a = ",
        "light point", "light area", "samples <2, 2>", "kt", "ior"})
    @FuzzTest(maxDuration = "15s")
    void anyTextEndsInASceneOrInBoundedSceneErrors(byte[] data) {
        check(new String(data, StandardCharsets.UTF_8), LIMITS);
        if ((Arrays.hashCode(data) & 7) == 0) { // one input in eight: the check reads it twice more
            LinearWork.assertLinear(b -> check(new String(b, StandardCharsets.UTF_8), STRAIGHT_LINE, NO_FILES), data);
        }
    }

    /** Parses {@code text}; returns normally if it is a scene or a well-formed set of scene errors. */
    static void check(String text) {
        check(text, LIMITS);
    }

    /** No file at all: every name is "no such file". */
    static final SceneFiles NO_FILES = SceneFiles.of(java.util.Map.of());

    /**
     * Parses {@code text} within {@code limits}, its files (meshes, includes) read from the OBJ
     * fixtures; returns normally if it is a scene or a well-formed set of scene errors.
     */
    static void check(String text, SceneBuilder.Limits limits) {
        check(text, limits, SceneFiles.folder(FIXTURES, new InputFiles()));
    }

    /** {@link #check(String, SceneBuilder.Limits)} with the files {@code files}. */
    static void check(String text, SceneBuilder.Limits limits, SceneFiles files) {
        try {
            SceneParser.compile(text, FILE, files, Frame.STILL, limits);
        } catch (SceneException e) {
            checkErrors(text, e);
        }
    }

    static void checkErrors(String text, SceneException e) {
        List<SceneError> errors = e.errors();
        assertFalse(errors.isEmpty());
        assertTrue(e.count() >= errors.size());
        assertTrue(errors.size() <= ErrorLog.KEPT);
        int lines = 1 + (int) text.chars().filter(c -> c == '\n').count();
        SceneError previous = null;
        for (SceneError err : errors) {
            assertTrue(err.chainLines().size() <= SceneError.MAX_CHAIN_SHOWN, err::format);
            assertFalse(err.message().startsWith("internal error"), err::format);
            assertTrue(err.message().codePoints().noneMatch(Printable::isUnsafe), err::message);
            assertTrue(err.message().codePointCount(0, err.message().length()) <= SceneError.MAX_MESSAGE, err::message);
            assertTrue(err.line() >= 1 && (err.line() <= lines || !err.file().equals(FILE)), err::format);
            assertTrue(err.length() >= 1, err::format);
            if (err.sourceLine() != null) {
                String line = err.sourceLine();
                assertTrue(err.column() >= 1 && err.column() <= line.codePointCount(0, line.length()) + 1, err::format);
            }
            // Errors of the scene file's own text are in file order; one in an included file or a macro
            // body is listed at the statement that led to it (see ErrorLog).
            if (err.chain().isEmpty() && err.file().equals(FILE)) {
                if (previous != null) {
                    SceneError p = previous;
                    assertTrue(p.line() < err.line() || p.line() == err.line() && p.column() <= err.column(),
                            () -> "out of order:\n" + p.format() + "\n" + err.format());
                }
                previous = err;
            }
        }
        int[] size = {0};
        try {
            ErrorReport.write(e, new Appendable() {
                @Override
                public Appendable append(CharSequence s) {
                    size[0] += s.length();
                    return this;
                }

                @Override
                public Appendable append(CharSequence s, int start, int end) {
                    size[0] += end - start;
                    return this;
                }

                @Override
                public Appendable append(char c) {
                    size[0]++;
                    return this;
                }
            });
        } catch (IOException impossible) {
            throw new UncheckedIOException(impossible);
        }
        assertTrue(size[0] <= MAX_REPORT, () -> "a report of " + size[0] + " characters");
    }

    private static byte[] read(Path p) {
        try {
            return Files.readAllBytes(p);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
