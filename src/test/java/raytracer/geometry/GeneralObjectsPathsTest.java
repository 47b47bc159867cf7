package raytracer.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static raytracer.geometry.ShapesTest.assertVec;

import java.util.List;
import org.junit.jupiter.api.Nested;
import org.junit.jupiter.api.Test;
import raytracer.math.Transform;
import raytracer.math.Vec3;

/**
 * The paths that take no scratch arrays and no per-thread lookups: a CSG node's merge of only the
 * children with crossings left and its stop at the first hit, the caller's scratch reused across
 * interleaved and nested calls, the cylinder's and the cone's shared slab and faces, the torus's
 * roots taken as they come, the box's faces. Every expected value is worked out by hand (the
 * numbers are chosen dyadic, so that the stable formulas give them exactly).
 */
class GeneralObjectsPathsTest {

    static final double INF = Double.POSITIVE_INFINITY;
    static final Box CUBE = new Box(new Vec3(-1, -1, -1), new Vec3(1, 1, 1));

    /**
     * The cube minus three spheres of radius 1/4 on the x axis at x = -1/2, 0, 1/2 (touching each
     * other at x = -1/4 and 1/4), with two small spheres off that axis between them in the order
     * of the children. Leaves: 0 the cube, 1 off, 2 at -1/2, 3 off, 4 at 0, 5 at 1/2.
     */
    static Csg beads() {
        return new Csg(Csg.Operation.DIFFERENCE, List.of(CUBE, new Sphere(new Vec3(0, 0.75, 0.75), 0.125),
                new Sphere(new Vec3(-0.5, 0, 0), 0.25), new Sphere(new Vec3(0, -0.75, 0.75), 0.125),
                new Sphere(Vec3.ZERO, 0.25), new Sphere(new Vec3(0.5, 0, 0), 0.25)));
    }

    @Nested
    class CsgMerge {

        @Test
        void theWholeLineAndTheFirstHit() {
            Csg d = beads();
            // From x = -5 along +x: the cube spans t in [4, 6], the beads [4.25, 4.75], [4.75, 5.25],
            // [5.25, 5.75]. Where one bead ends the next begins (the same t, exactly): no surface
            // there. The solid: [4, 4.25] (in through the cube, out into the first bead) and
            // [5.75, 6] (in where the last bead ends, out through the cube).
            Ray r = new Ray(-5, 0, 0, 1, 0, 0);
            Crossings c = new Crossings();
            assertFalse(d.crossings(r, c));
            assertEquals(4, c.size());
            double[] t = {4, 4.25, 5.75, 6};
            int[] leaf = {0, 2, 5, 0};
            for (int i = 0; i < 4; i++) {
                assertEquals(t[i], c.t(i));
                assertEquals(leaf[i], c.leaf(i));
            }
            LeafHit w = new LeafHit();
            assertEquals(4, d.intersect(r, INF, w));
            assertEquals(0, w.leaf);
            assertEquals(4, d.intersect(r, INF, 0));
        }

        @Test
        void fromInsideAHoleTheFirstHitIsFarAndBoundedByTMax() {
            Csg d = beads();
            // From x = -5/8 (inside the first bead, so outside the solid) along +x: the bead boundaries
            // at t = 3/8 and 7/8 change nothing; at t = 11/8 (x = 3/4) the last bead ends and the
            // solid begins: leaf 5, whose normal there (+x for the bead) is reversed: -x.
            Ray r = new Ray(-0.625, 0, 0, 1, 0, 0);
            LeafHit w = new LeafHit();
            assertEquals(1.375, d.intersect(r, INF, w));
            assertEquals(5, w.leaf);
            assertVec(new Vec3(-1, 0, 0), d.surfaceAt(r, 1.375, w.leaf, w.primitive).normal(), 0);
            assertVec(new Vec3(0.75, 0, 0), d.surfaceAt(r, 1.375, w.leaf, w.primitive).point(), 0);
            // The hit must lie strictly before tMax.
            assertEquals(INF, d.intersect(r, 1.375, w));
            assertEquals(1.375, d.intersect(r, Math.nextUp(1.375), w));
            assertEquals(INF, d.intersect(r, 1.375, 0));
            assertFalse(d.occluded(r, 1.375));
            assertTrue(d.occluded(r, 1.5));
            // The whole line: the cube from t = -3/8; the solid from there to the first bead
            // (t = -1/8), and from 11/8 to the cube's far face at 13/8.
            Crossings c = new Crossings();
            d.crossings(r, c);
            assertEquals(4, c.size());
            assertEquals(-0.375, c.t(0));
            assertEquals(-0.125, c.t(1));
            assertEquals(1.375, c.t(2));
            assertEquals(1.625, c.t(3));
        }

