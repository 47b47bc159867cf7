package raytracer.accuracy;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;

/**
 * The settings that no other beats on both time and error. Stateless.
 */
public final class ParetoFront {

    private ParetoFront() {
    }

    /**
     * The measurements not dominated by another (one at most as slow and at most as wrong, and
     * better in one of the two), by increasing time. Error is the RMSE against the reference.
     */
    public static List<Measurement> of(List<Measurement> all) {
        List<Measurement> sorted = new ArrayList<>(all);
        sorted.sort(Comparator.comparingDouble(Measurement::seconds).thenComparingDouble(m -> m.error().rmse()));
        List<Measurement> front = new ArrayList<>();
        double bestError = Double.POSITIVE_INFINITY;
        for (Measurement m : sorted) {
            // Sorted by time: m is on the front when it is more accurate than everything faster.
            if (m.error().rmse() < bestError) {
                front.add(m);
                bestError = m.error().rmse();
            }
        }
        return List.copyOf(front);
    }
}
