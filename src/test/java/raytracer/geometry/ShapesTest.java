package raytracer.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Nested;
import org.junit.jupiter.api.Test;
import raytracer.math.Vec3;

/**
 * Hit distances and normals of the box, cylinder, cone, disc and torus on chosen rays (outside,
 * inside, tangent, along the axis), each value worked out by hand in the comment beside it.
 */
class ShapesTest {

    static final double INF = Double.POSITIVE_INFINITY;

    static Ray ray(double ox, double oy, double oz, double dx, double dy, double dz) {
        Vec3 d = new Vec3(dx, dy, dz).normalized();
        return new Ray(ox, oy, oz, d.x(), d.y(), d.z());
    }

    static void assertVec(Vec3 expected, Vec3 actual, double tol) {
        assertEquals(expected.x(), actual.x(), tol, "x of " + actual);
        assertEquals(expected.y(), actual.y(), tol, "y of " + actual);
        assertEquals(expected.z(), actual.z(), tol, "z of " + actual);
    }

    /** All crossings of the ray's line, as an array. */
    static double[] crossings(Shape s, Ray r) {
        Crossings c = new Crossings();
        s.crossings(r, c);
        double[] t = new double[c.size()];
        for (int i = 0; i < t.length; i++) {
            t[i] = c.t(i);
        }
        return t;
    }

    @Nested
    class BoxCases {
        final Box box = new Box(new Vec3(-1, -1, -1), new Vec3(1, 1, 1));

        @Test
        void fromOutsideAndFromInside() {
            Ray r = ray(0, 0, 5, 0, 0, -1); // enters z = 1 at 4, leaves z = -1 at 6
            assertEquals(4, box.intersect(r, INF, 0));
            SurfacePoint s = box.surfaceAt(r, 4, 0);
            assertEquals(new Vec3(0, 0, 1), s.point());
            assertEquals(Vec3.Z, s.normal());
            assertEquals(2, crossings(box, r).length);
            assertEquals(6, crossings(box, r)[1]);
            Ray in = ray(0.5, 0.25, 0, 1, 0, 0); // from inside, out through x = 1 at 0.5, normal +x
            assertEquals(0.5, box.intersect(in, INF, 0));
            assertEquals(Vec3.X, box.surfaceAt(in, 0.5, 0).normal());
            assertEquals(new Vec3(1, 0.25, 0), box.surfaceAt(in, 0.5, 0).point());
        }

        @Test
        void oblique() {
            // Along (-1, -1, 0) / sqrt 2, after s steps of (-1, -1, 0): from (3, 0.5, 0) the x slab
            // holds s in [2, 4], the y slab s in [-0.5, 1.5]: disjoint, a miss. From (2, 1.5, 0): x in
            // [1, 3], y in [0.5, 2.5]: entered at s = 1 through x = 1, t = sqrt 2.
            assertEquals(INF, box.intersect(ray(3, 0.5, 0, -1, -1, 0), INF, 0));
            Ray r = ray(2, 1.5, 0, -1, -1, 0);
            assertEquals(Math.sqrt(2), box.intersect(r, INF, 0), 1e-15);
            assertEquals(Vec3.X, box.surfaceAt(r, Math.sqrt(2), 0).normal());
        }

        @Test
        void rayStartingExactlyOnAFace() {
            // On x = 1: outward nothing; inward the far face x = -1 at 2, normal -x.
            assertEquals(INF, box.intersect(new Ray(1, 0, 0, 1, 0, 0), INF, 0));
            assertEquals(2, box.intersect(new Ray(1, 0, 0, -1, 0, 0), INF, 0));
            assertEquals(new Vec3(-1, 0, 0), box.surfaceAt(new Ray(1, 0, 0, -1, 0, 0), 2, 0).normal());
            double[] c = crossings(box, new Ray(1, 0, 0, 1, 0, 0));
            assertEquals(0, c[1]); // the face left is crossed at t = 0 exactly
            assertEquals(-2, c[0]);
        }

