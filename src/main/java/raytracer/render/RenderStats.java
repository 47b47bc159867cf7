package raytracer.render;

/**
 * Figures of a finished render. Immutable.
 *
 * @param width      image width
 * @param height     image height
 * @param threads    worker threads used
 * @param tilesDone  tiles completed
 * @param tilesTotal tiles in the image
 * @param rays       rays traced: primary, shadow and secondary
 * @param nanos      wall-clock time of the render proper, in nanoseconds
 * @param outcome    how it ended
 * @param unsettled  pixels whose 8-bit value the automatic cutoff could not make certain within its
 *                   settling budget (see {@code Tracer}): 0 for every scene but deep, lossless glass
 */
public record RenderStats(int width, int height, int threads, int tilesDone, int tilesTotal,
                          long rays, long nanos, Outcome outcome, long unsettled) {

    public RenderStats(int width, int height, int threads, int tilesDone, int tilesTotal, long rays, long nanos,
                       Outcome outcome) {
        this(width, height, threads, tilesDone, tilesTotal, rays, nanos, outcome, 0);
    }

    public enum Outcome { COMPLETED, CANCELLED, FAILED }

    public double seconds() {
        return nanos / 1e9;
    }

    public double raysPerSecond() {
        return nanos == 0 ? 0 : rays / seconds();
    }

    public boolean completed() {
        return outcome == Outcome.COMPLETED;
    }
}
