package raytracer.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static raytracer.geometry.ShapesTest.assertVec;

import java.util.List;
import org.junit.jupiter.api.Test;
import raytracer.math.Transform;
import raytracer.math.Vec3;

/**
 * Constructive solid geometry on rays through each region of a difference, an intersection and a
 * union, with the hit, its leaf and its outward normal worked out by hand.
 */
class CsgTest {

    static final double INF = Double.POSITIVE_INFINITY;

    static final Box CUBE = new Box(new Vec3(-1, -1, -1), new Vec3(1, 1, 1));

    static double hit(Composite c, Ray r, LeafHit where) {
        return c.intersect(r, INF, where);
    }

    @Test
    void boxMinusSphereThroughEachRegion() {
        // The cube minus the sphere of radius 1.3 at its centre: what is left are its eight corners.
        Csg d = new Csg(Csg.Operation.DIFFERENCE, List.of(CUBE, new Sphere(Vec3.ZERO, 1.3)));
        LeafHit w = new LeafHit();
        // Down the z axis: the cube's chord [-1, 1] lies inside the sphere's [-1.3, 1.3]: nothing.
        assertEquals(INF, hit(d, new Ray(0, 0, 5, 0, 0, -1), w));
        // Down x = y = 0.9: the sphere spans z^2 <= 1.69 - 1.62 = 0.07 there. The ray meets the cube's
        // top at t = 4 (leaf 0, normal +z), outside the sphere.
        Ray corner = new Ray(0.9, 0.9, 5, 0, 0, -1);
        assertEquals(4, hit(d, corner, w));
        assertEquals(0, w.leaf);
        assertVec(Vec3.Z, d.surfaceAt(corner, 4, w.leaf, w.primitive).normal(), 0);
        // From inside the corner (z = 0.5), downward: it leaves the solid into the hole where it
        // meets the sphere, at z = sqrt 0.07: t = 0.5 - sqrt 0.07, leaf 1. The normal points into
        // the hole, towards the centre: -(0.9, 0.9, sqrt 0.07) / 1.3.
        Ray inside = new Ray(0.9, 0.9, 0.5, 0, 0, -1);
        double t = hit(d, inside, w);
        assertEquals(0.5 - Math.sqrt(0.07), t, 1e-15);
        assertEquals(1, w.leaf);
        assertVec(new Vec3(0.9, 0.9, Math.sqrt(0.07)).times(-1 / 1.3), d.surfaceAt(inside, t, w.leaf, 0).normal(),
                1e-15);
        // From the hole (z = 0, in the sphere), upward: enters the solid where it leaves the sphere.
        Ray fromHole = new Ray(0.9, 0.9, 0, 0, 0, 1);
        assertEquals(Math.sqrt(0.07), hit(d, fromHole, w), 1e-15);
        assertEquals(1, w.leaf);
        // Its crossings along the whole line: (0.9, 0.9, z) is in the solid for z in
        // [-1, -sqrt 0.07] and [sqrt 0.07, 1].
        Crossings c = new Crossings();
        d.crossings(fromHole, c);
        assertEquals(4, c.size());
        assertEquals(-1, c.t(0));
        assertEquals(-Math.sqrt(0.07), c.t(1), 1e-15);
        assertEquals(Math.sqrt(0.07), c.t(2), 1e-15);
        assertEquals(1, c.t(3));
    }

    @Test
    void lensIntersection() {
        // Spheres of radius 1 at x = -0.5 and 0.5: the lens spans x in [-0.5, 0.5] on the x axis.
        Csg lens = new Csg(Csg.Operation.INTERSECTION,
                List.of(new Sphere(new Vec3(-0.5, 0, 0), 1), new Sphere(new Vec3(0.5, 0, 0), 1)));
        LeafHit w = new LeafHit();
        Ray r = new Ray(-5, 0, 0, 1, 0, 0);
        assertEquals(4.5, hit(lens, r, w)); // entering the second sphere (leaf 1) at x = -0.5
        assertEquals(1, w.leaf);
        assertVec(new Vec3(-1, 0, 0), lens.surfaceAt(r, 4.5, 1, 0).normal(), 0);
        Ray in = new Ray(0, 0, 0, 1, 0, 0); // from inside: out where the first sphere ends, x = 0.5
        assertEquals(0.5, hit(lens, in, w));
        assertEquals(0, w.leaf);
        assertVec(Vec3.X, lens.surfaceAt(in, 0.5, 0, 0).normal(), 0);
        // Through a region of one sphere only (x = -1.2): nothing.
        assertEquals(INF, hit(lens, new Ray(-1.2, 5, 0, 0, -1, 0), w));
        // The rim of the lens is the circle x = 0, y^2 + z^2 = 0.75: a ray down at z = 0.9 misses,
        // one at z = 0.8 meets it at y = sqrt(0.75 - 0.64).
        assertEquals(INF, hit(lens, new Ray(0, 5, 0.9, 0, -1, 0), w));
        assertEquals(5 - Math.sqrt(0.75 - 0.8 * 0.8), hit(lens, new Ray(0, 5, 0.8, 0, -1, 0), w), 1e-15);
    }