        @Test
        void raysAlongEdgesFollowTheClosedLowOpenHighRule() {
            // Along the edge y = z = -1 (low faces): inside those slabs, hits x = -1 at 4.
            assertEquals(4, box.intersect(new Ray(-5, -1, -1, 1, 0, 0), INF, 0));
            // Along the edge y = z = 1 (high faces): outside, no hit; and with -0 directions too.
            assertEquals(INF, box.intersect(new Ray(-5, 1, 1, 1, 0, 0), INF, 0));
            assertEquals(INF, box.intersect(new Ray(-5, 1, 1, 1, -0.0, -0.0), INF, 0));
            assertEquals(4, box.intersect(new Ray(-5, -1, -1, 1, -0.0, -0.0), INF, 0));
            // Two boxes side by side share the face x = 1: a ray in that face belongs to exactly one.
            Box right = new Box(new Vec3(1, -1, -1), new Vec3(3, 1, 1));
            Ray along = new Ray(1, -5, 0, 0, 1, 0);
            assertEquals(INF, box.intersect(along, INF, 0));
            assertEquals(4, right.intersect(along, INF, 0));
        }

        @Test
        void throughAnEdgeExactlyIsNoHit() {
            // The line x + y = 2 in z = 0 touches the box only at the edge (1, 1): entry = exit.
            assertEquals(INF, box.intersect(new Ray(3, -1, 0, -Math.sqrt(0.5), Math.sqrt(0.5), 0), INF, 0));
        }

        @Test
        void refusesAnEmptyBox() {
            assertThrows(IllegalArgumentException.class, () -> new Box(new Vec3(0, 0, 0), new Vec3(1, 0, 1)));
        }
    }

    @Nested
    class CylinderCases {
        final Cylinder closed = new Cylinder(new Vec3(0, -1, 0), new Vec3(0, 1, 0), 0.5, false);
        final Cylinder open = new Cylinder(new Vec3(0, -1, 0), new Vec3(0, 1, 0), 0.5, true);

        @Test
        void sideFromOutsideAndInside() {
            Ray r = ray(0, 0, 5, 0, 0, -1); // side at z = 0.5: t = 4.5, normal +z
            assertEquals(4.5, closed.intersect(r, INF, 0), 1e-15);
            assertVec(Vec3.Z, closed.surfaceAt(r, 4.5, 0).normal(), 1e-15);
            assertVec(new Vec3(0, 0, 0.5), closed.surfaceAt(r, 4.5, 0).point(), 1e-15);
            assertEquals(4.5, open.intersect(r, INF, 0), 1e-15);
            Ray in = ray(0, 0.3, 0, 1, 0, 0); // from the axis: t = 0.5, normal +x
            assertEquals(0.5, closed.intersect(in, INF, 0), 1e-15);
            assertVec(Vec3.X, closed.surfaceAt(in, 0.5, 0).normal(), 1e-15);
        }

        @Test
        void alongTheAxis() {
            // Parallel to the axis, 0.2 from it: the closed one is entered through the base at
            // y = -1 (t = 4, normal -y); the open one has no ends and is never hit.
            Ray up = new Ray(0.2, -5, 0, 0, 1, 0);
            assertEquals(4, closed.intersect(up, INF, 0));
            assertVec(new Vec3(0, -1, 0), closed.surfaceAt(up, 4, 0).normal(), 0);
            assertVec(new Vec3(0.2, -1, 0), closed.surfaceAt(up, 4, 0).point(), 1e-15);
            assertEquals(INF, open.intersect(up, INF, 0));
            // Outside the radius: missed. From inside, out through the cap at y = 1: t = 1.
            assertEquals(INF, closed.intersect(new Ray(0.6, -5, 0, 0, 1, 0), INF, 0));
            assertEquals(1, closed.intersect(new Ray(0, 0, 0, 0, 1, 0), INF, 0));
            assertEquals(INF, open.intersect(new Ray(0, 0, 0, 0, 1, 0), INF, 0));
        }

