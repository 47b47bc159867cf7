package raytracer.hardcases;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.MethodSource;
import raytracer.geometry.Ray;
import raytracer.geometry.Shape;
import raytracer.geometry.SurfacePoint;
import raytracer.geometry.Torus;
import raytracer.geometry.Transformed;
import raytracer.math.Transform;
import raytracer.math.Vec3;
import raytracer.render.PrimaryRays;
import raytracer.scene.Camera;
import raytracer.scene.Scene;

/**
 * Hard case 12: the torus, whose intersection is a quartic. A thin torus (minor / major from 0.1
 * down to 1e-3) seen nearly edge-on, so that most rays that hit it graze its tube, and a torus far
 * from the eye. Each pixel's ray is classified exactly: it hits the tube when its line passes
 * within {@code minor} of the core circle (the distance of a line from a circle, minimised over
 * the circle). <b>Criterion</b>: the image agrees with that classification on every pixel not
 * within 1e-7 of the tube's radius of the rim (no hole, no speckle), and every hit point
 * {@code o + t d} lies on the tube to within 1e-9 of its radius (plus the rounding of the point's
 * own coordinates, 4 ulps: 5e-10 at 1e6 from the origin).
 */
class ThinTorusTest {

    static final int W = 160, H = 120;

    /**
     * The torus of major radius {@code major} and minor radius {@code ratio * major} about the y
     * axis at {@code centre}, seen from {@code distance} majors beyond the front of its ring,
     * {@code elevation} radians above its plane, framed so that the tube's near side fills a third
     * of the picture's height ({@code whole}: the whole ring fills its width instead).
     */
    static Scene scene(double major, double ratio, Vec3 centre, double distance, double elevation, boolean whole) {
        double minor = ratio * major, d = distance * major;
        Vec3 front = centre.plus(new Vec3(0, 0, major));
        Vec3 eye = front.plus(new Vec3(0, d * Math.sin(elevation), d * Math.cos(elevation)));
        Vec3 look = whole ? centre : front;
        double fov = whole ? Math.toDegrees(2 * Math.atan(1.3 * major / (d + major)))
                : Math.toDegrees(2 * Math.atan(3 * minor / d * W / H));
        Shape torus = Transformed.of(new Torus(major, minor), Transform.translate(centre));
        return HardScenes.scene(W, new Camera(eye, look, Vec3.Y, fov), 0.2,
                List.of(HardScenes.light(new Vec3(0.3, 1, 0.5), 0.8)),
                List.of(HardScenes.object("torus", torus, HardScenes.WHITE))).withSettings(
                        raytracer.scene.RenderSettings.DEFAULT.withSize(W, H));
    }

    /**
     * The distance of the ray's line from the core circle {@code major (cos p, 0, sin p)} about
     * {@code centre}: {@code |(C(p) - o) x d|} minimised over {@code p}, by sampling and then
     * golden-section search around each local minimum. Shares nothing with the program's torus.
     */
    static double lineToCircle(Ray ray, Vec3 centre, double major) {
        double ox = (ray.ox - centre.x()) / major, oy = (ray.oy - centre.y()) / major,
                oz = (ray.oz - centre.z()) / major;
        int n = 256;
        double best = Double.POSITIVE_INFINITY;
        double[] f = new double[n];
        for (int i = 0; i < n; i++) {
            f[i] = distance(ox, oy, oz, ray, 2 * Math.PI * i / n);
        }
        for (int i = 0; i < n; i++) {
            if (f[i] <= f[(i + n - 1) % n] && f[i] <= f[(i + 1) % n]) { // a local minimum: refine it
                double a = 2 * Math.PI * (i - 1) / n, b = 2 * Math.PI * (i + 1) / n;
                double g = (Math.sqrt(5) - 1) / 2;
                for (int k = 0; k < 80; k++) {
                    double c = b - g * (b - a), d = a + g * (b - a);
                    if (distance(ox, oy, oz, ray, c) < distance(ox, oy, oz, ray, d)) {
                        b = d;
                    } else {
                        a = c;
                    }
                }
                best = Math.min(best, distance(ox, oy, oz, ray, 0.5 * (a + b)));
            }
        }
        return best * major;
    }

    private static double distance(double ox, double oy, double oz, Ray r, double p) {
        double cx = Math.cos(p) - ox, cy = -oy, cz = Math.sin(p) - oz;
        double x = cy * r.dz - cz * r.dy, y = cz * r.dx - cx * r.dz, z = cx * r.dy - cy * r.dx;
        return Math.sqrt(x * x + y * y + z * z);
    }

    /** What an image shows against the exact classification. */
    record Coverage(int hits, int holes, int speckles, int offSurface, double worst) {
        boolean exact() {
            return holes == 0 && speckles == 0 && offSurface == 0;
        }
    }

    /** The shape's answers on the primary rays of the scene, against the exact classification. */
    static Coverage measure(Scene scene, Shape shape, Vec3 centre, double major, double minor) {
        return measure(scene, shape, centre, major, minor, null);
    }

