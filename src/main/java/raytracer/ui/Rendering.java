package raytracer.ui;

import java.awt.image.BufferedImage;
import java.awt.image.WritableRaster;
import java.util.ArrayList;
import java.util.Collection;
import java.util.List;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.Consumer;
import javax.swing.SwingUtilities;
import raytracer.render.Framebuffer;
import raytracer.render.PreparedScene;
import raytracer.render.RenderJob;
import raytracer.render.RenderStats;
import raytracer.render.Tile;
import raytracer.render.TileListener;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;

/**
 * One render as the window shows it: the scene it renders, the image its tiles are copied into
 * as they finish, the tiles in progress, and its outcome. Render workers call the
 * {@link TileListener} methods: they copy a finished tile's pixels into the image (disjoint
 * regions, so workers never write the same pixels) and queue the tile for repainting; the event
 * thread drains that queue on a timer ({@link #drainChanged}). Nothing here blocks. Thread-safe.
 */
final class Rendering implements TileListener {

    /** The scene rendered, with the window's settings applied. */
    final Scene scene;
    /** The render settings as the scene file gives them, before the window's overrides. */
    final RenderSettings written;
    final PreparedScene prepared;
    final int threads;
    /** ARGB; alpha 0 where no tile has finished yet. */
    final BufferedImage image;

    private final Set<Tile> active = ConcurrentHashMap.newKeySet();
    private final ConcurrentLinkedQueue<Tile> changed = new ConcurrentLinkedQueue<>();
    private final AtomicInteger tilesDone = new AtomicInteger();
    private final Consumer<Rendering> onFinished;
    private volatile int tilesTotal = 1;
    private volatile long startNanos = System.nanoTime();
    private volatile RenderJob job;
    private volatile RenderStats stats;

    /** @param onFinished called on the event thread when the render has ended, however */
    Rendering(Scene scene, RenderSettings written, PreparedScene prepared, int threads,
              Consumer<Rendering> onFinished) {
        this.scene = scene;
        this.written = written;
        this.prepared = prepared;
        this.threads = threads;
        this.onFinished = onFinished;
        this.image = new BufferedImage(scene.settings().width(), scene.settings().height(),
                BufferedImage.TYPE_INT_ARGB);
    }

    void attach(RenderJob job) {
        this.job = job;
    }

    /** The job, or null in the instant before it starts. */
    RenderJob job() {
        return job;
    }

    /** The renderer's framebuffer (linear values), or null before the job starts. */
    Framebuffer framebuffer() {
        RenderJob j = job;
        return j == null ? null : j.framebuffer();
    }

    /** The figures of the ended render, or null while it runs. */
    RenderStats stats() {
        return stats;
    }

    boolean finished() {
        return stats != null;
    }

    int tilesDone() {
        return tilesDone.get();
    }

    int tilesTotal() {
        return tilesTotal;
    }

    long elapsedNanos() {
        RenderStats s = stats;
        return s != null ? s.nanos() : System.nanoTime() - startNanos;
    }

    /** Whether pixel (x, y) belongs to a finished tile. */
    boolean rendered(int x, int y) {
        return (image.getRGB(x, y) >>> 24) != 0;
    }

    /** A snapshot of the tiles being rendered. */
    Collection<Tile> activeTiles() {
        return List.copyOf(active);
    }

    /** Takes the tiles that started or finished since the last call. */
    List<Tile> drainChanged() {
        List<Tile> out = new ArrayList<>();
        for (Tile t; (t = changed.poll()) != null; ) {
            out.add(t);
        }
        return out;
    }

    @Override
    public void renderStarted(int width, int height, int tiles) {
        tilesTotal = Math.max(1, tiles);
        startNanos = System.nanoTime();
    }

    @Override
    public void tileStarted(Tile tile) {
        active.add(tile);
        changed.add(tile);
    }

    @Override
    public void tileFinished(Tile tile, Framebuffer fb) {
        int w = tile.width(), h = tile.height();
        int[] argb = new int[w * h];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                argb[y * w + x] = 0xFF000000 | fb.rgb8(tile.x() + x, tile.y() + y);
            }
        }
        WritableRaster raster = image.getRaster();
        raster.setDataElements(tile.x(), tile.y(), w, h, argb);
        tilesDone.incrementAndGet();
        active.remove(tile);
        changed.add(tile);
    }

    @Override
    public void renderFinished(RenderStats s) {
        stats = s;
        // tiles cut short by a cancel never finish: drop their marks
        changed.addAll(active);
        active.clear();
        SwingUtilities.invokeLater(() -> onFinished.accept(this));
    }
}
