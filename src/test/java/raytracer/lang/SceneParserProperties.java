package raytracer.lang;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;

/**
 * Whatever the text, parsing either builds a scene or throws a SceneException whose errors are
 * in file order, point inside the text, and are never an internal error: checked on random edits
 * of the specification's example scene.
 */
class SceneParserProperties {

    private static final String EXAMPLE = read("src/test/resources/raytracer/lang/spec-example.scene");

    /** Fragments an edit inserts: pieces of the language and characters it does not use. */
    private static final List<String> PIECES = List.of(
            "{", "}", "<", ">", "(", ")", ",", "0", "-1", "1e400", ".5", "#ff0000", "rgb", "\"", "/*", "*/", "//",
            "\n", "\t", " ", "sphere", "material", "chrome", "radius", "x", "$", "=", "\u0000", "é");

    private static String read(String path) {
        try {
            return Files.readString(Path.of(path));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** One edit: delete a range, or insert a piece, at a random place. */
    private record Edit(int at, int delete, String insert) {
        String applyTo(String s) {
            int a = Math.min(at, s.length());
            int b = Math.min(s.length(), a + delete);
            return s.substring(0, a) + insert + s.substring(b);
        }
    }

    @Provide
    Arbitrary<List<Edit>> edits() {
        Arbitrary<Edit> edit = Combinators.combine(
                Arbitraries.integers().between(0, EXAMPLE.length()),
                Arbitraries.integers().between(0, 12),
                Arbitraries.oneOf(Arbitraries.just(""), Arbitraries.of(PIECES))).as(Edit::new);
        return edit.list().ofMinSize(1).ofMaxSize(6);
    }

    @Property(tries = 400)
    void anyTextGivesASceneOrPositionedErrorsInFileOrder(@ForAll("edits") List<Edit> edits) {
        String source = EXAMPLE;
        for (Edit e : edits) {
            source = e.applyTo(source);
        }
        int lines = source.split("\n", -1).length;
        try {
            SceneSources.parse(source);
        } catch (SceneException e) {
            List<SceneError> errors = e.errors();
            assertFalse(errors.isEmpty());
            for (int i = 0; i < errors.size(); i++) {
                SceneError err = errors.get(i);
                assertFalse(err.message().startsWith("internal error"), err::format);
                assertTrue(err.line() >= 1 && err.line() <= lines, err::format);
                assertTrue(err.column() >= 1 && err.column() <= err.sourceLine().length() + 1, err::format);
                assertTrue(err.length() >= 1, err::format);
                if (i > 0) {
                    SceneError prev = errors.get(i - 1);
                    assertTrue(prev.line() < err.line() || prev.line() == err.line() && prev.column() <= err.column(),
                            () -> "out of order:\n" + prev.format() + "\n" + err.format());
                }
            }
        }
    }
}
