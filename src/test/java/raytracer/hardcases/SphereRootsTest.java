package raytracer.hardcases;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.math.BigDecimal;
import java.nio.file.Path;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import raytracer.geometry.Ray;
import raytracer.geometry.Sphere;
import raytracer.lang.SceneParser;
import raytracer.math.Vec3;
import raytracer.scene.Scene;

/**
 * Hard case 3: rays tangent to a sphere, rays starting inside it, and rays starting exactly on
 * its surface. The right root is, for a ray starting
 * <ul>
 * <li>inside: the exit, the one positive root;</li>
 * <li>on the surface and leaving it outward: none (the root at the origin is the origin itself);</li>
 * <li>on the surface and going inward: the far side, at the chord's length, never a spurious
 *     {@code t} near 0;</li>
 * <li>tangent: the tangent point, or a miss (which of the two is decided by rounding, at the
 *     scale of the origin's own rounding);</li>
 * </ul>
 * and nothing is ever NaN. "On the surface" means within the rounding error of
 * {@code |f|^2 - r^2}, about 8 ulps of the radius: the tests use centres within one radius of the
 * origin of coordinates so that rounded surface points are that close, and exact surface points
 * for far centres.
 */
class SphereRootsTest {

    static final int N = 400;

    static Vec3 unit(SplittableRandom rnd) {
        while (true) {
            Vec3 v = new Vec3(rnd.nextDouble(-1, 1), rnd.nextDouble(-1, 1), rnd.nextDouble(-1, 1));
            double l = v.length();
            if (l > 0.1 && l <= 1) {
                return v.normalized();
            }
        }
    }

    static Vec3 centre(SplittableRandom rnd, double r) {
        return new Vec3(rnd.nextDouble(-r, r), rnd.nextDouble(-r, r), rnd.nextDouble(-r, r));
    }

    /** A unit direction making an angle with {@code n} whose cosine is {@code cos} (sign included). */
    static Vec3 withCosine(SplittableRandom rnd, Vec3 n, double cos) {
        Vec3 t = n.cross(unit(rnd)).normalized();
        return n.times(cos).plus(t.times(Math.sqrt(1 - cos * cos))).normalized();
    }

    static double textbook(Sphere s, Ray ray, double tMin) {
        return Textbook.sphere(ray, Double.POSITIVE_INFINITY, s.center().x(), s.center().y(), s.center().z(),
                s.radius(), tMin);
    }

    static double relative(double t, BigDecimal exact) {
        return Double.isFinite(t) ? Exact.bd(t).subtract(exact).abs().doubleValue() / exact.abs().doubleValue()
                : Double.POSITIVE_INFINITY;
    }

    @ParameterizedTest(name = "radius {0}")
    @ValueSource(doubles = {1e-6, 1e-5, 1e-3, 1, 1e3, 1e6})
    void aRayLeavingTheSurfaceOutwardHitsNothing(double r) {
        SplittableRandom rnd = new SplittableRandom(1);
        int spurious = 0;
        for (int i = 0; i < N; i++) {
            Vec3 c = centre(rnd, r), n = unit(rnd);
            Sphere s = new Sphere(c, r);
            Ray ray = new Ray(c.plus(n.times(r)), withCosine(rnd, n, rnd.nextDouble(0.01, 1)));
            assertEquals(Double.POSITIVE_INFINITY, s.intersect(ray, Double.POSITIVE_INFINITY, 0), ray.toString());
            if (textbook(s, ray, 0) < Double.POSITIVE_INFINITY) {
                spurious++;
            }
        }
        // Without an epsilon, the textbook's near root is a coin toss at t ~ 1e-16 r.
        assertTrue(spurious > N / 10, "textbook spurious hits: " + spurious);
    }

