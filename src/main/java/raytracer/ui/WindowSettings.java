package raytracer.ui;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.OptionalInt;
import java.util.prefs.Preferences;
import raytracer.render.Renderer;
import raytracer.scene.RenderSettings;

/**
 * The user's render settings: an optional override of each {@link Setting} of the scene file,
 * and the number of worker threads (0: one per core). Immutable; loaded from and saved to a
 * {@link Preferences} node so that they are remembered between runs.
 */
final class WindowSettings {

    static final WindowSettings DEFAULT = new WindowSettings(Map.of(), 0);

    private static final String THREADS_KEY = "threads";
    private static final int MAX_THREADS = 256;

    private final Map<Setting, Integer> overrides;
    private final int threads;

    WindowSettings(Map<Setting, Integer> overrides, int threads) {
        Map<Setting, Integer> copy = new LinkedHashMap<>();
        for (Setting s : Setting.SCENE_SETTINGS) {
            Integer v = overrides.get(s);
            if (v != null) {
                if (v < s.min() || v > s.max()) {
                    throw new IllegalArgumentException(s.label() + " must lie in [" + s.min() + ", " + s.max() + "]: " + v);
                }
                copy.put(s, v);
            }
        }
        if (threads < 0 || threads > MAX_THREADS) {
            throw new IllegalArgumentException("threads must lie in [0, " + MAX_THREADS + "]: " + threads);
        }
        this.overrides = Map.copyOf(copy);
        this.threads = threads;
    }

    /** The override of {@code s}, or empty when the scene's value is used. */
    OptionalInt override(Setting s) {
        Integer v = overrides.get(s);
        return v == null ? OptionalInt.empty() : OptionalInt.of(v);
    }

    WindowSettings with(Setting s, OptionalInt value) {
        Map<Setting, Integer> m = new LinkedHashMap<>(overrides);
        if (value.isPresent()) {
            m.put(s, value.getAsInt());
        } else {
            m.remove(s);
        }
        return new WindowSettings(m, threads);
    }

    /** Threads as set: 0 means one per core. */
    int threadsSetting() {
        return threads;
    }

    WindowSettings withThreads(int n) {
        return new WindowSettings(overrides, n);
    }

    /** Worker threads to use. */
    int threads() {
        return threads > 0 ? threads : Renderer.defaultThreads();
    }

    /** The scene's settings with the overrides applied. */
    RenderSettings applyTo(RenderSettings scene) {
        RenderSettings r = scene;
        for (Map.Entry<Setting, Integer> e : overrides.entrySet()) {
            r = e.getKey().apply().apply(r, e.getValue());
        }
        return r;
    }

    /** Reads the settings; a missing or invalid entry counts as unset. */
    static WindowSettings load(Preferences node) {
        Map<Setting, Integer> m = new LinkedHashMap<>();
        for (Setting s : Setting.SCENE_SETTINGS) {
            int v = node.getInt(s.key(), Integer.MIN_VALUE);
            if (v >= s.min() && v <= s.max()) {
                m.put(s, v);
            }
        }
        int t = node.getInt(THREADS_KEY, 0);
        return new WindowSettings(m, t >= 0 && t <= MAX_THREADS ? t : 0);
    }

    void save(Preferences node) {
        for (Setting s : Setting.SCENE_SETTINGS) {
            Integer v = overrides.get(s);
            if (v == null) {
                node.remove(s.key());
            } else {
                node.putInt(s.key(), v);
            }
        }
        node.putInt(THREADS_KEY, threads);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof WindowSettings w && w.overrides.equals(overrides) && w.threads == threads;
    }

    @Override
    public int hashCode() {
        return overrides.hashCode() * 31 + threads;
    }

    @Override
    public String toString() {
        return "WindowSettings" + overrides + ", threads " + threads;
    }
}