    /** The same, marking the pixels that break the criterion in {@code marks} (when not null). */
    static Coverage measure(Scene scene, Shape shape, Vec3 centre, double major, double minor, boolean[] marks) {
        PrimaryRays rays = new PrimaryRays(scene.camera(), W, H);
        int hits = 0, holes = 0, speckles = 0, off = 0;
        double worst = 0;
        for (int j = 0; j < H; j++) {
            for (int i = 0; i < W; i++) {
                Ray ray = rays.through(i + 0.5, j + 0.5);
                double t = shape.intersect(ray, Double.POSITIVE_INFINITY, 0);
                double d = lineToCircle(ray, centre, major);
                boolean hit = t < Double.POSITIVE_INFINITY;
                hits += hit ? 1 : 0;
                boolean wrong = false;
                if (!hit && d < minor * (1 - 1e-7)) {
                    holes++;
                    wrong = true;
                }
                if (hit && d > minor * (1 + 1e-7)) {
                    speckles++;
                    wrong = true;
                }
                if (marks != null) {
                    marks[j * W + i] = wrong;
                }
                if (hit) {
                    SurfacePoint sp = shape.surfaceAt(ray, t, 0);
                    // o + t d, whose own rounding is a few ulps of its coordinates.
                    Vec3 p = ray.at(t);
                    Vec3 q = p.minus(centre);
                    double rho = Math.hypot(q.x(), q.z());
                    double dist = Math.hypot(rho - major, q.y());
                    worst = Math.max(worst, Math.abs(dist - minor) / minor);
                    if (!(Math.abs(dist - minor) <= 1e-9 * minor + 4 * Math.ulp(p.maxAbs())) || !sp.normal().isFinite()) {
                        off++;
                    }
                }
            }
        }
        return new Coverage(hits, holes, speckles, off, worst);
    }

    /** The cases of docs/accuracy.md: major, minor / major, centre, distance in majors, elevation, whole ring. */
    static final String[] CASES = {
        "1, 0.1, 0, 2, 0.05, false",
        "1, 0.01, 0, 2, 0.05, false",
        "1, 0.01, 0, 2, 0.005, false",
        "1, 0.001, 0, 2, 0.05, false",
        "1, 0.001, 0, 2, 0.005, false",
        "1, 0.01, 0, 3, 0.08, true",
        "0.01, 0.01, 0, 2, 0.005, false",
        "1e4, 0.001, 0, 2, 0.005, false",
        "1, 0.25, 0, 1e4, 0.3, true",
        "1, 0.25, 1e6, 1e4, 0.3, true",
        "1, 0.001, 1e6, 2, 0.05, false",
    };

    static Coverage run(String c, boolean textbook) {
        String[] f = c.split(",\\s*");
        double major = Double.parseDouble(f[0]), ratio = Double.parseDouble(f[1]), at = Double.parseDouble(f[2]);
        Vec3 centre = new Vec3(at, -at, at);
        Scene s = scene(major, ratio, centre, Double.parseDouble(f[3]), Double.parseDouble(f[4]),
                Boolean.parseBoolean(f[5]));
        Shape shape = s.objects().get(0).shape();
        return measure(s, textbook ? Textbook.of(shape, 0) : shape, centre, major, ratio * major);
    }

    /** The shape's coverage on case {@code c}, marking the wrong pixels. */
    static Coverage run(String c, boolean textbook, boolean[] marks) {
        String[] f = c.split(",\\s*");
        double major = Double.parseDouble(f[0]), ratio = Double.parseDouble(f[1]), at = Double.parseDouble(f[2]);
        Scene s = sceneOf(c);
        Shape shape = s.objects().get(0).shape();
        return measure(s, textbook ? Textbook.of(shape, 0) : shape, new Vec3(at, -at, at), major, ratio * major, marks);
    }

    static Scene sceneOf(String c) {
        String[] f = c.split(",\\s*");
        double at = Double.parseDouble(f[2]);
        return scene(Double.parseDouble(f[0]), Double.parseDouble(f[1]), new Vec3(at, -at, at),
                Double.parseDouble(f[3]), Double.parseDouble(f[4]), Boolean.parseBoolean(f[5]));
    }

    static java.util.stream.Stream<String> cases() {
        return java.util.Arrays.stream(CASES);
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("cases")
    void everyPixelAgreesWithTheExactClassification(String c) {
        Coverage ours = run(c, false);
        assertTrue(ours.hits() > 100, "the torus is in view: " + ours);
        assertTrue(ours.exact(), "program: " + ours);
        assertEquals(0, Renders.project(sceneOf(c)).nonFinite());
    }

    /** The textbook method on the same rays: a row of holes edge-on, nothing at all small, noise far away. */
    @ParameterizedTest(name = "textbook, {0}")
    @CsvSource(delimiter = ';', value = {"1, 0.01, 0, 2, 0.005, false; 100", "0.01, 0.01, 0, 2, 0.005, false; 6000",
        "1, 0.25, 0, 1e4, 0.3, true; 3000"})
    void theTextbookMethodFails(String c, int atLeast) {
        Coverage textbook = run(c, true);
        assertTrue(textbook.holes() + textbook.speckles() >= atLeast, "textbook: " + textbook);
    }
}
