package raytracer.hardcases;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.math.BigDecimal;
import java.util.Random;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.lifecycle.AfterContainer;
import raytracer.geometry.Ray;
import raytracer.geometry.Triangle;
import raytracer.math.Vec3;

/**
 * The project's watertight ray/triangle test against the exact intersection (BigDecimal, see
 * {@link Exact}), with Moller-Trumbore (absolute determinant epsilon 1e-8, no t epsilon)
 * measured on the same rays. Rays are aimed at points well inside the triangle (every
 * barycentric weight at least 0.02), so every one of them must hit. Reported, as for spheres:
 * the forward error of {@code t} in ulps, and the backward error, the distance of the exact point
 * {@code o + t d} from the triangle's plane in ulps of {@code M = max |v_i - o|}, the scale of
 * the computation. The condition number of t is {@code kappa = M / (t |n.d|)}: it grows as the
 * ray grazes the plane or as the triangle gets small against its distance from the origin.
 */
class TriangleIntersectionProperties {

    static final ErrorStats STATS = new ErrorStats("triangle-intersection");

    record Config(String family, Vec3 a, Vec3 b, Vec3 c, Ray ray) {
    }

    static Vec3 point(Vec3 a, Vec3 b, Vec3 c, Random r) {
        double wa = 0.02 + 0.96 * r.nextDouble(), wb = 0.02 + (0.96 - wa + 0.02) * r.nextDouble();
        wb = Math.min(wb, 0.98 - wa);
        return a.times(wa).plus(b.times(wb)).plus(c.times(1 - wa - wb));
    }

    /** A triangle of size {@code size} at {@code at}, a ray from {@code eye}-distance at an interior point. */
    static Config make(String family, Random r, double size, Vec3 at, double eyeDistance, double grazing) {
        Vec3 u = SphereIntersectionProperties.unit(r), v = u.cross(SphereIntersectionProperties.unit(r)).normalized();
        Vec3 w = u.cross(v);
        Vec3 a = at, b = at.plus(u.times(size)), c = at.plus(u.times(size * r.nextDouble())).plus(v.times(size * (0.2 + r.nextDouble())));
        Vec3 target = point(a, b, c, r);
        Vec3 dir;
        if (grazing > 0) { // at angle `grazing` from the plane, within it in a random direction
            double phi = 2 * Math.PI * r.nextDouble();
            Vec3 inPlane = u.times(Math.cos(phi)).plus(v.times(Math.sin(phi)));
            dir = inPlane.times(Math.cos(grazing)).minus(w.times(Math.sin(grazing))).normalized();
        } else {
            dir = SphereIntersectionProperties.unit(r);
        }
        Vec3 eye = target.minus(dir.times(eyeDistance));
        return new Config(family, a, b, c, new Ray(eye, target.minus(eye).normalized()));
    }

    @Provide
    Arbitrary<Config> random() {
        return Arbitraries.randomValue(r -> make("random", r, 0.5 + 5 * r.nextDouble(),
                SphereIntersectionProperties.unit(r).times(10 * r.nextDouble()), 1 + 20 * r.nextDouble(), 0));
    }

    @Provide
    Arbitrary<Config> farAway() {
        return Arbitraries.randomValue(r -> {
            double d = SphereIntersectionProperties.log10Uniform(r, 3, 9);
            return make("far-away (size 1 at 1e3..1e9)", r, 1, SphereIntersectionProperties.unit(r).times(d), d, 0);
        });
    }

    @Provide
    Arbitrary<Config> tiny() {
        return Arbitraries.randomValue(r -> {
            double size = SphereIntersectionProperties.log10Uniform(r, -9, -3);
            return make("tiny (1e-9..1e-3 at 1)", r, size, SphereIntersectionProperties.unit(r), 10 * size, 0);
        });
    }

    @Provide
    Arbitrary<Config> grazing() {
        return Arbitraries.randomValue(r -> make("grazing (1e-8..1e-1 rad)", r, 1,
                SphereIntersectionProperties.unit(r).times(3 * r.nextDouble()), 2 + 10 * r.nextDouble(),
                SphereIntersectionProperties.log10Uniform(r, -8, -1)));
    }

    @Property(tries = 1500, seed = "20240611")
    void randomTriangles(@ForAll("random") Config cfg) {
        check(cfg);
    }

    @Property(tries = 1500, seed = "20240612")
    void farAwayTriangles(@ForAll("farAway") Config cfg) {
        check(cfg);
    }

    @Property(tries = 1500, seed = "20240613")
    void tinyTriangles(@ForAll("tiny") Config cfg) {
        check(cfg);
    }

    @Property(tries = 1500, seed = "20240614")
    void grazingRays(@ForAll("grazing") Config cfg) {
        check(cfg);
    }

    static final double MAX_BACKWARD_ULPS = 4, MAX_FORWARD_ULPS_PER_KAPPA = 8;

    static void check(Config cfg) {
        if (Triangle.checkedNormal(cfg.a(), cfg.b(), cfg.c()) == null) {
            return;
        }
        Triangle tri = new Triangle(cfg.a(), cfg.b(), cfg.c());
        BigDecimal[] exact = Exact.triangle(cfg.ray(), cfg.a(), cfg.b(), cfg.c());
        double ours = tri.intersect(cfg.ray(), Double.POSITIVE_INFINITY, 0);
        double textbook = Textbook.triangle(cfg.ray(), Double.POSITIVE_INFINITY, cfg.a(), cfg.b(), cfg.c(), 0);
        Vec3 o = cfg.ray().origin();
        double m = Math.max(cfg.a().minus(o).maxAbs(), Math.max(cfg.b().minus(o).maxAbs(), cfg.c().minus(o).maxAbs()));
        double scale = Math.ulp(m);
        double t = exact[0].doubleValue();
        double kappa = Math.max(1, m / (t * Math.abs(tri.normal().dot(cfg.ray().direction()))));
        record("ours", cfg, ours, exact[0], scale, kappa);
        record("textbook", cfg, textbook, exact[0], scale, kappa);
        assertTrue(ours < Double.POSITIVE_INFINITY, "missed: " + cfg);
        double forward = Exact.ulps(ours, exact[0]);
        assertTrue(forward <= MAX_FORWARD_ULPS_PER_KAPPA * kappa, "t off by " + forward + " ulps, kappa " + kappa);
        double backward = backward(cfg, ours) / scale;
        assertTrue(backward <= MAX_BACKWARD_ULPS, "off the plane by " + backward + " ulps: " + cfg);
    }

    static void record(String method, Config cfg, double t, BigDecimal exact, double scale, double kappa) {
        if (!(t < Double.POSITIVE_INFINITY)) {
            STATS.record(method, cfg.family(), 0, 0, kappa, true);
        } else {
            STATS.record(method, cfg.family(), Exact.ulps(t, exact), backward(cfg, t) / scale, kappa, false);
        }
    }

    /** Distance of the exact point o + t d from the triangle's plane. */
    static double backward(Config cfg, double t) {
        Ray ray = cfg.ray();
        BigDecimal bt = Exact.bd(t);
        BigDecimal x = Exact.bd(ray.ox).add(bt.multiply(Exact.bd(ray.dx)));
        BigDecimal y = Exact.bd(ray.oy).add(bt.multiply(Exact.bd(ray.dy)));
        BigDecimal z = Exact.bd(ray.oz).add(bt.multiply(Exact.bd(ray.dz)));
        return Exact.triangleDistance(new BigDecimal[] {x, y, z}, cfg.a(), cfg.b(), cfg.c()).abs().doubleValue();
    }

    @AfterContainer
    static void report() {
        STATS.write();
    }
}
