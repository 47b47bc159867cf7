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
import raytracer.math.Rgb;
import raytracer.render.Framebuffer;
import raytracer.render.Region;
import raytracer.render.TileOrder;
import raytracer.render.PreparedScene;
import raytracer.render.RenderJob;
import raytracer.render.RenderStats;
import raytracer.render.Tile;
import raytracer.render.TileListener;
import raytracer.scene.Frame;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;

/**
 * One render as the window shows it: the scene it renders, the image its tiles are copied into
 * as they finish, the tiles in progress, and its outcome. Render workers call the
 * {@link TileListener} methods: they copy a finished tile's pixels into the image (disjoint
 * regions, so workers never write the same pixels) and queue the tile for repainting; the event
 * thread drains that queue on a timer ({@link #drainChanged}), the queue handing the pixels over
 * safely. Nothing here blocks. Thread-safe.
 */
final class Rendering implements TileListener {

    /**
     * The scene rendered, with the window's settings applied, and its prepared form: null once
     * let go ({@link #letGoOfScene}), for a frame kept among many.
     */
    private volatile Scene scene;
    private volatile PreparedScene prepared;
    /** The settings of the scene rendered (the window's applied). */
    final RenderSettings settings;
    /** The scene's background, the colour of pixels no object covers in an image with alpha. */
    final Rgb background;
    /** The render settings as the scene file gives them, before the window's overrides. */
    final RenderSettings written;
    /** The frame of the animation rendered ({@link Frame#STILL} for a still). */
    final Frame frame;
    final int threads;
    /**
     * What the window shows (opaque RGB, fast to draw): the finished tiles' pixels, and where no
     * tile has finished yet a placeholder (the previous image dimmed, or a checkerboard).
     */
    final BufferedImage image;
    /** Whether the placeholder is the previous image dimmed (else a checkerboard). */
    final boolean overPrevious;
    /** The pixels rendered (null: all); outside them the image keeps the previous one's. */
    final Region region;
    /** The framebuffer kept outside the region, or null. */
    final Framebuffer base;
    /** 1 where a tile of the grid has finished; written by workers before the tile is queued. */
    private final byte[] done;
    private final int columns;
    /** How linear values are shown; changed on the event thread, read by workers. */
    private volatile ViewTransform view;

    private final Set<Tile> active = ConcurrentHashMap.newKeySet();
    private final ConcurrentLinkedQueue<Tile> changed = new ConcurrentLinkedQueue<>();
    private final AtomicInteger tilesDone = new AtomicInteger();
    private final java.util.concurrent.atomic.AtomicLong pixelsDone = new java.util.concurrent.atomic.AtomicLong();
    private final Consumer<Rendering> onFinished;
    private volatile int tilesTotal = 1;
    private volatile long startNanos = System.nanoTime();
    private volatile RenderJob job;
    private volatile RenderStats stats;
    /** The framebuffer once the job is let go of. */
    private volatile Framebuffer kept;

    /**
     * @param previous   the image shown before, drawn dimmed where this render has not drawn yet
     *                   when it has the same size (or null)
     * @param onFinished called on the event thread when the render has ended, however
     */
    Rendering(Scene scene, RenderSettings written, PreparedScene prepared, int threads, BufferedImage previous,
              Consumer<Rendering> onFinished) {
        this(scene, written, prepared, threads, previous, null, null, ViewTransform.IDENTITY, Frame.STILL, onFinished);
    }

    /**
     * @param region the pixels to render (null: all); outside them the image shows {@code previous}
     *               as it is, and the framebuffer reads {@code base}
     * @param frame  the frame of the animation that {@code scene} is
     */
    Rendering(Scene scene, RenderSettings written, PreparedScene prepared, int threads, BufferedImage previous,
              Region region, Framebuffer base, ViewTransform view, Frame frame, Consumer<Rendering> onFinished) {
        this.scene = scene;
        this.settings = scene.settings();
        this.background = scene.background();
        this.written = written;
        this.frame = frame;
        this.prepared = prepared;
        this.threads = threads;
        this.onFinished = onFinished;
        this.view = view;
        int w = scene.settings().width(), h = scene.settings().height();
        boolean sameSize = previous != null && previous.getWidth() == w && previous.getHeight() == h;
        this.region = region;
        this.base = region != null ? base : null;
        this.overPrevious = sameSize && region == null;
        this.image = region != null && sameSize ? copy(previous) : placeholder(w, h, previous);
        int size = TileOrder.DEFAULT_TILE_SIZE;
        this.columns = (w + size - 1) / size;
        this.done = new byte[columns * ((h + size - 1) / size)];
    }

    /** Bytes of the display image per pixel (packed RGB). */
    static long bytesPerDisplayedPixel() {
        return 4;
    }

    private static BufferedImage copy(BufferedImage src) {
        BufferedImage image = new BufferedImage(src.getWidth(), src.getHeight(), BufferedImage.TYPE_INT_RGB);
        int[] row = new int[src.getWidth()];
        for (int y = 0; y < src.getHeight(); y++) {
            src.getRGB(0, y, row.length, 1, row, 0, row.length);
            image.getRaster().setDataElements(0, y, row.length, 1, row);
        }
        return image;
    }