    @ParameterizedTest(name = "radius {0}")
    @ValueSource(doubles = {1e-6, 1e-5, 1e-3, 1, 1e3, 1e6})
    void aRayEnteringFromTheSurfaceHitsTheFarSide(double r) {
        SplittableRandom rnd = new SplittableRandom(2);
        int textbookWrong = 0, shortChords = 0;
        for (int i = 0; i < N; i++) {
            Vec3 c = centre(rnd, r), n = unit(rnd);
            Sphere s = new Sphere(c, r);
            Ray ray = new Ray(c.plus(n.times(r)), withCosine(rnd, n, -rnd.nextDouble(0.01, 1)));
            BigDecimal far = Exact.sphereRoots(ray, c, r)[1];
            double t = s.intersect(ray, Double.POSITIVE_INFINITY, 0);
            assertTrue(relative(t, far) < 1e-10, ray + ": " + t + " for " + far);
            if (!(relative(textbook(s, ray, Textbook.T_MIN), far) < 1e-10)) {
                textbookWrong++;
            }
            if (far.doubleValue() <= Textbook.T_MIN) {
                shortChords++;
            }
        }
        // The fixed t > 1e-4 drops exactly the chords shorter than 1e-4: all of them for radius 1e-5.
        assertEquals(shortChords, textbookWrong);
        if (r <= 1e-5) {
            assertEquals(N, textbookWrong);
        }
    }

    @Test
    void exactSurfacePointsOfFarSpheres() {
        Vec3 c = new Vec3(1e6, -3e5, 0x1p30);
        Sphere s = new Sphere(c, 0.5);
        for (Vec3 axis : new Vec3[] {Vec3.X, Vec3.Y, Vec3.Z, Vec3.X.negate(), Vec3.Y.negate(), Vec3.Z.negate()}) {
            Vec3 o = c.plus(axis.times(0.5));
            assertEquals(0, Exact.sphereDistance(o, c, 0.5).signum(), "exactly on the surface");
            assertEquals(Double.POSITIVE_INFINITY, s.intersect(new Ray(o, axis), Double.POSITIVE_INFINITY, 0));
            assertEquals(1.0, s.intersect(new Ray(o, axis.negate()), Double.POSITIVE_INFINITY, 0));
            Vec3 slant = axis.negate().plus(new Vec3(0.25, 0.5, -0.125)).normalized();
            double t = s.intersect(new Ray(o, slant), Double.POSITIVE_INFINITY, 0);
            assertTrue(relative(t, Exact.sphereRoots(new Ray(o, slant), c, 0.5)[1]) < 1e-12, "slant " + t);
        }
    }

    @ParameterizedTest(name = "radius {0}")
    @ValueSource(doubles = {1e-6, 1e-5, 1e-3, 1, 1e3, 1e6})
    void aRayFromInsideHitsTheExit(double r) {
        SplittableRandom rnd = new SplittableRandom(3);
        int textbookWrong = 0, shortExits = 0;
        double worst = 0;
        for (int i = 0; i < N; i++) {
            Vec3 c = centre(rnd, r);
            Sphere s = new Sphere(c, r);
            Ray ray = new Ray(c.plus(unit(rnd).times(r * rnd.nextDouble(0, 0.999))), unit(rnd));
            BigDecimal exit = Exact.sphereRoots(ray, c, r)[1];
            double t = s.intersect(ray, Double.POSITIVE_INFINITY, 0);
            worst = Math.max(worst, relative(t, exit));
            if (!(relative(textbook(s, ray, Textbook.T_MIN), exit) < 1e-12)) {
                textbookWrong++;
            }
            if (exit.doubleValue() <= Textbook.T_MIN) {
                shortExits++;
            }
        }
        assertTrue(worst < 1e-12, "relative error " + worst);
        assertEquals(shortExits, textbookWrong);
        if (r <= 1e-5) {
            assertEquals(N, textbookWrong);
        }
    }

    @ParameterizedTest(name = "radius {0}")
    @ValueSource(doubles = {1e-6, 1, 1e6})
    void aTangentRayHitsAtTheTangentPointOrMisses(double r) {
        SplittableRandom rnd = new SplittableRandom(4);
        int hits = 0;
        for (int i = 0; i < N; i++) {
            Vec3 c = centre(rnd, r), n = unit(rnd), d = n.cross(unit(rnd)).normalized();
            double s = r * rnd.nextDouble(1, 10);
            Sphere sphere = new Sphere(c, r);
            Ray ray = new Ray(c.plus(n.times(r)).minus(d.times(s)), d);
            double t = sphere.intersect(ray, Double.POSITIVE_INFINITY, 0);
            assertFalse(Double.isNaN(t));
            if (t < Double.POSITIVE_INFINITY) {
                hits++;
                // The rounding of the origin moves the line by ~1e-16 r; the chord it cuts is then
                // ~1e-8 r long on either side of the tangent point.
                assertTrue(Math.abs(t - s) < 1e-6 * r, t + " vs " + s);
            }
        }
        assertTrue(hits > 0 && hits < N, "both outcomes occur: " + hits);
    }

