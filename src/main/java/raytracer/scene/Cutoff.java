package raytracer.scene;

/**
 * When to stop following mirror reflections: the contribution cutoff. A reflected ray adds its
 * colour to the pixel multiplied by the weight {@code prod ks C} of the path that led to it; once
 * that weight is small enough, the rest of the path cannot matter and is not traced. Immutable.
 *
 * <ul>
 *   <li>{@link #OFF}: every path runs to the reflection bound ({@code depth}), as in the
 *       reference model.</li>
 *   <li>{@link #AUTO} (the default): the threshold is derived from the scene so that what a cut
 *       path could still have added is less than half an 8-bit step in every channel (see
 *       {@code raytracer.render.ContributionCutoff} for the derivation).</li>
 *   <li>{@link #weight(double)}: a fixed threshold on the largest channel of the weight, in
 *       (0, 1]; the error it allows depends on the scene's light.</li>
 * </ul>
 *
 * @param automatic whether the threshold is derived from the scene
 * @param weight    the fixed threshold (0 with {@code automatic}, and for {@link #OFF})
 */
public record Cutoff(boolean automatic, double weight) {

    public static final Cutoff OFF = new Cutoff(false, 0);
    public static final Cutoff AUTO = new Cutoff(true, 0);

    public Cutoff {
        if (automatic ? weight != 0 : !(weight >= 0 && weight <= 1)) {
            throw new IllegalArgumentException("cutoff weight must lie in [0, 1] (and be 0 when automatic): " + weight);
        }
    }

    /** A fixed threshold {@code w} on the path weight; 0 is {@link #OFF}. */
    public static Cutoff weight(double w) {
        return w == 0 ? OFF : new Cutoff(false, w);
    }

    public boolean isOff() {
        return !automatic && weight == 0;
    }

    /**
     * Reads {@code auto}, {@code off} or a number in [0, 1] (as the command line and the scene
     * language write it).
     *
     * @throws IllegalArgumentException on anything else
     */
    public static Cutoff parse(String text) {
        String t = text.trim();
        if (t.equalsIgnoreCase("auto")) {
            return AUTO;
        }
        if (t.equalsIgnoreCase("off")) {
            return OFF;
        }
        double w;
        try {
            w = Double.parseDouble(t);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("cutoff must be 'auto', 'off' or a weight in [0, 1]: '" + text + "'");
        }
        if (!(w >= 0 && w <= 1)) {
            throw new IllegalArgumentException("cutoff weight must lie in [0, 1]: " + text);
        }
        return weight(w);
    }

    @Override
    public String toString() {
        return automatic ? "auto" : weight == 0 ? "off" : Double.toString(weight);
    }
}
