package raytracer.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static raytracer.geometry.ShapesTest.assertVec;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import raytracer.math.Transform;
import raytracer.math.Vec3;

/**
 * Shapes seen through a transform: the ray mapped in, the hit mapped out, normals by the inverse
 * transpose, and secondary rays that stay clear of the surface they leave whatever the scales.
 */
class TransformedShapeTest {

    static final double INF = Double.POSITIVE_INFINITY;

    @Test
    void theNormalOfAnEllipsoidIsTheInverseTranspose() {
        // The unit sphere scaled by (2, 1, 1): x^2/4 + y^2 + z^2 = 1. At p = (sqrt 2, sqrt 2 / 2, 0)
        // the gradient (x/2, 2y, 2z) is (sqrt 2 / 2, sqrt 2, 0), along (1, 2, 0) / sqrt 5. A ray
        // coming in along that normal from 3 outside hits p at t = 3 (the body is convex).
        Shape e = new Transformed(new Sphere(Vec3.ZERO, 1), Transform.scale(2, 1, 1));
        Vec3 p = new Vec3(Math.sqrt(2), Math.sqrt(2) / 2, 0), n = new Vec3(1, 2, 0).normalized();
        Ray r = new Ray(p.plus(n.times(3)), n.negate());
        double t = e.intersect(r, INF, 0);
        assertEquals(3, t, 1e-14);
        SurfacePoint s = e.surfaceAt(r, t, 0);
        assertVec(n, s.normal(), 1e-15);
        assertVec(p, s.point(), 1e-15);
        // Not (p - c) / |p - c|, the sphere's rule, which would be along (2, 1, 0).
        assertTrue(s.normal().dot(new Vec3(2, 1, 0).normalized()) < 0.99);
    }

    @Test
    void aRotatedBoxAndATranslatedTorus() {
        // The unit cube rotated 45 degrees about z: its corner (1, -1) goes to (sqrt 2, 0), so a
        // ray along -x at y = 0 meets the corner region... at y = 0.5 it meets the face whose
        // normal is (1, 1)/sqrt 2 (rotated +x) where x + y = sqrt 2: x = sqrt 2 - 0.5.
        Shape box = Box.of(new Vec3(-1, -1, -1), new Vec3(1, 1, 1), Transform.rotateDegrees(new Vec3(0, 0, 45)));
        assertInstanceOf(Transformed.class, box);
        Ray r = new Ray(5, 0.5, 0, -1, 0, 0);
        double t = box.intersect(r, INF, 0);
        assertEquals(5 - (Math.sqrt(2) - 0.5), t, 1e-14);
        assertVec(new Vec3(1, 1, 0).normalized(), box.surfaceAt(r, t, 0).normal(), 1e-15);
        // Quarter turns and scales move a box exactly: it stays a box.
        Shape moved = Box.of(new Vec3(0, 0, 0), new Vec3(1, 2, 3),
                Transform.of(new Vec3(2, 1, -1), new Vec3(0, 90, 0), new Vec3(1, 0, 0)));
        assertInstanceOf(Box.class, moved);
        // Scale (2, 1, -1): (0..2, 0..2, -3..0); about y by 90: (x, z) -> (z, -x): x in -3..0,
        // z in -2..0; then +1 in x: x in -2..1.
        assertEquals(new Vec3(-2, 0, -2), ((Box) moved).min());
        assertEquals(new Vec3(1, 2, 0), ((Box) moved).max());
        // A torus 1e6 away: the top of its tube from above, t = 4.75 to within the ulps of 1e6.
        Shape torus = Transformed.of(new Torus(1, 0.25), Transform.translate(new Vec3(1e6, -1e6, 1e6)));
        Ray down = new Ray(1e6 + 1, -1e6 + 5, 1e6, 0, -1, 0);
        assertEquals(4.75, torus.intersect(down, INF, 0), 1e-9);
        assertVec(Vec3.Y, torus.surfaceAt(down, torus.intersect(down, INF, 0), 0).normal(), 1e-9);
    }

    @Test
    void identityIsNoWrapper() {
        Sphere s = new Sphere(Vec3.ZERO, 1);
        assertSame(s, Transformed.of(s, Transform.IDENTITY));
    }

    /** The sign of the torus quartic (R = 1, r = 0.3) at p, exactly: negative inside the tube. */
    static int torusSign(Vec3 p) {
        java.math.BigDecimal x = new java.math.BigDecimal(p.x()), y = new java.math.BigDecimal(p.y()),
                z = new java.math.BigDecimal(p.z());
        java.math.BigDecimal xz = x.multiply(x).add(z.multiply(z));
        java.math.BigDecimal k = xz.add(y.multiply(y)).add(java.math.BigDecimal.ONE)
                .subtract(new java.math.BigDecimal(0.3).multiply(new java.math.BigDecimal(0.3)));
        return k.multiply(k).subtract(xz.multiply(java.math.BigDecimal.valueOf(4))).signum();
    }

    static Vec3 local(Transform t, Vec3 p) {
        return new Vec3(t.inverseX(p.x(), p.y(), p.z()), t.inverseY(p.x(), p.y(), p.z()), t.inverseZ(p.x(), p.y(), p.z()));
    }

