package raytracer.lang;

import java.nio.file.Path;
import java.util.Map;
import raytracer.input.InputFiles;
import raytracer.scene.Frame;
import raytracer.scene.Scene;

/**
 * A scene file's text and the files it names, from which any frame of it is built. Read from a
 * file, it reads the files it names from the scene's folder when first needed and keeps their
 * bytes ({@link #files()}), so that {@link #of} can build the same frames on a machine that has
 * none of them. Thread-safe.
 */
public final class SceneSource implements FrameScenes {

    private final String text;
    private final String fileName;
    private final SceneFiles.Recording files;

    private SceneSource(String text, String fileName, SceneFiles.Recording files) {
        this.text = text;
        this.fileName = fileName;
        this.files = files;
    }

    /**
     * The scene file {@code file}; the files it names are read from its folder.
     *
     * @throws SceneException if it cannot be read (one error at 1:1)
     */
    public static SceneSource read(Path file) throws SceneException {
        InputFiles inputs = new InputFiles();
        String text = SceneParser.read(file, inputs);
        SceneFiles.Recording recording = new SceneFiles.Recording(SceneFiles.folder(SceneParser.folderOf(file), inputs));
        return new SceneSource(text, file.toString(), recording);
    }

    /** A scene written in {@code text}, reported as {@code fileName}, whose named files are {@code files}. */
    public static SceneSource of(String text, String fileName, Map<String, byte[]> files) {
        SceneFiles.Recording recording = new SceneFiles.Recording(SceneFiles.of(files));
        return new SceneSource(text, fileName, recording);
    }

    @Override
    public Scene scene(Frame frame) throws SceneException {
        return SceneParser.parse(text, fileName, files, frame);
    }

    public String text() {
        return text;
    }

    public String fileName() {
        return fileName;
    }

    /**
     * The files the frames built so far have read, by the names the scene gives them: build every
     * frame that will be rendered elsewhere first.
     */
    public Map<String, byte[]> files() {
        return files.files();
    }
}
