package raytracer.hardcases;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.math.BigDecimal;
import java.nio.file.Path;
import java.util.SplittableRandom;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.api.Test;
import raytracer.geometry.Ray;
import raytracer.geometry.SurfacePoint;
import raytracer.geometry.Triangle;
import raytracer.lang.SceneParser;
import raytracer.math.Vec3;
import raytracer.render.PrimaryRays;
import raytracer.scene.Scene;

/**
 * Hard case 6: needle triangles (aspect ratio 1e6) and very small triangles are hit where they
 * are, and nowhere else; degenerate triangles are refused.
 *
 * <p>A needle's width must itself be representable where it lies: a sliver 1e-15 wide at
 * distance 1 from the origin is only ten ulps of its own coordinates wide, and rounding its
 * vertices moves its edges by as much. The sizes below keep the width at 1e4 ulps or more.
 */
class NeedleTriangleTest {

    static final int N = 400;

    /** A triangle of the given kind and size, turned and placed at random. */
    static Triangle make(SplittableRandom rnd, String kind, double size, double distance) {
        Vec3 u = SphereRootsTest.unit(rnd), v = u.cross(SphereRootsTest.unit(rnd)).normalized();
        Vec3 at = SphereRootsTest.unit(rnd).times(distance);
        double a = 1e-6;
        double[][] uv = switch (kind) {
            case "sliver" -> new double[][] {{0, 0}, {1, 0}, {0.5, a}};   // flat: angles ~0, ~0, ~180
            case "spike" -> new double[][] {{0, 0}, {a, 0}, {a / 2, 1}};  // thin: angles ~90, ~90, ~0
            default -> new double[][] {{0, 0}, {1, 0}, {0.3, 0.8}};       // an ordinary triangle
        };
        Vec3[] p = new Vec3[3];
        for (int i = 0; i < 3; i++) {
            p[i] = at.plus(u.times(uv[i][0] * size)).plus(v.times(uv[i][1] * size));
        }
        return new Triangle(p[0], p[1], p[2]);
    }

    static Vec3 point(Triangle t, double wa, double wb) {
        double wc = 1 - wa - wb;
        return t.v0().times(wa).plus(t.v1().times(wb)).plus(t.v2().times(wc));
    }

    record Outcome(int missedInside, int hitOutside, double worstT) {
    }

    /**
     * Rays from random eyes at points inside the triangle (barycentric weights at least 0.05)
     * and outside it (one weight at most -0.05): how many of the first miss and of the second hit,
     * and the largest relative error of t against the exact intersection.
     */
    static Outcome shoot(SplittableRandom rnd, Triangle tri, boolean textbook, double eyeDistance) {
        int missed = 0, wrongHit = 0;
        double worst = 0;
        for (int i = 0; i < N; i++) {
            double wa = rnd.nextDouble(0.05, 0.9), wb = rnd.nextDouble(0.05, 0.95 - wa);
            boolean inside = rnd.nextBoolean();
            Vec3 target = inside ? point(tri, wa, wb) : point(tri, -rnd.nextDouble(0.05, 1), wb);
            Vec3 centre = point(tri, 1 / 3.0, 1 / 3.0);
            Vec3 eye = centre.plus(SphereRootsTest.unit(rnd).times(eyeDistance));
            Ray ray = new Ray(eye, target.minus(eye).normalized());
            double t = textbook ? Textbook.of(tri).intersect(ray, Double.POSITIVE_INFINITY, 0)
                    : tri.intersect(ray, Double.POSITIVE_INFINITY, 0);
            BigDecimal[] exact = Exact.triangle(ray, tri.v0(), tri.v1(), tri.v2());
            if (inside && t == Double.POSITIVE_INFINITY) {
                missed++;
            }
            if (!inside && t < Double.POSITIVE_INFINITY) {
                wrongHit++;
            }
            if (inside && t < Double.POSITIVE_INFINITY) {
                worst = Math.max(worst, SphereRootsTest.relative(t, exact[0]));
            }
        }
        return new Outcome(missed, wrongHit, worst);
    }

    @ParameterizedTest(name = "{0} of size {1} at {2} seen from {3}")
    @CsvSource({"sliver, 1, 0, 3", "spike, 1, 0, 3", "sliver, 1e-3, 1e3, 1", "spike, 1e-3, 1e3, 1",
        "sliver, 1e3, 1e6, 1e4", "spike, 1e-6, 1, 1e-5", "ordinary, 1e-9, 1, 1", "ordinary, 1e-6, 1e3, 1",
        "sliver, 1e-6, 1, 1e-5", "sliver, 1e-9, 0, 1e-8"})
    void hitWhereTheyAre(String kind, double size, double distance, double eye) {
        SplittableRandom rnd = new SplittableRandom(kind.hashCode() + Double.hashCode(size));
        Triangle tri = make(rnd, kind, size, distance);
        Outcome ours = shoot(new SplittableRandom(11), tri, false, eye);
        assertEquals(0, ours.missedInside(), ours.toString());
        assertEquals(0, ours.hitOutside(), ours.toString());
        assertTrue(ours.worstT() < 1e-9, ours.toString());
        // The hit point lies on the triangle's plane, to a few ulps of the triangle's coordinates.
        Vec3 c = point(tri, 1 / 3.0, 1 / 3.0);
        Vec3 eyePoint = c.plus(tri.normal().times(eye)).plus(tri.v1().minus(tri.v0()).times(0.25));
        Ray ray = new Ray(eyePoint, c.minus(eyePoint).normalized());
        SurfacePoint sp = tri.surfaceAt(ray, tri.intersect(ray, Double.POSITIVE_INFINITY, 0), 0);
        double off = Exact.triangleDistance(sp.point(), tri.v0(), tri.v1(), tri.v2()).abs().doubleValue();
        assertTrue(off <= 16 * Math.ulp(sp.magnitude()), off + " off the plane");
    }