    /**
     * Spheres, boxes, tori and cylinders scaled by 1e-3 and 1e3 on different axes, rotated, and
     * moved up to 1e6 from the origin: the mapped hit point lies on the mapped surface (its
     * preimage within a few ulps of the shape), and secondary rays leaving it from the offset
     * origin, at angles from 1e-9 rad to 90 degrees, never hit the shape they leave.
     */
    @Test
    void secondaryRaysClearTheSurfaceThroughExtremeTransforms() {
        SplittableRandom rnd = new SplittableRandom(11);
        int hits = 0;
        for (int trial = 0; trial < 4000; trial++) {
            double[] sc = new double[3];
            for (int i = 0; i < 3; i++) {
                sc[i] = Math.pow(10, rnd.nextInt(-3, 4)) * (rnd.nextBoolean() ? 1 : -1);
            }
            Vec3 rot = new Vec3(rnd.nextDouble(-180, 180), rnd.nextDouble(-180, 180), rnd.nextDouble(-180, 180));
            double far = rnd.nextBoolean() ? 0 : Math.pow(10, rnd.nextInt(0, 7));
            Vec3 move = new Vec3(rnd.nextDouble(-1, 1), rnd.nextDouble(-1, 1), rnd.nextDouble(-1, 1)).times(far);
            Transform tf = Transform.of(new Vec3(sc[0], sc[1], sc[2]), rot, move);
            Shape inner = switch (trial % 4) {
                case 0 -> new Sphere(Vec3.ZERO, 1);
                case 1 -> new Box(new Vec3(-1, -0.5, -2), new Vec3(1, 0.5, 2));
                case 2 -> new Torus(1, 0.3);
                default -> new Cylinder(new Vec3(0, -1, 0), new Vec3(0, 1, 0), 0.6, false);
            };
            Shape shape = new Transformed(inner, tf);
            // Aim at a point of the shape's frame near its surface, from a frame point outside it.
            Vec3 target = new Vec3(rnd.nextDouble(-1, 1), rnd.nextDouble(-1, 1), rnd.nextDouble(-1, 1)).times(0.7);
            Vec3 from = new Vec3(rnd.nextDouble(-1, 1), rnd.nextDouble(-1, 1), rnd.nextDouble(-1, 1)).normalized()
                    .times(6);
            Vec3 eye = tf.point(from), aim = tf.point(target);
            Vec3 dir = aim.minus(eye).normalized();
            if (!dir.isFinite()) {
                continue;
            }
            Ray ray = new Ray(eye, dir);
            double t = shape.intersect(ray, INF, 0);
            if (t == INF) {
                continue;
            }
            hits++;
            SurfacePoint sp = shape.surfaceAt(ray, t, 0);
            assertTrue(sp.point().isFinite() && sp.normal().isFinite(), "finite point and normal");
            assertEquals(1, sp.normal().length(), 1e-12);
            Vec3 n = sp.normal().dot(dir) > 0 ? sp.normal().negate() : sp.normal();
            Vec3 origin = RayOffset.origin(sp, n);
            Vec3 tangent = n.cross(dir);
            tangent = tangent.length() > 0 ? tangent.normalized() : n.cross(new Vec3(0.6, 0.8, 0)).normalized();
            double angle = rnd.nextBoolean() ? Math.pow(10, rnd.nextDouble(-9, 0)) : rnd.nextDouble(0, Math.PI / 2);
            Vec3 out = n.times(Math.sin(angle)).plus(tangent.times(Math.cos(angle))).normalized();
            if (!(out.dot(n) > 0)) {
                continue;
            }
            // The torus is not convex: a ray leaving it may meet it again (at a saddle of the
            // inner side, a ray leaving at a small angle does, at a distance proportional to the
            // angle). Its offset origin must lie outside the exact torus, and a hit must be a real
            // crossing: the exact quartic negative (inside) just beyond it.
            boolean convex = !(inner instanceof Torus);
            if (!convex) {
                assertTrue(torusSign(local(tf, origin)) > 0, "the offset origin is not outside the torus");
            }
            for (Vec3 d : new Vec3[] {out, dir.minus(n.times(2 * dir.dot(n))).normalized()}) {
                Ray leaving = new Ray(origin, d);
                double again = shape.intersect(leaving, INF, 0);
                if (convex) {
                    assertEquals(INF, again, () -> "self-hit leaving " + inner + " through " + tf + " at " + angle
                            + " rad");
                    Crossings c = new Crossings();
                    shape.crossings(leaving, c);
                    for (int i = 0; i < c.size(); i++) {
                        assertTrue(!(c.t(i) > 0), "a crossing ahead of a ray leaving the solid: " + c.t(i));
                    }
                } else if (again < INF) {
                    // Just past a real crossing the ray is inside; past a spurious one it is not.
                    boolean inside = false;
                    for (int k = 1; k <= 45 && !inside; k++) {
                        inside = torusSign(local(tf, leaving.at(again * (1 + Math.scalb(1.0, -k))))) < 0;
                    }
                    assertTrue(inside, () -> "self-hit leaving " + inner + " through " + tf + " at t = " + again);
                }
            }
        }
        assertTrue(hits > 2000, "hits: " + hits);
    }
}
