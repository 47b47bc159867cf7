package raytracer.ui;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.prefs.Preferences;

/**
 * The scene files opened most recently, newest first, kept in a preferences node. Used on the
 * event thread only.
 */
final class RecentFiles {

    static final int MAX = 10;
    private static final String KEY = "recent.";

    private final Preferences node;

    RecentFiles(Preferences node) {
        this.node = node;
    }

    List<Path> list() {
        List<Path> out = new ArrayList<>();
        for (int i = 0; i < MAX; i++) {
            String p = node.get(KEY + i, null);
            if (p != null && !p.isBlank()) {
                out.add(Path.of(p));
            }
        }
        return out;
    }

    /** Puts {@code file} first, removing an older entry for it. */
    void add(Path file) {
        Path f = file.toAbsolutePath().normalize();
        List<Path> l = list();
        l.remove(f);
        l.add(0, f);
        store(l);
    }

    void remove(Path file) {
        List<Path> l = list();
        l.remove(file.toAbsolutePath().normalize());
        store(l);
    }

    void clear() {
        store(List.of());
    }

    private void store(List<Path> l) {
        for (int i = 0; i < MAX; i++) {
            if (i < l.size()) {
                node.put(KEY + i, l.get(i).toString());
            } else {
                node.remove(KEY + i);
            }
        }
    }
}