        @Test
        void grazingTheSide() {
            // x = 0.5 - e along -z: the chord's half length is sqrt(0.25 - (0.5 - e)^2) = sqrt(e - e^2),
            // with e the exact difference 0.5 - x of the double x (Sterbenz). The chord is
            // ill-conditioned (an ulp of x, 5.6e-17, moves it by 9e-13), hence the tolerance.
            double x = 0.5 - 1e-9, e = 0.5 - x;
            Ray r = new Ray(x, 0, 5, 0, 0, -1);
            assertEquals(5 - Math.sqrt(e - e * e), closed.intersect(r, INF, 0), 1e-12);
            e = 1e-9;
            // Exactly tangent: entry and exit coincide, no hit; beyond: no hit.
            assertEquals(INF, closed.intersect(new Ray(0.5 + e, 0, 5, 0, 0, -1), INF, 0));
        }

        @Test
        void anOpenCylinderSeenFromItsEndShowsItsInside() {
            // From (0, 5, 0) towards (0.5, -1, 0), slope 6/0.5: it passes the rim at y = 1 inside
            // (x = 1/6 * 0.5...), and meets the inside of the side where x = 0.5, y = -1: t = |(0.5, -6)|.
            Ray r = ray(0, 5, 0, 0.5, -6, 0);
            assertEquals(Math.hypot(0.5, 6), open.intersect(r, INF, 0), 1e-13);
            assertVec(Vec3.X, open.surfaceAt(r, Math.hypot(0.5, 6), 0).normal(), 1e-12);
            assertFalse(open.isSolid());
            assertTrue(closed.isSolid());
        }
    }

    @Nested
    class ConeCases {
        // Radius 1 at y = -1 narrowing to an apex at y = 1: radius (1 - y) / 2, k = -1/2.
        final Cone cone = new Cone(new Vec3(0, -1, 0), 1, new Vec3(0, 1, 0), 0, false);

        @Test
        void side() {
            // At y = 0 the radius is 0.5: from (0, 0, 5) along -z, t = 4.5; the outward normal in
            // the (radial, axial) plane is (1, -k) / sqrt(1 + k^2) = (1, 0.5) / sqrt(1.25).
            Ray r = ray(0, 0, 5, 0, 0, -1);
            assertEquals(4.5, cone.intersect(r, INF, 0), 1e-14);
            SurfacePoint s = cone.surfaceAt(r, 4.5, 0);
            assertVec(new Vec3(0, 0.5, 1).times(1 / Math.sqrt(1.25)), s.normal(), 1e-14);
            assertVec(new Vec3(0, 0, 0.5), s.point(), 1e-14);
        }

        @Test
        void apex() {
            // Down the axis: the apex at t = 4 (normal along the axis, outward: +y), out through
            // the base at t = 6.
            Ray down = new Ray(0, 5, 0, 0, -1, 0);
            assertEquals(4, cone.intersect(down, INF, 0), 1e-14);
            SurfacePoint s = cone.surfaceAt(down, cone.intersect(down, INF, 0), 0);
            assertVec(Vec3.Y, s.normal(), 0);
            assertTrue(s.point().isFinite());
            double[] c = crossings(cone, down);
            assertEquals(2, c.length);
            assertEquals(6, c[1], 1e-14);
            // Through the apex obliquely, along a line outside the cone except at the apex: a
            // tangent touch or nothing, never NaN.
            double t = cone.intersect(ray(-2, 3, 0, 1, -1, 0), INF, 0);
            assertTrue(t == INF || Math.abs(t - 2 * Math.sqrt(2)) < 1e-9, "t = " + t);
        }

