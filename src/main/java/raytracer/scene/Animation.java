package raytracer.scene;

/**
 * How many frames a scene has and how fast they play: a still is {@link #STILL}, one frame.
 * Immutable.
 *
 * @param frames the number of frames, 1 to {@link #MAX_FRAMES}
 * @param fps    frames per second when played (a GIF's frame delay), in (0, {@link #MAX_FPS}]
 */
public record Animation(int frames, double fps) {

    public static final int MAX_FRAMES = 1_000_000;
    public static final double MAX_FPS = 1000;
    public static final double DEFAULT_FPS = 24;

    /** A still: one frame. */
    public static final Animation STILL = new Animation(1, DEFAULT_FPS);

    public Animation {
        if (frames < 1 || frames > MAX_FRAMES) {
            throw new IllegalArgumentException("frames must lie in [1, " + MAX_FRAMES + "]: " + frames);
        }
        if (!(fps > 0 && fps <= MAX_FPS)) {
            throw new IllegalArgumentException("fps must lie in (0, " + MAX_FPS + "]: " + fps);
        }
    }

    public boolean isStill() {
        return frames == 1;
    }

    /** Frame {@code number} (from 1) of this animation. */
    public Frame frame(int number) {
        return new Frame(number, frames);
    }
}
