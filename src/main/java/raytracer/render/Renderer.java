package raytracer.render;

import java.util.List;
import raytracer.scene.Scene;

/**
 * Entry point of rendering: starts a {@link RenderJob} on a scene. Stateless.
 */
public final class Renderer {

    private Renderer() {
    }

    /** Threads to use by default: one per core. */
    public static int defaultThreads() {
        return Runtime.getRuntime().availableProcessors();
    }

    /**
     * Starts rendering {@code scene} on {@code threads} worker threads and returns at once;
     * {@code listener} hears of every tile.
     */
    public static RenderJob start(PreparedScene scene, int threads, TileListener listener) {
        var settings = scene.scene().settings();
        List<Tile> tiles = TileOrder.centreOut(settings.width(), settings.height(), TileOrder.DEFAULT_TILE_SIZE);
        RenderJob job = new RenderJob(scene, tiles, threads, listener);
        job.start();
        return job;
    }

    /**
     * As {@link #start(PreparedScene, int, TileListener)}, and records how many camera samples
     * each pixel receives ({@link RenderJob#samplesPerPixel()}), to show where adaptive sampling
     * spends its rays.
     */
    public static RenderJob startMappingSamples(PreparedScene scene, int threads, TileListener listener) {
        var settings = scene.scene().settings();
        List<Tile> tiles = TileOrder.centreOut(settings.width(), settings.height(), TileOrder.DEFAULT_TILE_SIZE);
        RenderJob job = new RenderJob(scene, tiles, threads, listener, true);
        job.start();
        return job;
    }

    public static RenderJob start(Scene scene, int threads, TileListener listener) {
        return start(new PreparedScene(scene), threads, listener);
    }

    /** Renders {@code scene} and waits for the result. */
    public static RenderJob.Result render(Scene scene, int threads) {
        return start(scene, threads, TileListener.NONE).await();
    }
}