        @Test
        void anIntersectionAndAUnionOfManyWithMostChildrenMissed() {
            // The union of the beads and the cube's intersection with the middle bead's slab
            // |x| <= 1/4: along the x axis the union spans [-3/4, 3/4] with no inner surface (each
            // bead begins where the one before ends); the intersection is the middle bead.
            Shape b1 = new Sphere(new Vec3(-0.5, 0, 0), 0.25), b2 = new Sphere(Vec3.ZERO, 0.25),
                    b3 = new Sphere(new Vec3(0.5, 0, 0), 0.25), off = new Sphere(new Vec3(0, 3, 0), 0.5);
            Csg union = new Csg(Csg.Operation.UNION, List.of(off, b1, off, b2, off, b3));
            Ray r = new Ray(-5, 0, 0, 1, 0, 0);
            Crossings c = new Crossings();
            union.crossings(r, c);
            assertEquals(2, c.size());
            assertEquals(4.25, c.t(0));
            assertEquals(1, c.leaf(0));
            assertEquals(5.75, c.t(1));
            assertEquals(5, c.leaf(1));
            Csg inter = new Csg(Csg.Operation.INTERSECTION,
                    List.of(CUBE, new Box(new Vec3(-0.25, -2, -2), new Vec3(0.25, 2, 2)), b2));
            LeafHit w = new LeafHit();
            // The middle bead is entered at x = -1/4, where the slab's face also lies: both enter
            // at t = 4.75 exactly; the surface is the first child's going that way, the slab (leaf 1).
            assertEquals(4.75, inter.intersect(r, INF, w));
            assertEquals(1, w.leaf);
            // Off the axis by 1/2 in y: misses the bead, so the intersection.
            assertEquals(INF, inter.intersect(new Ray(-5, 0.5, 0, 1, 0, 0), INF, w));
        }

        @Test
        void crossingsGoAfterWhatTheBufferHolds() {
            // A buffer used as a stack: what is there stays, the solid's crossings follow it.
            Crossings c = new Crossings();
            for (int i = 0; i < 20; i++) {
                c.add(-100 + i, 7);
            }
            beads().crossings(new Ray(-5, 0, 0, 1, 0, 0), c);
            assertEquals(24, c.size());
            for (int i = 0; i < 20; i++) {
                assertEquals(-100 + i, c.t(i));
                assertEquals(7, c.leaf(i));
            }
            assertEquals(4, c.t(20));
            assertEquals(4.25, c.t(21));
            assertEquals(5.75, c.t(22));
            assertEquals(6, c.t(23));
        }
    }

    @Nested
    class Scratch {

        @Test
        void oneRecordForTwoSolidsInterleaved() {
            // Two CSG solids tested in turn with one caller's record (whose scratch they share),
            // then the occlusion path (the per-thread buffer) in between: each answer as alone.
            Csg a = beads();
            Csg b = new Csg(Csg.Operation.DIFFERENCE, List.of(new Sphere(Vec3.ZERO, 2), new Sphere(Vec3.ZERO, 1)));
            Ray ra = new Ray(-0.625, 0, 0, 1, 0, 0);
            Ray rb = new Ray(0, 0, 0, 0, 0, 1); // from the hollow centre: the shell's inner face at t = 1
            LeafHit w = new LeafHit();
            for (int round = 0; round < 3; round++) {
                assertEquals(1.375, a.intersect(ra, INF, w));
                assertEquals(5, w.leaf);
                assertTrue(b.occluded(rb, 1.5));
                assertEquals(1, b.intersect(rb, INF, w));
                assertEquals(1, w.leaf);
                assertVec(new Vec3(0, 0, -1), b.surfaceAt(rb, 1, w.leaf, w.primitive).normal(), 0);
                assertEquals(1.375, a.intersect(ra, INF, 0));
                assertEquals(4, a.intersect(new Ray(-5, 0, 0, 1, 0, 0), INF, w));
                assertEquals(0, w.leaf);
            }
        }

