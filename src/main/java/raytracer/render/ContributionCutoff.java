package raytracer.render;

import java.util.Arrays;
import java.util.LinkedHashSet;
import java.util.Set;
import raytracer.scene.Cutoff;
import raytracer.shading.Material;

/**
 * The thresholds of the contribution cutoff, one per level of the tree of rays. {@link Tracer}
 * does not trace a secondary ray spawned at level {@code b} (the primary ray's hit is level 0)
 * when the largest channel of its weight (the product of the factors along its path: {@code ks C}
 * for a reflection, {@code kt C} for a refraction) is below {@code threshold[b]}. Stateless.
 *
 * <h2>The automatic threshold</h2>
 * What a cut branch loses is its weight {@code w} times the colour its ray would have returned.
 * That colour is bounded, per channel {@code c}, by the scene alone. A ray still allowed {@code k}
 * further secondary rays along its path returns at most
 *
 * <pre>
 *   R_k = max( bg,                                  it hits nothing
 *              max over materials m of
 *                localBound_m                       its local terms: for the model's material
 *                                                   C (kd Ia + (kd + ks) sum_j max I_j), since N.L &lt;= 1,
 *                                                   (N.H)^n &lt;= 1 and at most every light arrives
 *                                                   whole (a point light's bound is I / c)
 *              + secondaryBound_m R_(k-1) )         its own secondary rays, whose weights add up to at
 *                                                   most (ks + kt) C
 *   R_(-1) = 0                                      (past the bound, secondary rays are black)
 * </pre>
 *
 * <p>Colours are not clamped along a path, so this bound is what the model itself allows. A ray
 * spawned at level {@code b} of a render of depth {@code D} may still spawn {@code D - b - 1}
 * rays along its path, so cutting it changes the sample by less than {@code w R_(D-b-1)}. The
 * threshold {@code MAX_ERROR / max_c R_(D-b-1)} keeps each such loss below {@link #MAX_ERROR},
 * half an 8-bit step. The tracer adds up what it cut ({@link Tracer}: the pixel is then traced
 * further wherever the sum could move its 8-bit value), so that the automatic cutoff saves rays
 * without changing the 8-bit image.
 */
final class ContributionCutoff {

    /** The largest loss the automatic cutoff allows for one cut branch: half an 8-bit step. */
    static final double MAX_ERROR = 0.5 / 255;

    private ContributionCutoff() {
    }

    /**
     * The thresholds for levels {@code 0 .. depth - 1}.
     *
     * @param lightSum sums of the lights' bounds, per channel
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

    /** {@code R_k} for {@code k = 0 .. depth - 1}, as the largest channel. */
    static double[] radianceBounds(int depth, Material[] materials, double[] ambient, double[] lightSum, double[] bg) {
        double[][] r = channelBounds(depth, materials, ambient, lightSum, bg);
        double[] out = new double[r.length];
        for (int k = 0; k < r.length; k++) {
            out[k] = Math.max(r[k][0], Math.max(r[k][1], r[k][2]));
        }
        return out;
    }

    /** {@code R_k} for {@code k = 0 .. depth - 1}, per channel: {@code [k][c]}. */
    static double[][] channelBounds(int depth, Material[] materials, double[] ambient, double[] lightSum,
                                    double[] bg) {
        Set<Material> distinct = new LinkedHashSet<>(Arrays.asList(materials));
        double[][] out = new double[Math.max(depth, 0)][];
        double[] r = new double[3]; // R_(k-1) per channel, R_(-1) = 0
        boolean converged = false;
        for (int k = 0; k < depth; k++) {
            if (!converged) {
                double[] next = new double[3];
                for (int c = 0; c < 3; c++) {
                    double best = bg[c];
                    for (Material m : distinct) {
                        best = Math.max(best, m.localBound(c, ambient[c], lightSum[c]) + m.secondaryBound(c) * r[c]);
                    }
                    next[c] = best;
                }
                converged = Arrays.equals(next, r); // a fixed point: every later R_k is the same
                r = next;
            }
            out[k] = r;
        }
        return out;
    }
}
