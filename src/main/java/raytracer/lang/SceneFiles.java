package raytracer.lang;

import java.nio.file.Path;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;
import raytracer.input.InputException;
import raytracer.input.InputFiles;

/**
 * Where the files a scene names (meshes, and whatever else the language reads) come from: the
 * folder of the scene file on this machine, or data brought along with the scene's text, so that
 * a scene can be built on a machine that has none of its files. A name is the text the scene
 * writes, resolved against the scene's folder (an absolute name stands for itself); what is read
 * is the file's data, gunzipped when the name ends in {@code .gz}.
 */
public interface SceneFiles {

    /**
     * The data of the file the scene calls {@code name}, at most {@code limit} bytes of it.
     *
     * @throws InputException                     if there is no such file or it cannot be read
     * @throws java.nio.file.InvalidPathException if {@code name} is no valid path here
     */
    byte[] read(String name, InputFiles.Limit limit) throws InputException;

    /** The files of folder {@code dir} on this machine, read through {@code inputs} (kind and size checked, recorded). */
    static SceneFiles folder(Path dir, InputFiles inputs) {
        return (name, limit) -> {
            Path file = dir.resolve(name);
            return name.endsWith(".gz") ? inputs.readGunzipped(file, limit) : inputs.readBytes(file, limit);
        };
    }

    /** The given files' data, by the names the scene uses; any other name is no such file. */
    static SceneFiles of(Map<String, byte[]> files) {
        Map<String, byte[]> copy = Map.copyOf(files);
        return (name, limit) -> {
            byte[] b = copy.get(name);
            if (b == null) {
                throw new InputException(InputException.Kind.NOT_FOUND, "no such file");
            }
            if (b.length > limit.bytes()) {
                throw new InputException(InputException.Kind.TOO_LARGE, "it is " + InputFiles.size(b.length)
                        + ", more than the " + InputFiles.size(limit.bytes()) + " " + limit.what() + " may have");
            }
            return b.clone();
        };
    }

    /**
     * Files read through {@code source} and kept, by name, in the order first read: what a scene
     * needs to be built elsewhere ({@link #of}). Thread-safe.
     */
    final class Recording implements SceneFiles {
        private final SceneFiles source;
        private final Map<String, byte[]> read = new LinkedHashMap<>();

        public Recording(SceneFiles source) {
            this.source = source;
        }

        @Override
        public synchronized byte[] read(String name, InputFiles.Limit limit) throws InputException {
            byte[] b = read.get(name);
            if (b == null) {
                b = source.read(name, limit);
                read.put(name, b);
            }
            return b.clone();
        }

        /** The files read so far. */
        public synchronized Map<String, byte[]> files() {
            return Collections.unmodifiableMap(new LinkedHashMap<>(read));
        }
    }
}