    @Test
    void anExactlyTangentRayHitsAtTheTangentPoint() {
        Sphere s = new Sphere(Vec3.ZERO, 1);
        assertEquals(10.0, s.intersect(new Ray(-10, 1, 0, 1, 0, 0), Double.POSITIVE_INFINITY, 0));
        assertEquals(9.0, s.intersect(new Ray(0, -0.0, 10, -0.0, 0.0, -1), Double.POSITIVE_INFINITY, 0));
        // Tangent at the origin itself, and leaving a pole along the tangent plane.
        assertEquals(Double.POSITIVE_INFINITY, s.intersect(new Ray(0, 1, 0, 1, 0, 0), Double.POSITIVE_INFINITY, 0));
        assertEquals(Double.POSITIVE_INFINITY, s.intersect(new Ray(0, 0, -1, 0, -1, -0.0), Double.POSITIVE_INFINITY, 0));
    }

    /** Anything finite, however extreme, gives a hit with t > 0 or none; never NaN. */
    @Test
    void neverNaN() {
        SplittableRandom rnd = new SplittableRandom(5);
        // Spheres within the geometry's range (1e100); ray origins anywhere.
        double[] scales = {0, 1e-300, 1e-150, 1e-20, 1, 1e20, 1e50, 1e100};
        double[] origins = {0, 1e-300, 1e-150, 1e-20, 1, 1e20, 1e100, 1e150, 1e300};
        double[] signedZeros = {0.0, -0.0};
        for (int i = 0; i < 20000; i++) {
            double sc = scales[rnd.nextInt(scales.length)], sr = scales[1 + rnd.nextInt(scales.length - 1)];
            Vec3 c = unit(rnd).times(sc);
            Vec3 o = unit(rnd).times(origins[rnd.nextInt(origins.length)]);
            Vec3 d = unit(rnd);
            if (rnd.nextInt(4) == 0) { // axis-aligned, with zeros of either sign
                int k = rnd.nextInt(3);
                double z1 = signedZeros[rnd.nextInt(2)], z2 = signedZeros[rnd.nextInt(2)], one = rnd.nextBoolean() ? 1 : -1;
                d = k == 0 ? new Vec3(one, z1, z2) : k == 1 ? new Vec3(z1, one, z2) : new Vec3(z1, z2, one);
            }
            double t = new Sphere(c, sr * rnd.nextDouble(0.5, 1)).intersect(new Ray(o, d), Double.POSITIVE_INFINITY, 0);
            assertTrue(t > 0, "t = " + t);
        }
    }

    /**
     * The camera on the surface of a mirror sphere of radius 1e-5, looking in: every pixel is
     * {@code kd Ia C sum_(i=0..5) (ks C)^i}, the ray having met the far side at each of the 6
     * surfaces it reaches. The textbook's t > 1e-4 sees nothing at all: every chord is shorter.
     */
    @Test
    void aCameraOnTheSurfaceOfATinyMirrorSphere() throws Exception {
        Scene scene = SceneParser.parse(Path.of("scenes/hard/sphere-surface-camera.scene"));
        Image ours = Renders.project(scene), textbook = Renders.textbookShapes(scene);
        double[] colour = {1, 0.8, 0.6};
        for (int i = 0; i < ours.width * ours.height; i++) {
            for (int c = 0; c < 3; c++) {
                double expected = 0, w = 1;
                for (int bounce = 0; bounce <= 5; bounce++) {
                    expected += w * 0.2 * colour[c];
                    w *= 0.7 * colour[c];
                }
                assertEquals(expected, ours.value(i, c), 1e-14, "pixel " + i);
                assertEquals(0, textbook.value(i, c));
            }
        }
    }
}
