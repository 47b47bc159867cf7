package raytracer.lang;

import static org.junit.jupiter.api.Assertions.assertThrows;

import java.nio.file.Path;
import java.util.List;
import raytracer.scene.Scene;

/** Parses scene texts written in tests, under the file name {@value #FILE}. */
final class SceneSources {

    static final String FILE = "test.scene";

    private SceneSources() {
    }

    static Scene parse(String source) throws SceneException {
        return SceneParser.parse(source, FILE, Path.of("."));
    }

    /** The errors of a source that must not parse. */
    static List<SceneError> errors(String source) {
        return assertThrows(SceneException.class, () -> parse(source)).errors();
    }

    /** The scene and its warnings. */
    static SceneParser.Result compile(String source) throws SceneException {
        return SceneParser.compile(source, FILE, Path.of("."), raytracer.scene.Frame.STILL);
    }

    /** "LINE:COLUMN: message" of each warning of a source that parses. */
    static List<String> warnings(String source) throws SceneException {
        return compile(source).warnings().stream().map(e -> e.line() + ":" + e.column() + ": " + e.message()).toList();
    }

    /** "LINE:COLUMN: message" of each error, in the order reported. */
    static List<String> positioned(String source) {
        return errors(source).stream().map(e -> e.line() + ":" + e.column() + ": " + e.message()).toList();
    }
}