        @Test
        void parallelToAGenerator() {
            // The right generator is x = (1 - y) / 2 (direction (-1/2, 1)): the quadric's t^2
            // coefficient is 0 along it, and the quadratic has one root. The parallel line
            // x = (1 - y) / 2 - 1/4 enters through the base at (0.75, -1) (t = 2 from 2 units
            // before it) and leaves through the left side x = -(1 - y) / 2 where 1 - y = 1/4:
            // at (-0.125, 0.75), a further 0.875 sqrt 5, with the left side's normal
            // (-1, 0.5, 0) / sqrt 1.25.
            Vec3 dir = new Vec3(-0.5, 1, 0).normalized();
            Ray r = new Ray(new Vec3(0.75, -1, 0).minus(dir.times(2)), dir);
            assertEquals(2, cone.intersect(r, INF, 0), 1e-14);
            assertVec(new Vec3(0, -1, 0), cone.surfaceAt(r, 2, 0).normal(), 0);
            double[] c = crossings(cone, r);
            assertEquals(2, c.length);
            assertEquals(2 + 0.875 * Math.sqrt(5), c[1], 1e-14);
            assertVec(new Vec3(-1, 0.5, 0).times(1 / Math.sqrt(1.25)), cone.surfaceAt(r, c[1], 0).normal(), 1e-14);
            // The parallel line a quarter outside the right generator never enters.
            Ray out = new Ray(new Vec3(1.25, -1, 0).minus(dir.times(2)), dir);
            assertEquals(INF, cone.intersect(out, INF, 0));
            // Along the generator itself, from below the base: it grazes the side; a hit on the
            // rim (1, -1) or none, never NaN.
            double t = cone.intersect(new Ray(new Vec3(1, -1, 0).minus(dir.times(2)), dir), INF, 0);
            assertTrue(t == INF || Math.abs(t - 2) < 1e-12, "t = " + t);
        }
    }

    @Nested
    class DiscCases {
        final Disc disc = new Disc(Vec3.ZERO, Vec3.Y, 2, 0.5);

        @Test
        void hitsTheAnnulusOnly() {
            assertEquals(5, disc.intersect(new Ray(1, 5, 0, 0, -1, 0), INF, 0));
            assertEquals(Vec3.Y, disc.surfaceAt(new Ray(1, 5, 0, 0, -1, 0), 5, 0).normal());
            assertEquals(INF, disc.intersect(new Ray(0.25, 5, 0, 0, -1, 0), INF, 0)); // in the hole
            assertEquals(INF, disc.intersect(new Ray(2.5, 5, 0, 0, -1, 0), INF, 0)); // outside
            assertEquals(5, disc.intersect(new Ray(2, 5, 0, 0, -1, 0), INF, 0)); // on the rim: closed
            assertEquals(5, disc.intersect(new Ray(0.5, 5, 0, 0, -1, 0), INF, 0)); // on the hole's rim
        }

        @Test
        void edgeOnIsNeverHitAndNeverNaN() {
            assertEquals(INF, disc.intersect(new Ray(-5, 0, 0, 1, 0, 0), INF, 0));
            assertEquals(INF, disc.intersect(new Ray(-5, 0, 0.3, 1, -0.0, 0), INF, 0));
            assertEquals(INF, disc.intersect(new Ray(-5, 1e-300, 0, 1, 0, 0), INF, 0));
            // Nearly edge-on: 1e-12 rad from the plane, from 1e-12 * 4 above it: hits at 4 along.
            double a = 1e-12;
            Ray r = new Ray(-3, 4 * Math.sin(a), 0, Math.cos(a), -Math.sin(a), 0);
            assertEquals(4, disc.intersect(r, INF, 0), 1e-9);
        }
    }

    @Nested
    class TorusCases {
        final Torus torus = new Torus(1, 0.25);