        @Test
        void nestedTransformedAndCsg() {
            // A shell (sphere of radius 2 minus radius 1) stretched 2 times along x, inside a CSG
            // union with a cube moved to x = 10, the whole moved up by 3 in y. From (-10, 3, 0)
            // along +x: the stretched shell spans x in [-4, -2] and [2, 4]; the cube [9, 11].
            Csg shell = new Csg(Csg.Operation.DIFFERENCE, List.of(new Sphere(Vec3.ZERO, 2), new Sphere(Vec3.ZERO, 1)));
            Shape stretched = new Transformed(shell, Transform.scale(2, 1, 1));
            Shape movedCube = new Transformed(CUBE, Transform.translate(new Vec3(10, 0, 0)));
            Csg both = new Csg(Csg.Operation.UNION, List.of(stretched, movedCube));
            Transformed up = new Transformed(both, Transform.translate(new Vec3(0, 3, 0)));
            assertEquals(3, up.leafCount());
            Ray r = new Ray(-10, 3, 0, 1, 0, 0);
            LeafHit w = new LeafHit();
            assertEquals(6, up.intersect(r, INF, w));
            assertEquals(0, w.leaf); // the outer sphere of the shell
            assertVec(new Vec3(-1, 0, 0), up.surfaceAt(r, 6, w.leaf, w.primitive).normal(), 1e-15);
            assertVec(new Vec3(-4, 3, 0), up.surfaceAt(r, 6, w.leaf, w.primitive).point(), 1e-14);
            // From the hollow (x = 0), the inner sphere at x = 2, leaf 1, its normal reversed: -x.
            Ray fromHollow = new Ray(0, 3, 0, 1, 0, 0);
            assertEquals(2, up.intersect(fromHollow, INF, w), 1e-15);
            assertEquals(1, w.leaf);
            assertVec(new Vec3(-1, 0, 0), up.surfaceAt(fromHollow, 2, w.leaf, w.primitive).normal(), 1e-15);
            // Beyond the shell, the cube: from x = 5, its face at x = 9, leaf 2.
            Ray beyond = new Ray(5, 3, 0, 1, 0, 0);
            assertEquals(4, up.intersect(beyond, INF, w));
            assertEquals(2, w.leaf);
            assertFalse(up.occluded(beyond, 4));
            assertTrue(up.occluded(beyond, 4.5));
            // The whole line, in world parameters: [6, 8], [12, 14], [19, 21].
            Crossings c = new Crossings();
            up.crossings(r, c);
            double[] t = {6, 8, 12, 14, 19, 21};
            assertEquals(t.length, c.size());
            for (int i = 0; i < t.length; i++) {
                assertEquals(t[i], c.t(i), 1e-14);
            }
        }

        @Test
        void aTransformedSimpleShapeOccludesWithoutItsNormal() {
            // The unit sphere stretched 2 times along x and moved to x = 10: from the origin along
            // +x it is met at x = 8, t = 8 (normal -x), left at t = 12.
            Transformed e = new Transformed(new Sphere(Vec3.ZERO, 1),
                    Transform.scale(2, 1, 1).then(Transform.translate(new Vec3(10, 0, 0))));
            Ray r = new Ray(0, 0, 0, 1, 0, 0);
            assertEquals(8, e.intersect(r, INF, 0), 1e-14);
            assertFalse(e.occluded(r, 7.99));
            assertTrue(e.occluded(r, 8.01));
            assertVec(new Vec3(-1, 0, 0), e.surfaceAt(r, 8, 0).normal(), 1e-14);
            Crossings c = new Crossings();
            e.crossings(r, c);
            assertEquals(2, c.size());
            assertEquals(8, c.t(0), 1e-14);
            assertEquals(12, c.t(1), 1e-14);
        }
    }

    @Nested
    class AxialQuadrics {

        final Cylinder cylinder = new Cylinder(new Vec3(0, 0, 0), new Vec3(0, 0, 2), 0.5, false);
        /** Base radius 1 at z = 0, apex at z = 2: the radius is 1 - z / 2, k = -1/2. */
        final Cone cone = new Cone(new Vec3(0, 0, 0), 1, new Vec3(0, 0, 2), 0, false);
        final Cone openCone = new Cone(new Vec3(0, 0, 0), 1, new Vec3(0, 0, 2), 0, true);

