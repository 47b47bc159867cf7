package raytracer.scene;

/**
 * Which frame of an animation a scene is built for: an input of scene building, beside the
 * scene's text. A still is {@link #STILL}, frame 1 of 1. Immutable.
 *
 * @param number the frame, from 1
 * @param count  the frames of the animation ({@link Animation#frames()}), at least {@code number}
 */
public record Frame(int number, int count) {

    /** The one frame of a still. */
    public static final Frame STILL = new Frame(1, 1);

    public Frame {
        if (count < 1 || number < 1 || number > count) {
            throw new IllegalArgumentException("frame " + number + " of " + count + ": frames are numbered from 1 to the count");
        }
    }

    /**
     * The animation's time at this frame: 0 at the first frame, 1 at the last, evenly spaced,
     * {@code (number - 1) / (count - 1)}; 0 for a still.
     */
    public double clock() {
        return count == 1 ? 0 : (number - 1) / (double) (count - 1);
    }
}