    @Test
    void unionHasNoInnerSurfaces() {
        // Two unit spheres at x = -0.5 and 0.5 overlap in a lens; from the centre the ray leaves the
        // union at x = 1.5, not at 0.5 where the first sphere's surface lies inside the second.
        Csg u = new Csg(Csg.Operation.UNION, List.of(new Sphere(new Vec3(-0.5, 0, 0), 1), new Sphere(new Vec3(0.5, 0, 0), 1)));
        LeafHit w = new LeafHit();
        assertEquals(1.5, hit(u, new Ray(0, 0, 0, 1, 0, 0), w));
        assertEquals(1, w.leaf);
        assertEquals(3.5, hit(u, new Ray(-5, 0, 0, 1, 0, 0), w));
        assertEquals(0, w.leaf);
    }

    @Test
    void coincidentFacesLeaveNoFilm() {
        // The cube minus a box sharing its top face z = 1 over [-0.5, 0.5]^2, down to z = 0: a
        // pit. Straight down into the pit the shared face is no surface; the first hit is the pit's
        // floor z = 0 (t = 6 from z = 6, the subtracted box's face, normal +z: out of the solid,
        // into the pit).
        Box pit = new Box(new Vec3(-0.5, -0.5, 0), new Vec3(0.5, 0.5, 1));
        Csg d = new Csg(Csg.Operation.DIFFERENCE, List.of(CUBE, pit));
        LeafHit w = new LeafHit();
        for (double x = -0.45; x <= 0.45; x += 0.05) {
            Ray r = new Ray(x, 0.3 * x, 6, 0, 0, -1);
            assertEquals(6, hit(d, r, w), "at x = " + x);
            assertEquals(1, w.leaf);
            assertVec(Vec3.Z, d.surfaceAt(r, 6, 1, 0).normal(), 0);
        }
        // Along the shared face's plane from the side, a ray lies in z = 1 (the high face of both):
        // outside both by the box's rule, so nothing.
        assertEquals(INF, hit(d, new Ray(-5, 0, 1, 1, 0, 0), w));
        // Two boxes side by side unite into one box without the wall between them.
        Csg two = new Csg(Csg.Operation.UNION, List.of(new Box(new Vec3(-1, -1, -1), new Vec3(0, 1, 1)),
                new Box(new Vec3(0, -1, -1), new Vec3(1, 1, 1))));
        assertEquals(1.5, hit(two, new Ray(-0.5, 0, 0, 1, 0, 0), w));
        assertEquals(1, w.leaf);
    }

    @Test
    void nestedWithTransformsAndPlanes() {
        // (cube minus the half-space below z = 0.5 ... i.e. intersected with the half-space
        // z < 0.5) moved up by 10: a ray down the axis meets the cut face z = 10.5 at t = 9.5,
        // normal +z (the plane's outward normal).
        Csg cut = new Csg(Csg.Operation.INTERSECTION, List.of(CUBE, new Plane(new Vec3(0, 0, 0.5), Vec3.Z)));
        Shape moved = new Transformed(cut, Transform.translate(new Vec3(0, 0, 10)));
        Csg outer = new Csg(Csg.Operation.UNION, List.of(moved, new Sphere(Vec3.ZERO, 0.5)));
        LeafHit w = new LeafHit();
        Ray r = new Ray(0, 0, 20, 0, 0, -1);
        assertEquals(9.5, hit(outer, r, w), 1e-14);
        assertEquals(1, w.leaf); // leaves: 0 the cube, 1 the plane, 2 the sphere
        assertVec(Vec3.Z, outer.surfaceAt(r, 9.5, w.leaf, 0).normal(), 1e-15);
        assertEquals(3, outer.leafCount());
        // Below it, the sphere (leaf 2) at z = 0.5: t = 19.5.
        Ray low = new Ray(0, 0, 5, 0, 0, -1);
        assertEquals(4.5, hit(outer, low, w), 1e-15);
        assertEquals(2, w.leaf);
    }

    @Test
    void refusesOpenShapes() {
        assertThrows(IllegalArgumentException.class, () -> new Csg(Csg.Operation.DIFFERENCE,
                List.of(CUBE, new Cylinder(Vec3.ZERO, Vec3.Y, 0.5, true))));
        assertThrows(IllegalArgumentException.class, () -> new Csg(Csg.Operation.INTERSECTION,
                List.of(CUBE, new Disc(Vec3.ZERO, Vec3.Y, 1, 0))));
        assertThrows(IllegalArgumentException.class, () -> new Csg(Csg.Operation.UNION,
                List.of(CUBE, new Triangle(Vec3.ZERO, Vec3.X, Vec3.Y))));
    }
}