        @Test
        void cylinderCrossingsAndFaces() {
            // Across the axis at z = 1 from x = -5: the side at x = -1/2 and 1/2, t = 4.5 and 5.5.
            Ray across = new Ray(-5, 0, 1, 1, 0, 0);
            Crossings c = new Crossings();
            cylinder.crossings(across, c);
            assertEquals(2, c.size());
            assertEquals(4.5, c.t(0));
            assertEquals(5.5, c.t(1));
            assertVec(new Vec3(-1, 0, 0), cylinder.surfaceAt(across, 4.5, 0).normal(), 0);
            assertVec(new Vec3(1, 0, 0), cylinder.surfaceAt(across, 5.5, 0).normal(), 0);
            // Down from z = 5 at x = 1/4: in through the cap (t = 3, +z), out through the base (t = 5, -z).
            Ray down = new Ray(0.25, 0, 5, 0, 0, -1);
            c.truncate(0);
            cylinder.crossings(down, c);
            assertEquals(3, c.t(0));
            assertEquals(5, c.t(1));
            assertEquals(3, cylinder.intersect(down, INF, 0));
            assertVec(Vec3.Z, cylinder.surfaceAt(down, 3, 0).normal(), 0);
            assertVec(new Vec3(0.25, 0, 2), cylinder.surfaceAt(down, 3, 0).point(), 0);
            assertVec(new Vec3(0, 0, -1), cylinder.surfaceAt(down, 5, 0).normal(), 0);
            // From inside (z = 1), the base ahead at t = 1; beyond tMax nothing.
            Ray inside = new Ray(0.25, 0, 1, 0, 0, -1);
            assertEquals(1, cylinder.intersect(inside, INF, 0));
            assertEquals(INF, cylinder.intersect(inside, 1, 0));
        }

        @Test
        void coneCrossingsAndFaces() {
            // Up from z = -3 at x = 1/2: in through the base disc (t = 3, -z), out through the side
            // where 1 - z/2 = 1/2, z = 1 (t = 4); the side's normal (1, -k) / |.| = (2, 0, 1) / sqrt 5.
            Ray up = new Ray(0.5, 0, -3, 0, 0, 1);
            Crossings c = new Crossings();
            cone.crossings(up, c);
            assertEquals(2, c.size());
            assertEquals(3, c.t(0));
            assertEquals(4, c.t(1), 1e-15);
            assertEquals(3, cone.intersect(up, INF, 0));
            assertVec(new Vec3(0, 0, -1), cone.surfaceAt(up, 3, 0).normal(), 0);
            assertVec(new Vec3(2, 0, 1).times(1 / Math.sqrt(5)), cone.surfaceAt(up, 4, 0).normal(), 1e-15);
            assertVec(new Vec3(0.5, 0, 1), cone.surfaceAt(up, 4, 0).point(), 1e-15);
            // The open cone has no base: the same ray meets the side from inside, at t = 4.
            assertEquals(4, openCone.intersect(up, INF, 0), 1e-15);
            assertFalse(openCone.isSolid());
            UnsupportedOperationException e = assertThrows(UnsupportedOperationException.class,
                    () -> openCone.crossings(up, new Crossings()));
            assertEquals("an open cone is not a solid", e.getMessage());
            assertThrows(UnsupportedOperationException.class,
                    () -> new Cylinder(Vec3.ZERO, Vec3.Z, 1, true).crossings(up, new Crossings()));
        }

        @Test
        void coneAlongAGenerator() {
            // In the plane y = 0, the line x = 1/2 - z/2, parallel to the generator x = 1 - z/2
            // (A = 0 up to the rounding of the direction), from z = -2, direction (-1, 0, 2) / sqrt 5:
            // a unit of z is sqrt(5) / 2 of t. In through the base at x = 1/2 (z = 0, t = sqrt 5);
            // it never meets the side it runs along, and leaves through the opposite side, where
            // -(1/2 - z/2) = 1 - z/2: z = 3/2, x = -1/4 (t = 7/4 sqrt 5), normal (-2, 0, 1) / sqrt 5.
            double l = Math.sqrt(5);
            Ray r = new Ray(1.5, 0, -2, -1 / l, 0, 2 / l);
            assertEquals(l, cone.intersect(r, INF, 0), 1e-14);
            assertVec(new Vec3(0, 0, -1), cone.surfaceAt(r, l, 0).normal(), 0);
            Crossings c = new Crossings();
            cone.crossings(r, c);
            assertEquals(2, c.size());
            assertEquals(l, c.t(0), 1e-14);
            assertEquals(1.75 * l, c.t(1), 1e-14);
            assertVec(new Vec3(-2, 0, 1).times(1 / l), cone.surfaceAt(r, 1.75 * l, 0).normal(), 1e-14);
            assertVec(new Vec3(-0.25, 0, 1.5), cone.surfaceAt(r, 1.75 * l, 0).point(), 1e-14);
        }
    }

