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
import raytracer.geometry.Sphere;
import raytracer.math.Vec3;

/**
 * The project's ray/sphere intersection against the exact roots (BigDecimal, see {@link Exact})
 * over four families of configurations, with the textbook quadratic (no epsilon) measured on the
 * same rays. Two errors are reported:
 * <ul>
 * <li>the forward error of {@code t}, in ulps of the exact root;</li>
 * <li>the backward error: how far the exact point {@code o + t d} of the computed {@code t} lies
 * from the sphere, in ulps of {@code |o - c|}, the scale of the computation. Near-tangent rays
 * are ill-conditioned (the root moves by {@code |f| eps r / sqrt(disc)} when the inputs move by
 * one ulp), so there only this error says whether the method is sound.</li>
 * </ul>
 * A miss is a ray that the exact roots say hits (with a margin) but the method does not.
 *
 * <p>The project's method is asserted backward stable (its point within 4 ulps of the surface),
 * and its forward error within 8 ulps times the root's condition number
 * {@code kappa = |f| / (half chord)}, which is 1 to 20 for rays well inside the disc and grows
 * without bound toward the rim.
 */
class SphereIntersectionProperties {

    static final ErrorStats STATS = new ErrorStats("sphere-intersection");

    /** A sphere and a ray that the exact arithmetic says hits it. */
    record Config(String family, Vec3 centre, double radius, Ray ray) {
    }

    static double log10Uniform(Random r, double lo, double hi) {
        return Math.pow(10, lo + (hi - lo) * r.nextDouble());
    }

    static Vec3 unit(Random r) {
        while (true) {
            Vec3 v = new Vec3(2 * r.nextDouble() - 1, 2 * r.nextDouble() - 1, 2 * r.nextDouble() - 1);
            double l = v.length();
            if (l > 0.1 && l <= 1) {
                return v.normalized();
            }
        }
    }

    /** A ray from {@code o} at a point of the sphere's visible hemisphere. */
    static Ray aimedAt(Random r, Vec3 o, Vec3 c, double radius) {
        Vec3 toEye = o.minus(c).normalized();
        Vec3 n;
        do {
            n = unit(r);
        } while (n.dot(toEye) < 0.05);
        return new Ray(o, c.plus(n.times(radius)).minus(o).normalized());
    }

    @Provide
    Arbitrary<Config> random() {
        return Arbitraries.randomValue(r -> {
            double radius = log10Uniform(r, -1, 1);
            Vec3 c = unit(r).times(10 * r.nextDouble());
            Vec3 o = c.plus(unit(r).times(radius * (1.5 + 20 * r.nextDouble())));
            return new Config("random", c, radius, aimedAt(r, o, c, radius));
        });
    }

    @Provide
    Arbitrary<Config> nearTangent() {
        return Arbitraries.randomValue(r -> {
            double radius = log10Uniform(r, -1, 1);
            Vec3 c = unit(r).times(10 * r.nextDouble());
            Vec3 u = unit(r), v = u.cross(unit(r)).normalized();
            Vec3 o = c.plus(u.times(radius * (2 + 20 * r.nextDouble())));
            // Aimed at a point whose distance from the centre is r (1 - 10^-k), k up to 14.
            Vec3 target = c.plus(v.times(radius * (1 - log10Uniform(r, -14, -1))));
            return new Config("near-tangent", c, radius, new Ray(o, target.minus(o).normalized()));
        });
    }

    @Provide
    Arbitrary<Config> farAway() {
        return Arbitraries.randomValue(r -> {
            double distance = log10Uniform(r, 3, 12);
            double radius = distance * log10Uniform(r, -12, -2);
            Vec3 o = unit(r).times(r.nextDouble());
            Vec3 c = o.plus(unit(r).times(distance));
            return new Config("far-away (r/D 1e-12..1e-2)", c, radius, aimedAt(r, o, c, radius));
        });
    }

    @Provide
    Arbitrary<Config> tiny() {
        return Arbitraries.randomValue(r -> {
            double radius = log10Uniform(r, -12, -4);
            Vec3 c = unit(r).times(1 + r.nextDouble());
            Vec3 o = c.plus(unit(r).times(radius * (1.5 + 100 * r.nextDouble())));
            return new Config("tiny (r 1e-12..1e-4 at 1)", c, radius, aimedAt(r, o, c, radius));
        });
    }