    ViewTransform view() {
        return view;
    }

    /** Shows the image with another transform: the finished pixels are converted again. Event thread. */
    void setView(ViewTransform v) {
        this.view = v;
        Framebuffer fb = framebuffer();
        if (fb == null) {
            return;
        }
        int w = image.getWidth();
        int[] row = new int[w];
        for (int y = 0; y < image.getHeight(); y++) {
            boolean any = false;
            image.getRaster().getDataElements(0, y, w, 1, row);
            for (int x = 0; x < w; x++) {
                if (rendered(x, y)) {
                    row[x] = v.toRgb(fb, x, y);
                    any = true;
                }
            }
            if (any) {
                image.getRaster().setDataElements(0, y, w, 1, row);
            }
        }
    }

    /** Colours of the checkerboard of pixels not rendered yet, and its square's size. */
    static final int CHECKER_DARK = 0x3C3F41, CHECKER_LIGHT = 0x45484A, CHECKER_SIZE = 8;
    /** The previous image is shown at this share of its brightness, over this colour. */
    static final int DIM_PERCENT = 40, DIM_BASE = 0x212325;

    /** A dimmed copy of {@code previous} if it has the size, else a checkerboard. */
    static BufferedImage placeholder(int w, int h, BufferedImage previous) {
        BufferedImage image = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        int[] row = new int[w];
        if (previous != null && previous.getWidth() == w && previous.getHeight() == h) {
            for (int y = 0; y < h; y++) {
                previous.getRGB(0, y, w, 1, row, 0, w);
                for (int x = 0; x < w; x++) {
                    int c = row[x];
                    row[x] = dim(c >> 16 & 0xFF, DIM_BASE >> 16 & 0xFF) << 16 | dim(c >> 8 & 0xFF, DIM_BASE >> 8 & 0xFF) << 8
                            | dim(c & 0xFF, DIM_BASE & 0xFF);
                }
                image.getRaster().setDataElements(0, y, w, 1, row);
            }
        } else {
            for (int y = 0; y < h; y++) {
                for (int x = 0; x < w; x++) {
                    row[x] = (x / CHECKER_SIZE + y / CHECKER_SIZE & 1) == 0 ? CHECKER_DARK : CHECKER_LIGHT;
                }
                image.getRaster().setDataElements(0, y, w, 1, row);
            }
        }
        return image;
    }

    private static int dim(int channel, int base) {
        return (channel * DIM_PERCENT + base * (100 - DIM_PERCENT) + 50) / 100;
    }

    void attach(RenderJob job) {
        this.job = job;
    }

    /** The job, or null in the instant before it starts and once let go of. */
    RenderJob job() {
        return job;
    }

    /** The renderer's framebuffer (linear values), or null before the job starts. */
    Framebuffer framebuffer() {
        Framebuffer f = kept;
        if (f != null) {
            return f;
        }
        RenderJob j = job;
        return j == null ? null : j.framebuffer();
    }

    /** The scene rendered, or null once let go of. */
    Scene scene() {
        return scene;
    }

    /** The scene prepared for rendering, or null once let go of. */
    PreparedScene prepared() {
        return prepared;
    }

    /**
     * Lets go of the scene, its prepared form and the job (which holds it), keeping the image,
     * the framebuffer and the figures: what a frame kept among many needs, without the memory of
     * its meshes and their acceleration structure. Only once the render has ended.
     */
    void letGoOfScene() {
        if (!finished()) {
            return;
        }
        RenderJob j = job;
        if (j != null) {
            kept = j.framebuffer();
        }
        job = null;
        scene = null;
        prepared = null;
    }

    /**
     * Bytes this render holds: the display image and the framebuffer with those it reads through
     * outside its region.
     */
    long bytes() {
        long b = bytesPerDisplayedPixel() * image.getWidth() * image.getHeight();
        for (Framebuffer f = framebuffer(); f != null; f = f.base()) {
            b += Framebuffer.bytesFor(f.part().pixelCount(), f.hasCoverage());
        }
        return b;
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

    long pixelsDone() {
        return pixelsDone.get();
    }

    /** Pixels this render computes: the region's, or the image's. */
    long pixelsTotal() {
        return region != null ? region.pixelCount() : (long) image.getWidth() * image.getHeight();
    }

    long elapsedNanos() {
        RenderStats s = stats;
        return s != null ? s.nanos() : System.nanoTime() - startNanos;
    }

    /** Whether pixel (x, y) has its value: in a finished tile, or kept from the previous image outside the region. */
    boolean rendered(int x, int y) {
        if (region != null && !region.contains(x, y)) {
            return base != null;
        }
        int size = TileOrder.DEFAULT_TILE_SIZE;
        return done[y / size * columns + x / size] != 0;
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
        int[] rgb = new int[w * h];
        ViewTransform v = view;
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                rgb[y * w + x] = v.toRgb(fb, tile.x() + x, tile.y() + y);
            }
        }
        int size = TileOrder.DEFAULT_TILE_SIZE;
        done[tile.y() / size * columns + tile.x() / size] = 1;
        WritableRaster raster = image.getRaster();
        raster.setDataElements(tile.x(), tile.y(), w, h, rgb);
        pixelsDone.addAndGet(tile.pixelCount());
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
