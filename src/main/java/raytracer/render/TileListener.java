package raytracer.render;

/**
 * Receives a render as it happens: the window draws tiles as they arrive, the command line shows
 * progress, tests collect the order. The renderer calls these methods from its worker threads
 * (several at once for {@link #tileStarted} and {@link #tileFinished}); an implementation that
 * touches a user interface must hand the work over to its own thread, and must return quickly.
 */
public interface TileListener {

    /** A render has begun; {@code tiles} is the number of tiles it will produce. */
    default void renderStarted(int width, int height, int tiles) {
    }

    /** A worker is about to render {@code tile}. */
    default void tileStarted(Tile tile) {
    }

    /**
     * {@code tile} is finished: its pixels in {@code framebuffer} are final and may be read (the
     * call happens after they were written).
     */
    default void tileFinished(Tile tile, Framebuffer framebuffer) {
    }

    /** The render has ended, completely, by cancellation or by failure ({@code stats} says which). */
    default void renderFinished(RenderStats stats) {
    }

    TileListener NONE = new TileListener() {
    };
}