    @Property(tries = 1500, seed = "20240601")
    void randomConfigurations(@ForAll("random") Config cfg) {
        check(cfg);
    }

    @Property(tries = 1500, seed = "20240602")
    void nearTangentRays(@ForAll("nearTangent") Config cfg) {
        check(cfg);
    }

    @Property(tries = 1500, seed = "20240603")
    void farAwaySpheres(@ForAll("farAway") Config cfg) {
        check(cfg);
    }

    @Property(tries = 1500, seed = "20240604")
    void tinySpheres(@ForAll("tiny") Config cfg) {
        check(cfg);
    }

    static final double MAX_BACKWARD_ULPS = 4, MAX_FORWARD_ULPS_PER_KAPPA = 8;

    /** Checks the project's t against the exact root; records both methods. */
    static void check(Config cfg) {
        BigDecimal[] roots = Exact.sphereRoots(cfg.ray(), cfg.centre(), cfg.radius());
        if (roots == null) {
            return; // rounding of the aim put the ray beside the sphere: nothing to compare
        }
        BigDecimal exact = roots[0].signum() > 0 ? roots[0] : roots[1];
        // A chord shorter than 1e-6 of the distance is a graze that rounding may decide either way.
        boolean clearHit = roots[1].subtract(roots[0]).doubleValue() > 1e-6 * exact.doubleValue();
        Sphere s = new Sphere(cfg.centre(), cfg.radius());
        double ours = s.intersect(cfg.ray(), Double.POSITIVE_INFINITY, 0);
        double textbook = Textbook.sphere(cfg.ray(), Double.POSITIVE_INFINITY, cfg.centre().x(), cfg.centre().y(),
                cfg.centre().z(), cfg.radius(), 0);
        double scale = Math.ulp(cfg.ray().origin().minus(cfg.centre()).length());
        double halfChord = roots[1].subtract(roots[0]).doubleValue() / 2;
        double kappa = Math.max(1, cfg.ray().origin().minus(cfg.centre()).length() / halfChord);
        record("ours", cfg, ours, exact, scale, kappa, clearHit);
        record("textbook", cfg, textbook, exact, scale, kappa, clearHit);
        if (ours < Double.POSITIVE_INFINITY) {
            double forward = Exact.ulps(ours, exact);
            double backward = backward(cfg, ours) / scale;
            assertTrue(forward <= MAX_FORWARD_ULPS_PER_KAPPA * kappa, "t off by " + forward + " ulps: " + cfg);
            assertTrue(backward <= MAX_BACKWARD_ULPS, "point off the surface by " + backward + " ulps: " + cfg);
        } else {
            assertTrue(!clearHit, "missed a clear hit: " + cfg);
        }
    }

    static void record(String method, Config cfg, double t, BigDecimal exact, double scale, double kappa,
                       boolean clearHit) {
        if (t == Double.POSITIVE_INFINITY || !Double.isFinite(t)) {
            STATS.record(method, cfg.family(), 0, 0, kappa, clearHit);
            return;
        }
        STATS.record(method, cfg.family(), Exact.ulps(t, exact), backward(cfg, t) / scale, kappa, false);
    }

    /** |‖o + t d - c‖ - r|, with o + t d exact. */
    static double backward(Config cfg, double t) {
        Ray ray = cfg.ray();
        BigDecimal bt = Exact.bd(t);
        BigDecimal x = Exact.bd(ray.ox).add(bt.multiply(Exact.bd(ray.dx))).subtract(Exact.bd(cfg.centre().x()));
        BigDecimal y = Exact.bd(ray.oy).add(bt.multiply(Exact.bd(ray.dy))).subtract(Exact.bd(cfg.centre().y()));
        BigDecimal z = Exact.bd(ray.oz).add(bt.multiply(Exact.bd(ray.dz))).subtract(Exact.bd(cfg.centre().z()));
        return x.pow(2).add(y.pow(2)).add(z.pow(2)).sqrt(Exact.MC).subtract(Exact.bd(cfg.radius())).abs().doubleValue();
    }

    @AfterContainer
    static void report() {
        STATS.write();
    }
}
