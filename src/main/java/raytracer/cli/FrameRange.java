package raytracer.cli;

/**
 * The frames {@code first} to {@code last} of an animation, as {@code --frames A-B} (or
 * {@code --frames N}, one frame) gives them. Immutable.
 */
public record FrameRange(int first, int last) {

    public FrameRange {
        if (first < 1 || last < first) {
            throw new IllegalArgumentException("frames " + first + "-" + last + " are not a range of frames from 1");
        }
    }

    /**
     * Reads {@code A-B} or {@code N}.
     *
     * @throws IllegalArgumentException with a message for the user
     */
    public static FrameRange parse(String text) {
        String t = text.trim();
        int dash = t.indexOf('-', 1);
        try {
            int a = Integer.parseInt(dash < 0 ? t : t.substring(0, dash).trim());
            int b = dash < 0 ? a : Integer.parseInt(t.substring(dash + 1).trim());
            if (a < 1 || b < a) {
                throw new IllegalArgumentException("--frames " + text + ": give A-B with 1 <= A <= B, or one frame N >= 1");
            }
            return new FrameRange(a, b);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("--frames " + text + ": give A-B (for example 1-48) or one frame N");
        }
    }

    public int count() {
        return last - first + 1;
    }
}
