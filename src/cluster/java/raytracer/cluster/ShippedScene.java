package raytracer.cluster;

import java.io.Serializable;
import java.util.HashMap;
import java.util.Map;
import raytracer.lang.FrameScenes;
import raytracer.lang.SceneException;
import raytracer.lang.SceneSource;
import raytracer.scene.Frame;
import raytracer.scene.Scene;

/**
 * A scene file as it travels to the executors: its text and the bytes of every file it names
 * (meshes), by the names the scene gives them, so that an executor builds any frame without a
 * shared file system. Immutable once made.
 */
public final class ShippedScene implements FrameScenes, Serializable {

    private static final long serialVersionUID = 1L;

    private final String text;
    private final String fileName;
    private final HashMap<String, byte[]> files;
    private transient SceneSource source;

    /** The scene of {@code source} with the files its frames have read so far: build them all first. */
    public ShippedScene(SceneSource source) {
        this(source.text(), source.fileName(), source.files());
    }

    public ShippedScene(String text, String fileName, Map<String, byte[]> files) {
        this.text = text;
        this.fileName = fileName;
        this.files = new HashMap<>(files);
    }

    @Override
    public Scene scene(Frame frame) throws SceneException {
        SceneSource s;
        synchronized (this) {
            if (source == null) {
                source = SceneSource.of(text, fileName, files);
            }
            s = source;
        }
        return s.scene(frame);
    }

    /** Bytes that travel: the text (as UTF-16 in memory, about its length in UTF-8 on the wire) and the files. */
    public long bytes() {
        long n = text.length();
        for (byte[] b : files.values()) {
            n += b.length;
        }
        return n;
    }

    public int fileCount() {
        return files.size();
    }
}
