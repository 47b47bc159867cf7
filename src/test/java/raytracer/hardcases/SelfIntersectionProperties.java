package raytracer.hardcases;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.lifecycle.AfterContainer;
import raytracer.geometry.Plane;
import raytracer.geometry.Ray;
import raytracer.geometry.RayOffset;
import raytracer.geometry.Shape;
import raytracer.geometry.Sphere;
import raytracer.geometry.SurfacePoint;
import raytracer.geometry.Triangle;
import raytracer.math.Vec3;

/**
 * What {@link RayOffset} relies on, over spheres, planes and triangles of sizes 1e-6 to 1e9 placed
 * up to 1e12 (and at most 1e8 of their sizes) from the origin: the hit point that {@code surfaceAt} recomputes lies within a few
 * ulps of the true surface (in ulps of the scale RayOffset uses, {@code max(|p|, magnitude)}),
 * and a secondary ray leaving it on the side of the normal, at any angle down to 1e-12 rad from
 * the surface, never hits the shape it leaves.
 */
class SelfIntersectionProperties {

    static final ErrorStats STATS = new ErrorStats("self-intersection");

    record Config(String kind, Shape shape, Ray ray, double grazing) {
    }

    @Provide
    Arbitrary<Config> configs() {
        return Arbitraries.randomValue(r -> {
            double size = SphereIntersectionProperties.log10Uniform(r, -6, 9);
            // At most 1e8 sizes from the origin, so that the shape is still many ulps across.
            double far = Math.min(1e12, size * 1e8);
            Vec3 at = SphereIntersectionProperties.unit(r).times(far * SphereIntersectionProperties.log10Uniform(r, -12, 0));
            Vec3 u = SphereIntersectionProperties.unit(r), v = u.cross(SphereIntersectionProperties.unit(r)).normalized();
            double grazing = r.nextBoolean() ? SphereIntersectionProperties.log10Uniform(r, -12, 0) : Math.PI / 2 * r.nextDouble();
            Vec3 eyeDir = SphereIntersectionProperties.unit(r);
            return switch (r.nextInt(3)) {
                case 0 -> {
                    Sphere s = new Sphere(at, size);
                    Vec3 target = at.plus(eyeDir.times(size));
                    Vec3 eye = at.plus(eyeDir.plus(SphereIntersectionProperties.unit(r).times(0.5)).times(size * 4));
                    yield new Config("sphere", s, new Ray(eye, target.minus(eye).normalized()), grazing);
                }
                case 1 -> {
                    Vec3 n = u.cross(v);
                    Plane p = new Plane(at, n);
                    Vec3 target = at.plus(u.times(size * (2 * r.nextDouble() - 1))).plus(v.times(size * (2 * r.nextDouble() - 1)));
                    Vec3 eye = target.plus(eyeDir.times(size * (0.1 + 10 * r.nextDouble())));
                    yield new Config("plane", p, new Ray(eye, target.minus(eye).normalized()), grazing);
                }
                default -> {
                    Vec3 b = at.plus(u.times(size)), c = at.plus(v.times(size)).plus(u.times(size * r.nextDouble()));
                    Triangle t = new Triangle(at, b, c);
                    double wa = 0.05 + 0.45 * r.nextDouble(), wb = 0.05 + 0.45 * r.nextDouble();
                    Vec3 target = at.times(wa).plus(b.times(wb)).plus(c.times(1 - wa - wb));
                    Vec3 eye = target.plus(eyeDir.times(size * (0.1 + 10 * r.nextDouble())));
                    yield new Config("triangle", t, new Ray(eye, target.minus(eye).normalized()), grazing);
                }
            };
        });
    }

    /** Distance of a point from the shape's exact surface. */
    static double distance(Shape shape, Vec3 p) {
        if (shape instanceof Sphere s) {
            return Exact.sphereDistance(p, s.center(), s.radius()).abs().doubleValue();
        }
        if (shape instanceof Plane pl) {
            return Exact.planeDistance(p, pl.point(), pl.normal()).abs().doubleValue();
        }
        Triangle t = (Triangle) shape;
        return Exact.triangleDistance(p, t.v0(), t.v1(), t.v2()).abs().doubleValue();
    }

    @Property(tries = 3000, seed = "20240621")
    void secondaryRaysNeverHitTheSurfaceTheyLeave(@ForAll("configs") Config cfg) {
        double t = cfg.shape().intersect(cfg.ray(), Double.POSITIVE_INFINITY, 0);
        if (t == Double.POSITIVE_INFINITY) {
            return; // the aim grazed past a sphere
        }
        SurfacePoint sp = cfg.shape().surfaceAt(cfg.ray(), t, 0);
        double scale = Math.ulp(Math.max(sp.point().maxAbs(), sp.magnitude()));
        double off = distance(cfg.shape(), sp.point()) / scale;
        STATS.record("ours", cfg.kind(), 0, off, 1, false);
        assertTrue(off <= RayOffset.OFFSET_ULPS / 4, "hit point " + off + " ulps off the surface");

        Vec3 n = sp.normal();
        if (n.dot(cfg.ray().direction()) > 0) {
            n = n.negate();
        }
        Vec3 origin = RayOffset.origin(sp, n);
        Vec3 tangent = n.cross(cfg.ray().direction());
        tangent = tangent.length() > 0 ? tangent.normalized() : n.cross(Vec3.X.plus(Vec3.Z.times(0.3))).normalized();
        Vec3 out = n.times(Math.sin(cfg.grazing())).plus(tangent.times(Math.cos(cfg.grazing()))).normalized();
        if (!(out.dot(n) > 0)) {
            return;
        }
        Ray shadow = new Ray(origin, out);
        assertEquals(Double.POSITIVE_INFINITY, cfg.shape().intersect(shadow, Double.POSITIVE_INFINITY, 0),
                "self-hit leaving " + cfg.kind() + " at " + cfg.grazing() + " rad: " + shadow);
        Vec3 d = cfg.ray().direction();
        Vec3 mirror = d.minus(n.times(2 * d.dot(n))).normalized();
        assertEquals(Double.POSITIVE_INFINITY, cfg.shape().intersect(new Ray(origin, mirror), Double.POSITIVE_INFINITY, 0),
                "the mirror ray hit its own surface");
    }

    @AfterContainer
    static void report() {
        STATS.write();
    }
}
