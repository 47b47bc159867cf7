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
import raytracer.input.LinearWork;
import raytracer.input.Printable;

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

    /** The most characters a report may have: 100 errors of a 240-code-point message and a 120-code-point excerpt. */
    static final int MAX_REPORT = 128 * 1024;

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
        "\uD83D\uDE00", "\uFEFF", "NaN"})
    @FuzzTest(maxDuration = "15s")
    void anyTextEndsInASceneOrInBoundedSceneErrors(byte[] data) {
        check(new String(data, StandardCharsets.UTF_8));
        if ((Arrays.hashCode(data) & 7) == 0) { // one input in eight: the check reads it twice more
            LinearWork.assertLinear(b -> check(new String(b, StandardCharsets.UTF_8)), data);
        }
    }

    /** Parses {@code text}; returns normally if it is a scene or a well-formed set of scene errors. */
    static void check(String text) {
        try {
            SceneParser.parse(text, FILE, FIXTURES);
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
            assertFalse(err.message().startsWith("internal error"), err::format);
            assertTrue(err.message().codePoints().noneMatch(Printable::isUnsafe), err::message);
            assertTrue(err.message().codePointCount(0, err.message().length()) <= SceneError.MAX_MESSAGE, err::message);
            assertTrue(err.line() >= 1 && err.line() <= lines, err::format);
            assertTrue(err.length() >= 1, err::format);
            if (err.sourceLine() != null) {
                String line = err.sourceLine();
                assertTrue(err.column() >= 1 && err.column() <= line.codePointCount(0, line.length()) + 1, err::format);
            }
            if (previous != null) {
                SceneError p = previous;
                assertTrue(p.line() < err.line() || p.line() == err.line() && p.column() <= err.column(),
                        () -> "out of order:\n" + p.format() + "\n" + err.format());
            }
            previous = err;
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