        @Test
        void throughTheTubeTwiceAlongAnAxis() {
            // Along -z through the centre: z = 1.25, 0.75, -0.75, -1.25 at t = 3.75, 4.25, 5.75, 6.25.
            Ray r = new Ray(0, 0, 5, 0, 0, -1);
            double[] c = crossings(torus, r);
            assertEquals(4, c.length);
            assertEquals(3.75, c[0], 1e-14);
            assertEquals(4.25, c[1], 1e-14);
            assertEquals(5.75, c[2], 1e-14);
            assertEquals(6.25, c[3], 1e-14);
            assertEquals(3.75, torus.intersect(r, INF, 0), 1e-14);
            assertVec(Vec3.Z, torus.surfaceAt(r, 3.75, 0).normal(), 1e-14);
            assertVec(new Vec3(0, 0, 1.25), torus.surfaceAt(r, 3.75, 0).point(), 1e-15);
            // The inner side of the tube, seen from the centre: z = 0.75, normal -z (out of the tube).
            Ray in = new Ray(0, 0, 0, 0, 0, 1);
            assertEquals(0.75, torus.intersect(in, INF, 0), 1e-14);
            assertVec(new Vec3(0, 0, -1), torus.surfaceAt(in, 0.75, 0).normal(), 1e-14);
        }

        @Test
        void downTheAxisThroughTheHoleAndOntoTheTube() {
            assertEquals(INF, torus.intersect(new Ray(0, 5, 0, 0, -1, 0), INF, 0));
            Ray top = new Ray(1, 5, 0, 0, -1, 0); // the top of the tube at y = 0.25: t = 4.75, normal +y
            assertEquals(4.75, torus.intersect(top, INF, 0), 1e-14);
            assertVec(Vec3.Y, torus.surfaceAt(top, 4.75, 0).normal(), 1e-14);
        }

        @Test
        void grazingTheTube() {
            // Along +x at height y = 0.25 - e: the tube's top circle is cut where (rho - 1)^2 = r^2 - y^2,
            // rho = 1 + sqrt(0.0625 - y^2) first, at x = -rho: t = 5 - rho.
            double e = 1e-9, y = 0.25 - e;
            Ray r = new Ray(-5, y, 0, 1, 0, 0);
            double rho = 1 + Math.sqrt(0.0625 - y * y);
            assertEquals(5 - rho, torus.intersect(r, INF, 0), 1e-12);
            assertEquals(INF, torus.intersect(new Ray(-5, 0.25 + e, 0, 1, 0, 0), INF, 0));
        }

        @Test
        void thinTorus() {
            // minor / major = 1e-3: the top of the tube from above at t = 5 - 1e-3, the crossings of
            // the z axis at 1 +- 1e-3 on both sides.
            Torus thin = new Torus(1, 1e-3);
            assertEquals(5 - 1e-3, thin.intersect(new Ray(1, 5, 0, 0, -1, 0), INF, 0), 1e-14);
            double[] c = crossings(thin, new Ray(0, 0, 5, 0, 0, -1));
            assertEquals(4, c.length);
            assertEquals(5 - 1.001, c[0], 1e-14);
            assertEquals(5 - 0.999, c[1], 1e-14);
            assertEquals(5 + 0.999, c[2], 1e-14);
            assertEquals(5 + 1.001, c[3], 1e-14);
        }

        @Test
        void fromFarAway() {
            // From 1e8 away along -z through the tube at x = 1: the tube's top and bottom at
            // z = +-0.25... the ray x = 1, y = 0 crosses the tube where z^2 = ... rho = sqrt(1 + z^2),
            // (rho - 1)^2 = 0.0625: rho = 1.25, z = 0.75: t = 1e8 - 0.75.
            Ray r = new Ray(1, 0, 1e8, 0, 0, -1);
            assertEquals(1e8 - 0.75, torus.intersect(r, INF, 0), 1e-7);
        }

        @Test
        void onlyRingTori() {
            assertThrows(IllegalArgumentException.class, () -> new Torus(1, 1));
            assertThrows(IllegalArgumentException.class, () -> new Torus(1, 0));
        }
    }
}
