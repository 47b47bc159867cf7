package raytracer.render;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicReference;
import java.util.concurrent.atomic.LongAdder;
import raytracer.scene.RenderSettings;

/**
 * One render in progress. Worker threads take tiles in order from a shared counter; each pixel is
 * computed from the scene and its own position only, so the image is bit-identical whatever the
 * number of threads and the order in which tiles finish. {@link #cancel()} makes every worker stop
 * before its next row of pixels. Thread-safe.
 */
public final class RenderJob implements RenderProgress {

    /** The outcome of a render: its framebuffer (complete or not) and its figures. */
    public record Result(Framebuffer framebuffer, RenderStats stats) {
    }

    private final PreparedScene scene;
    private final List<Tile> tiles;
    private final int threads;
    private final TileListener listener;
    private final Framebuffer framebuffer;
    private final AtomicInteger nextTile = new AtomicInteger();
    private final AtomicInteger tilesDone = new AtomicInteger();
    private final AtomicInteger running = new AtomicInteger();
    private final LongAdder rays = new LongAdder();
    private final LongAdder cameraSamples = new LongAdder();
    private final LongAdder unsettled = new LongAdder();
    private final int[] samplesPerPixel;
    private final AtomicReference<Throwable> failure = new AtomicReference<>();
    private final CountDownLatch finished = new CountDownLatch(1);
    private volatile boolean cancelled;
    private volatile Result result;
    private long startNanos;

    RenderJob(PreparedScene scene, List<Tile> tiles, int threads, TileListener listener) {
        this(scene, tiles, threads, listener, false, new Framebuffer(scene.scene().settings().width(),
                scene.scene().settings().height()));
    }

    /**
     * @param mapSamples  whether to record the camera samples of every pixel ({@link #samplesPerPixel()})
     * @param framebuffer where the pixels go: the image's size, holding at least the tiles
     */
    RenderJob(PreparedScene scene, List<Tile> tiles, int threads, TileListener listener, boolean mapSamples,
              Framebuffer framebuffer) {
        if (threads < 1) {
            throw new IllegalArgumentException("threads must be at least 1: " + threads);
        }
        this.scene = scene;
        this.tiles = tiles;
        this.threads = Math.min(threads, Math.max(1, tiles.size()));
        this.listener = listener;
        RenderSettings s = scene.scene().settings();
        if (framebuffer.width() != s.width() || framebuffer.height() != s.height()) {
            throw new IllegalArgumentException("the framebuffer is not the size of the image");
        }
        this.framebuffer = framebuffer;
        this.samplesPerPixel = mapSamples ? new int[s.width() * s.height()] : null;
    }

    void start() {
        startNanos = System.nanoTime();
        listener.renderStarted(framebuffer.width(), framebuffer.height(), tiles.size());
        running.set(threads);
        List<Thread> workers = new ArrayList<>(threads);
        for (int i = 0; i < threads; i++) {
            Thread t = new Thread(this::work, "render-" + i);
            t.setDaemon(true);
            workers.add(t);
        }
        workers.forEach(Thread::start);
    }

    private void work() {
        try {
            RenderSettings s = scene.scene().settings();
            Tracer tracer = new Tracer(scene);
            TileSampler sampler = new TileSampler(new PixelSampler(
                    new PrimaryRays(scene.scene().camera(), s.width(), s.height()), tracer, s.width(),
                    framebuffer.hasCoverage() ? scene.world : null), s);
            long counted = 0, countedUnsettled = 0;
            while (!cancelled) {
                int index = nextTile.getAndIncrement();
                if (index >= tiles.size()) {
                    break;
                }
                Tile tile = tiles.get(index);
                listener.tileStarted(tile);
                long traced = sampler.render(tile, framebuffer, () -> cancelled, samplesPerPixel);
                boolean complete = traced >= 0;
                if (complete) {
                    cameraSamples.add(traced);
                }
                rays.add(tracer.rays() - counted);
                counted = tracer.rays();
                unsettled.add(tracer.unsettledPixels() - countedUnsettled);
                countedUnsettled = tracer.unsettledPixels();
                if (complete) {
                    tilesDone.incrementAndGet();
                    listener.tileFinished(tile, framebuffer);
                }
            }
        } catch (Throwable e) {
            failure.compareAndSet(null, e);
            cancelled = true;
        } finally {
            if (running.decrementAndGet() == 0) {
                finish();
            }
        }
    }

    private void finish() {
        RenderStats.Outcome outcome = failure.get() != null ? RenderStats.Outcome.FAILED
                : tilesDone.get() == tiles.size() ? RenderStats.Outcome.COMPLETED : RenderStats.Outcome.CANCELLED;
        RenderStats stats = new RenderStats(framebuffer.width(), framebuffer.height(), threads, tilesDone.get(),
                tiles.size(), rays.sum(), System.nanoTime() - startNanos, outcome, unsettled.sum());
        result = new Result(framebuffer, stats);
        try {
            listener.renderFinished(stats);
        } finally {
            finished.countDown();
        }
    }

    /** Asks the workers to stop; they do before their next row of pixels. Returns at once. */
    public void cancel() {
        cancelled = true;
    }

    public boolean isCancelled() {
        return cancelled;
    }

    @Override
    public boolean isDone() {
        return finished.getCount() == 0;
    }

    /**
     * Waits for the end of the render.
     *
     * @throws RenderException if a worker failed
     */
    public Result await() {
        boolean interrupted = false;
        while (true) {
            try {
                finished.await();
                break;
            } catch (InterruptedException e) {
                interrupted = true;
                cancel();
            }
        }
        if (interrupted) {
            Thread.currentThread().interrupt();
        }
        Throwable f = failure.get();
        if (f != null) {
            throw new RenderException("the render failed: " + f, f);
        }
        return result;
    }

    public Framebuffer framebuffer() {
        return framebuffer;
    }

    public List<Tile> tiles() {
        return tiles;
    }

    @Override
    public int tilesDone() {
        return tilesDone.get();
    }

    @Override
    public int tilesTotal() {
        return tiles.size();
    }

    /**
     * Camera samples (primary rays) of the tiles completed so far: {@code samples^2} per pixel
     * with uniform sampling, fewer with adaptive sampling.
     */
    public long cameraSamplesSoFar() {
        return cameraSamples.sum();
    }

    /**
     * The camera samples each pixel received, row-major, when the job was started with
     * {@link Renderer#startMappingSamples}; otherwise null. Read it after the render ended.
     */
    public int[] samplesPerPixel() {
        return samplesPerPixel;
    }

    /** Rays traced so far (updated as tiles end). */
    public long raysSoFar() {
        return rays.sum();
    }

    public int threads() {
        return threads;
    }

    /** Nanoseconds since the render started. */
    @Override
    public long elapsedNanos() {
        return System.nanoTime() - startNanos;
    }
}
