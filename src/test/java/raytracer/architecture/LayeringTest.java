package raytracer.architecture;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/**
 * The packages are layers and their dependencies point one way, toward the core; only the
 * scene language touches ANTLR and only the window touches Swing. Checked on the sources, so
 * that docs/architecture.md's graph stays true to the code. A subpackage is part of its package's
 * layer (raytracer.lang.statements is lang).
 */
class LayeringTest {

    private static final Path MAIN = Path.of("src/main/java/raytracer");
    /** The Spark job, built only by the cluster profile: a layer above all others but the window. */
    private static final Path CLUSTER = Path.of("src/cluster/java/raytracer");

    /** For each package, the project packages it may use. */
    private static final Map<String, Set<String>> ALLOWED = Map.ofEntries(
            Map.entry("math", Set.of()),
            Map.entry("input", Set.of()),
            Map.entry("geometry", Set.of("math")),
            Map.entry("shading", Set.of("math")),
            Map.entry("scene", Set.of("math", "geometry", "shading")),
            Map.entry("mesh", Set.of("math", "geometry", "input")),
            Map.entry("accel", Set.of("math", "geometry")),
            Map.entry("lang", Set.of("math", "geometry", "shading", "scene", "mesh", "input", "accel")),
            Map.entry("render", Set.of("math", "geometry", "shading", "scene", "accel")),
            Map.entry("image", Set.of("render")),
            Map.entry("accuracy", Set.of("math", "geometry", "shading", "scene", "mesh", "lang", "render", "image",
                    "input")),
            Map.entry("ui", Set.of("math", "geometry", "shading", "scene", "lang", "render", "image", "input")),
            Map.entry("cli", Set.of("math", "geometry", "shading", "scene", "mesh", "accel", "lang", "render",
                    "image", "accuracy", "ui", "input")),
            Map.entry("cluster", Set.of("math", "geometry", "shading", "scene", "mesh", "accel", "lang", "render",
                    "image", "cli", "input")));

    private static final Pattern PROJECT_REF = Pattern.compile("\\braytracer\\.([a-z]+)\\.");

    private static List<Path> sources() throws IOException {
        List<Path> all = new ArrayList<>();
        for (Path root : List.of(MAIN, CLUSTER)) {
            if (Files.isDirectory(root)) {
                try (Stream<Path> s = Files.walk(root)) {
                    all.addAll(s.filter(p -> p.toString().endsWith(".java")).sorted().toList());
                }
            }
        }
        return all;
    }

    private static Path rootOf(Path source) {
        return source.startsWith(CLUSTER) ? CLUSTER : MAIN;
    }

    /** The source without its comments (a Javadoc link to another layer is no dependency). */
    private static String code(Path source) throws IOException {
        return Files.readString(source).replaceAll("(?s)/\\*.*?\\*/", " ").replaceAll("//[^\n]*", " ");
    }

    private static String packageOf(Path source) {
        return rootOf(source).relativize(source).getName(0).toString();
    }

    @Test
    void theClusterCodeLivesOnlyInItsOwnSourceFolderAndSparkOnlyInItsProfile() throws IOException {
        assertEquals(false, Files.exists(MAIN.resolve("cluster")), "the desktop sources hold no cluster package");
        // The desktop build has no Spark: the dependency is declared inside the cluster profile only.
        String pom = Files.readString(Path.of("pom.xml"));
        int profiles = pom.indexOf("<profiles>");
        assertEquals(true, profiles > 0 && pom.indexOf("spark-core") > profiles, "Spark is declared in a profile");
        int cluster = pom.indexOf("<id>cluster</id>");
        assertEquals(true, cluster > 0 && pom.indexOf("spark-core") > cluster, "Spark is declared in the cluster profile");
    }

    @Test
    void everyPackageIsALayerThatUsesOnlyTheLayersBelowIt() throws IOException {
        List<String> violations = new ArrayList<>();
        Set<String> seen = new TreeSet<>();
        for (Path source : sources()) {
            String pkg = packageOf(source);
            if (source.getParent().equals(rootOf(source))) {
                continue;
            }
            seen.add(pkg);
            Set<String> allowed = ALLOWED.get(pkg);
            if (allowed == null) {
                violations.add("package " + pkg + " is not in the layer table of this test and docs/architecture.md");
                continue;
            }
            Matcher m = PROJECT_REF.matcher(code(source));
            while (m.find()) {
                String used = m.group(1);
                if (!used.equals(pkg) && !allowed.contains(used)) {
                    violations.add(source + " uses raytracer." + used);
                }
            }
        }
        assertEquals(List.of(), violations);
        assertEquals(true, seen.containsAll(Set.of("math", "geometry", "shading", "scene", "lang", "render", "image",
                "cli", "ui")), "the layers exist: " + seen);
    }

    @Test
    void onlyTheSceneLanguageTouchesAntlrOnlyTheWindowSwingAndOnlyTheClusterSpark() throws IOException {
        List<String> violations = new ArrayList<>();
        for (Path source : sources()) {
            String pkg = packageOf(source);
            String text = code(source);
            if (!pkg.equals("lang") && text.contains("org.antlr")) {
                violations.add(source + " uses ANTLR");
            }
            if (!pkg.equals("ui") && (text.contains("javax.swing") || text.contains("com.formdev")
                    || text.contains("org.fife") || text.contains("java.awt.event"))) {
                violations.add(source + " uses Swing");
            }
            if (!pkg.equals("cluster") && (text.contains("org.apache.spark") || text.contains("org.apache.hadoop")
                    || text.contains("scala."))) {
                violations.add(source + " uses Spark");
            }
        }
        assertEquals(List.of(), violations);
    }
}
