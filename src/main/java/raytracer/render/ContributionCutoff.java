package raytracer.render;

import java.util.Arrays;
import java.util.LinkedHashSet;
import java.util.Set;
import raytracer.scene.Cutoff;
import raytracer.shading.Material;

/**
 * The thresholds of the contribution cutoff, one per bounce. {@link Tracer} stops a path after
 * bounce {@code b} when the largest channel of the path's weight {@code prod ks C} is below
 * {@code threshold[b]}. Stateless.
 *
 * <h2>The automatic threshold</h2>
 * What a cut path loses is its weight {@code w} times the colour that the next reflected ray
 * would have returned. That colour is bounded, per channel {@code c}, by the scene alone. A ray
 * still allowed {@code k} further reflections returns at most
 *
 * <pre>
 *   R_k = max( bg,                                  it hits nothing
 *              max over materials m of
 *                C (kd Ia + (kd + ks) sum_j I_j)    its local term: N.L &lt;= 1, (N.H)^n &lt;= 1,
 *                                                   and at most every light is visible
 *              + ks C R_(k-1) )                     its own reflection
 *   R_(-1) = 0                                      (past the bound, reflection is black)
 * </pre>
 *
 * <p>Colours are not clamped along the path, so this bound is what the model itself allows
 * (with {@code ks C < 1} it tends to the geometric series {@code L / (1 - ks C)}). After bounce
 * {@code b} of a render of depth {@code D} the next ray may still reflect {@code D - b - 1}
 * times, so cutting there changes the sample by less than {@code w R_(D-b-1)}. The threshold
 * {@code MAX_ERROR / max_c R_(D-b-1)} therefore keeps the loss below {@link #MAX_ERROR}, half an
 * 8-bit step, in every channel, and a pixel (a mean of samples) by as little. Since the cutoff
 * only removes light, the 8-bit value of a channel then changes by at most one step, and only when
 * the exact value lies within the loss of a rounding boundary ({@code (k + 1/2) / 255}); in
 * practice the bound is far above what a path really returns and pixels do not change at all.
 */
final class ContributionCutoff {

    /** The largest loss the automatic cutoff allows in a channel: half an 8-bit step. */
    static final double MAX_ERROR = 0.5 / 255;

    private ContributionCutoff() {
    }

    /**
     * The thresholds for bounces {@code 0 .. depth - 1}.
     *
     * @param lightSum sums of the light intensities, per channel
     */
    static double[] thresholds(Cutoff cutoff, int depth, Material[] materials, double ambientR, double ambientG,
                               double ambientB, double[] lightSum, double bgR, double bgG, double bgB) {
        double[] t = new double[depth];
        if (cutoff.isOff()) {
            return t; // a weight is never below 0
        }
        if (!cutoff.automatic()) {
            Arrays.fill(t, cutoff.weight());
            return t;
        }
        double[] bound = radianceBounds(depth, materials, new double[] {ambientR, ambientG, ambientB}, lightSum,
                new double[] {bgR, bgG, bgB});
        for (int b = 0; b < depth; b++) {
            // MAX_ERROR / 0 is +infinity: a scene without light loses nothing by cutting.
            t[b] = MAX_ERROR / bound[depth - b - 1];
        }
        return t;
    }

    /**
     * {@code R_k} for {@code k = 0 .. depth - 1}, as the largest channel.
     */
    static double[] radianceBounds(int depth, Material[] materials, double[] ambient, double[] lightSum, double[] bg) {
        Set<Material> distinct = new LinkedHashSet<>(Arrays.asList(materials));
        double[] out = new double[Math.max(depth, 0)];
        double[] r = new double[3]; // R_(k-1) per channel, R_(-1) = 0
        boolean converged = false;
        for (int k = 0; k < depth; k++) {
            if (!converged) {
                double[] next = new double[3];
                for (int c = 0; c < 3; c++) {
                    double best = bg[c];
                    for (Material m : distinct) {
                        double col = channel(m, c);
                        double local = col * (m.kd() * ambient[c] + (m.kd() + m.ks()) * lightSum[c]);
                        best = Math.max(best, local + m.ks() * col * r[c]);
                    }
                    next[c] = best;
                }
                converged = Arrays.equals(next, r); // a fixed point: every later R_k is the same
                r = next;
            }
            out[k] = Math.max(r[0], Math.max(r[1], r[2]));
        }
        return out;
    }

    private static double channel(Material m, int c) {
        return c == 0 ? m.color().r() : c == 1 ? m.color().g() : m.color().b();
    }
}
