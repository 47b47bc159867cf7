package raytracer.hardcases;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.TreeMap;

/**
 * The largest errors seen by a property test, per method and configuration, printed and written
 * to {@code target/accuracy/NAME.txt} when the test class ends. Thread-safe (synchronized).
 */
final class ErrorStats {

    private final String name;
    // max forward (ulps), max backward (ulps), tries, misses, max forward over kappa
    private final Map<String, double[]> rows = new TreeMap<>();

    ErrorStats(String name) {
        this.name = name;
    }

    /**
     * @param kappa the condition number of the exact t for this configuration (1 if unknown): the
     *              forward error divided by it says how close the method comes to the accuracy
     *              the problem allows
     */
    synchronized void record(String method, String config, double forwardUlps, double backwardUlps, double kappa,
                             boolean missed) {
        double[] r = rows.computeIfAbsent(config + " | " + method, k -> new double[5]);
        r[2]++;
        if (missed) {
            r[3]++;
            return;
        }
        r[0] = Math.max(r[0], forwardUlps);
        r[1] = Math.max(r[1], backwardUlps);
        r[4] = Math.max(r[4], forwardUlps / kappa);
    }

    synchronized double maxForward(String method, String config) {
        double[] r = rows.get(config + " | " + method);
        return r == null ? 0 : r[0];
    }

    synchronized String table() {
        StringBuilder sb = new StringBuilder();
        sb.append(String.format("%-30s %-9s %14s %14s %14s %6s %6s%n", "configuration", "method", "err t (ulp)",
                "err t / kappa", "off (ulp)", "tries", "missed"));
        for (Map.Entry<String, double[]> e : rows.entrySet()) {
            String[] k = e.getKey().split(" \\| ");
            double[] r = e.getValue();
            sb.append(String.format("%-30s %-9s %14.4g %14.4g %14.4g %6d %6d%n", k[0], k[1], r[0], r[4], r[1],
                    (long) r[2], (long) r[3]));
        }
        return sb.toString();
    }

    synchronized void write() {
        String t = table();
        System.out.println(name + "\n" + t);
        try {
            Path dir = Path.of("target", "accuracy");
            Files.createDirectories(dir);
            Files.writeString(dir.resolve(name + ".txt"), t);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
