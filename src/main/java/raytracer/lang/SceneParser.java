package raytracer.lang;

import java.nio.file.Path;
import raytracer.scene.Scene;

/**
 * Reads scene files. Stateless; safe to call from any thread.
 */
public final class SceneParser {

    private SceneParser() {
    }

    /**
     * Reads and builds the scene in {@code file}. Relative paths inside it (meshes) are resolved
     * against the file's folder.
     *
     * @throws SceneException with every error found; an unreadable file is one error at 1:1
     */
    public static Scene parse(Path file) throws SceneException {
        throw new UnsupportedOperationException("not yet written");
    }

    /**
     * Builds the scene written in {@code source}.
     *
     * @param fileName the name errors are reported under
     * @param baseDir  folder against which relative paths are resolved
     */
    public static Scene parse(String source, String fileName, Path baseDir) throws SceneException {
        throw new UnsupportedOperationException("not yet written");
    }
}