    @Nested
    class TorusRoots {

        /** Major radius 2, minor 1/2, about the y axis: the tube meets the x axis at |x| = 3/2 and 5/2. */
        final Torus torus = new Torus(2, 0.5);

        @Test
        void theFirstRootAheadAndTheWholeLine() {
            Ray r = new Ray(-5, 0, 0, 1, 0, 0);
            assertEquals(2.5, torus.intersect(r, INF, 0), 1e-14);
            assertEquals(INF, torus.intersect(r, 2.4, 0));
            Crossings c = new Crossings();
            torus.crossings(r, c);
            double[] t = {2.5, 3.5, 6.5, 7.5};
            assertEquals(4, c.size());
            for (int i = 0; i < 4; i++) {
                assertEquals(t[i], c.t(i), 1e-14);
            }
            // From the middle of the tube (x = -2): out at x = -3/2 (t = 1/2), in again at 3/2.
            assertEquals(0.5, torus.intersect(new Ray(-2, 0, 0, 1, 0, 0), INF, 0), 1e-14);
        }

        @Test
        void anOriginOnTheTubeIsTheRootZero() {
            // From the inner equator (1.5, 0, 0), into the hole (-x): the origin's root is 0, the
            // next the far side of the hole, x = -3/2, t = 3.
            Ray intoHole = new Ray(1.5, 0, 0, -1, 0, 0);
            assertEquals(3, torus.intersect(intoHole, INF, 0), 1e-14);
            Crossings c = new Crossings();
            torus.crossings(intoHole, c);
            assertEquals(4, c.size());
            assertEquals(-1, c.t(0), 1e-14);
            assertEquals(0, c.t(1)); // exactly
            assertEquals(3, c.t(2), 1e-14);
            assertEquals(4, c.t(3), 1e-14);
            // From the outer equator (5/2, 0, 0), inward (-x): through the tube, the origin's root
            // not counted: out at x = 3/2, t = 1.
            assertEquals(1, torus.intersect(new Ray(2.5, 0, 0, -1, 0, 0), INF, 0), 1e-14);
            // Outward (+x): nothing ahead.
            assertEquals(INF, torus.intersect(new Ray(2.5, 0, 0, 1, 0, 0), INF, 0));
        }
    }

    @Nested
    class BoxFaces {

        @Test
        void eachFaceFromInsideAndOutside() {
            Vec3[] axes = {Vec3.X, Vec3.Y, Vec3.Z};
            for (Vec3 a : axes) {
                for (int sign = -1; sign <= 1; sign += 2) {
                    Vec3 d = a.times(sign);
                    // From the centre: out through the face along d, t = 1, normal d.
                    Ray out = new Ray(Vec3.ZERO, d);
                    assertEquals(1, CUBE.intersect(out, INF, 0));
                    assertVec(d, CUBE.surfaceAt(out, 1, 0).normal(), 0);
                    assertVec(d, CUBE.surfaceAt(out, 1, 0).point(), 0);
                    // From 3 away on the other side, towards the centre: in through the opposite
                    // face at t = 2, whose outward normal is -d; out through the face along d at t = 4.
                    Ray in = new Ray(d.times(-3), d);
                    assertEquals(2, CUBE.intersect(in, INF, 0));
                    assertVec(d.times(-1), CUBE.surfaceAt(in, 2, 0).normal(), 0);
                    Crossings c = new Crossings();
                    CUBE.crossings(in, c);
                    assertEquals(2, c.size());
                    assertEquals(2, c.t(0));
                    assertEquals(4, c.t(1));
                }
            }
        }
    }
}