    /** Moller-Trumbore's absolute epsilon on det (|e1 x e2 . d|, an area) drops small triangles. */
    @ParameterizedTest(name = "{0} of size {1} at {2} seen from {3}")
    @CsvSource({"spike, 1e-3, 1e3, 1", "ordinary, 1e-6, 1e3, 1", "ordinary, 1e-9, 1, 1", "sliver, 1e-3, 1e3, 1"})
    void mollerTrumboreMissesThem(String kind, double size, double distance, double eye) {
        SplittableRandom rnd = new SplittableRandom(kind.hashCode() + Double.hashCode(size));
        Triangle tri = make(rnd, kind, size, distance);
        Outcome textbook = shoot(new SplittableRandom(11), tri, true, eye);
        assertTrue(textbook.missedInside() > N / 4, textbook.toString());
    }

    @Test
    void degenerateTrianglesAreRefused() {
        Vec3 a = new Vec3(1, 2, 3), b = new Vec3(4, 5, 6);
        Vec3[][] degenerate = {
            {a, a, b}, {a, b, b}, {a, b, a},                                  // coincident vertices
            {a, b, new Vec3(7, 8, 9)}, {new Vec3(7, 8, 9), a, b}, {a, new Vec3(7, 8, 9), b}, // collinear
            {a, b, a.plus(b.minus(a).times(0.5)).plus(new Vec3(0, 0, 1e-15))}, // collinear within rounding
            {Vec3.ZERO, new Vec3(1e-300, 0, 0), new Vec3(0, 1e-300, 0).times(1e-20)},
        };
        for (Vec3[] t : degenerate) {
            assertNull(Triangle.checkedNormal(t[0], t[1], t[2]));
            assertThrows(IllegalArgumentException.class, () -> new Triangle(t[0], t[1], t[2]));
        }
        assertThrows(IllegalArgumentException.class, () -> new Triangle(a, b, new Vec3(Double.NaN, 0, 0)));
        assertThrows(IllegalArgumentException.class, () -> new Triangle(a, b, new Vec3(0, Double.POSITIVE_INFINITY, 0)));
        assertThrows(IllegalArgumentException.class,
                () -> new Triangle(new Vec3(-1e308, 0, 0), new Vec3(1e308, 0, 0), new Vec3(0, 1, 0)));
        // The test does not depend on the order of the vertices, and needles are not degenerate.
        Vec3 p = new Vec3(0, 0, 0), q = new Vec3(1, 0, 0), r = new Vec3(0.5, 1e-9, 0);
        for (Vec3[] t : new Vec3[][] {{p, q, r}, {q, r, p}, {r, p, q}, {q, p, r}}) {
            Vec3 n = Triangle.checkedNormal(t[0], t[1], t[2]);
            assertEquals(1.0, Math.abs(n.z()));
        }
        assertEquals(1.0, Triangle.checkedNormal(p, new Vec3(1e-6, 0, 0), new Vec3(0.5e-6, 1, 0)).z());
        // Tiny and huge triangles have exact normals too.
        assertEquals(1.0, Triangle.checkedNormal(p, new Vec3(1e-300, 0, 0), new Vec3(0, 1e-300, 0)).z());
        assertEquals(1.0, Triangle.checkedNormal(p, new Vec3(1e300, 0, 0), new Vec3(0, 1e300, 0)).z());
    }

    /** Pixels whose ray the exact arithmetic puts inside the scene's one triangle, and the render's hits. */
    record Coverage(int exact, int wrong, int nearEdge) {
    }

    static Coverage coverage(Scene scene, Image img) {
        Triangle tri = (Triangle) scene.objects().get(0).shape();
        int w = scene.settings().width();
        PrimaryRays rays = new PrimaryRays(scene.camera(), w, w);
        int exact = 0, wrong = 0, near = 0;
        for (int j = 0; j < w; j++) {
            for (int i = 0; i < w; i++) {
                BigDecimal[] e = Exact.triangle(rays.through(i + 0.5, j + 0.5), tri.v0(), tri.v1(), tri.v2());
                double min = Math.min(e[1].doubleValue(), Math.min(e[2].doubleValue(), e[3].doubleValue()));
                boolean inside = min > 0, hit = img.value(j * w + i, 0) > 0;
                if (inside) {
                    exact++;
                }
                if (Math.abs(min) < 1e-9) {
                    near++; // within 1e-9 of the triangle's size from an edge: either is right
                } else if (inside != hit) {
                    wrong++;
                }
            }
        }
        return new Coverage(exact, wrong, near);
    }

    @Test
    void theSceneFilesShowTheNeedleAndTheTinyTriangleWhereTheyAre() throws Exception {
        Scene needle = SceneParser.parse(Path.of("scenes/hard/needles.scene"));
        Coverage n = coverage(needle, Renders.project(needle));
        assertTrue(n.exact() > 64 * 10, n.toString()); // a band some 13 pixels wide
        assertEquals(0, n.wrong(), n.toString());
        Scene tiny = SceneParser.parse(Path.of("scenes/hard/tiny-triangle.scene"));
        Coverage t = coverage(tiny, Renders.project(tiny));
        assertTrue(t.exact() > 100, t.toString());
        assertEquals(0, t.wrong(), t.toString());
        // Moller-Trumbore sees the needle, whose det is 1e-6, but not the tiny triangle (det 1e-18).
        assertEquals(0, coverage(needle, Renders.textbookShapes(needle)).wrong());
        assertEquals(t.exact(), coverage(tiny, Renders.textbookShapes(tiny)).wrong());
    }
}
