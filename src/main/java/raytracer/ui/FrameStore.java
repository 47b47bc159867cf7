package raytracer.ui;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.BitSet;
import java.util.Collections;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import raytracer.scene.Animation;

/**
 * The frames of an animation that the window has rendered, kept to be shown again, played and
 * exported: all of one scene text with one set of settings (its {@link Key}). A render of another
 * text or other settings starts the store over, so that the frames kept are always frames of one
 * animation. Each frame is the finished {@link Rendering}, with its scene let go of once it is no
 * longer shown (see {@link Rendering#letGoOfScene}). Used on the event thread.
 */
final class FrameStore {

    /**
     * What the frames are rendered from: the text, under its file's name and folder (the files it
     * names are read from there), the window's settings, and whether coverage is measured. The
     * threads do not change a pixel, so they are left out.
     */
    record Key(String source, String fileName, Path baseDir, WindowSettings settings, boolean coverage) {
        Key {
            settings = settings.withThreads(0);
        }
    }

    private Key key;
    private Animation animation = Animation.STILL;
    private final TreeMap<Integer, Rendering> frames = new TreeMap<>();

    /** The key of the frames kept, or null when there are none. */
    Key key() {
        return key;
    }

    /** The animation the frames are of (how many there are, how fast they play). */
    Animation animation() {
        return animation;
    }

    /** Whether the frames kept are rendered from {@code k} (false when there are none). */
    boolean matches(Key k) {
        return key != null && key.equals(k);
    }

    /** Starts over for the frames of {@code k}, an animation {@code a}: the frames kept go. */
    void reset(Key k, Animation a) {
        frames.clear();
        key = k;
        animation = a;
    }

    /** Lets go of every frame. */
    void clear() {
        frames.clear();
        key = null;
        animation = Animation.STILL;
    }

    /** Keeps {@code r} as its frame, in place of one kept before. */
    void put(Rendering r) {
        if (key == null) {
            throw new IllegalStateException("no animation to keep frames of");
        }
        frames.put(r.frame.number(), r);
    }

    /** Frame {@code n} (from 1), or null when it is not kept. */
    Rendering get(int n) {
        return frames.get(n);
    }

    boolean has(int n) {
        return frames.containsKey(n);
    }

    boolean isEmpty() {
        return frames.isEmpty();
    }

    int count() {
        return frames.size();
    }

    /** Whether {@code r} is one of the frames kept. */
    boolean contains(Rendering r) {
        return r != null && frames.get(r.frame.number()) == r;
    }

    /** The numbers of the frames kept (bit n for frame n). */
    BitSet numbers() {
        BitSet b = new BitSet();
        frames.keySet().forEach(b::set);
        return b;
    }

    /** The frames kept, in the order of their numbers. */
    List<Rendering> inOrder() {
        return new ArrayList<>(frames.values());
    }

    /** The frames from 1 to {@code count} that are not kept, in order. */
    List<Integer> missing(int count) {
        List<Integer> out = new ArrayList<>();
        for (int k = 1; k <= count; k++) {
            if (!frames.containsKey(k)) {
                out.add(k);
            }
        }
        return out;
    }

    /**
     * The frame kept that comes after {@code n}, going round to the first after the last, or -1
     * when none is kept.
     */
    int next(int n) {
        if (frames.isEmpty()) {
            return -1;
        }
        Integer k = frames.higherKey(n);
        return k != null ? k : frames.firstKey();
    }

    /** The first frame kept, or -1. */
    int first() {
        return frames.isEmpty() ? -1 : frames.firstKey();
    }

    /** Bytes the frames hold (their images and framebuffers). */
    long bytes() {
        long b = 0;
        for (Rendering r : frames.values()) {
            b += r.bytes();
        }
        return b;
    }

    /** The display images of the frames, compared by identity. */
    Set<BufferedImage> images() {
        Set<BufferedImage> s = Collections.newSetFromMap(new IdentityHashMap<>());
        for (Rendering r : frames.values()) {
            s.add(r.image);
        }
        return s;
    }

    /** For tests: the frames by number. */
    Map<Integer, Rendering> asMap() {
        return Collections.unmodifiableMap(frames);
    }
}
