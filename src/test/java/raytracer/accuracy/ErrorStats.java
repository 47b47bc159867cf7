package raytracer.accuracy;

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
    private final Map<String, double[]> rows = new TreeMap<>(); // max forward, max backward, tries, misses

    ErrorStats(String name) {
        this.name = name;
    }

    synchronized void record(String method, String config, double forwardUlps, double backwardUlps, boolean missed) {
        double[] r = rows.computeIfAbsent(config + " | " + method, k -> new double[4]);
        r[2]++;
        if (missed) {
            r[3]++;
            return;
        }
        r[0] = Math.max(r[0], forwardUlps);
        r[1] = Math.max(r[1], backwardUlps);
    }

    synchronized double maxForward(String method, String config) {
        double[] r = rows.get(config + " | " + method);
        return r == null ? 0 : r[0];
    }

    synchronized String table() {
        StringBuilder sb = new StringBuilder();
        sb.append(String.format("%-34s %-9s %16s %16s %7s %7s%n", "configuration", "method", "max err t (ulp)",
                "max off surface", "tries", "missed"));
        for (Map.Entry<String, double[]> e : rows.entrySet()) {
            String[] k = e.getKey().split(" \\| ");
            double[] r = e.getValue();
            sb.append(String.format("%-34s %-9s %16.4g %16.4g %7d %7d%n", k[0], k[1], r[0], r[1], (long) r[2],
                    (long) r[3]));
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
