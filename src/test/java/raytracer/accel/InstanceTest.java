package raytracer.accel;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import raytracer.geometry.Box;
import raytracer.geometry.Csg;
import raytracer.geometry.Hit;
import raytracer.geometry.LeafHit;
import raytracer.geometry.Ray;
import raytracer.geometry.Shape;
import raytracer.geometry.ShapeList;
import raytracer.geometry.Sphere;
import raytracer.geometry.SurfacePoint;
import raytracer.geometry.Transformed;
import raytracer.geometry.TriangleMesh;
import raytracer.math.Transform;
import raytracer.math.Vec3;
import raytracer.mesh.ProceduralMesh;

/**
 * The two-level hierarchy: a group built once and placed by instances answers as the same shapes
 * placed directly would, names the leaf and primitive hit, and nests.
 */
class InstanceTest {

    static final double INF = Double.POSITIVE_INFINITY;

    /** A group of a sphere, a mesh and a CSG solid, in its own frame. Leaves: 0 sphere, 1 mesh, 2-3 the CSG. */
    static List<Shape> members() {
        TriangleMesh mesh = ProceduralMesh.bumpySphere(24, 12, new Vec3(2, 0, 0), 0.6);
        Csg cut = new Csg(Csg.Operation.DIFFERENCE, List.of(new Box(new Vec3(-0.5, 1, -0.5), new Vec3(0.5, 2, 0.5)),
                new Sphere(new Vec3(0, 2, 0), 0.6)));
        return List.of(new Sphere(Vec3.ZERO, 0.7), mesh, cut);
    }

    @Test
    void leavesAreNumberedInOrder() {
        Bvh group = Bvh.build(members());
        assertEquals(4, group.leafCount());
        LeafHit w = new LeafHit();
        assertEquals(4.3, group.intersect(new Ray(0, 0, 5, 0, 0, -1), INF, w), 1e-15);
        assertEquals(0, w.leaf);
        group.intersect(new Ray(2, 0, 5, 0, 0, -1), INF, w);
        assertEquals(1, w.leaf);
        // Down onto the box's corner region outside the subtracted sphere: the box's top, leaf 2.
        assertEquals(3, group.intersect(new Ray(0.45, 5, 0.45, 0, -1, 0), INF, w));
        assertEquals(2, w.leaf);
        // Down the middle: into the spherical hole cut in the top; its surface is leaf 3.
        group.intersect(new Ray(0, 5, 0, 0, -1, 0), INF, w);
        assertEquals(3, w.leaf);
    }

    /**
     * Instances of the group under translations, rotations and non-uniform scales, against the
     * same shapes moved one by one: every ray hits the same leaf at the same distance (to
     * rounding), with the same normal.
     */
    @Test
    void instancesAnswerAsTheShapesPlacedDirectly() {
        Bvh group = Bvh.build(members());
        SplittableRandom r = new SplittableRandom(5);
        List<Shape> instances = new ArrayList<>();
        List<Shape> direct = new ArrayList<>();
        List<Integer> firstLeaf = new ArrayList<>();
        for (int i = 0; i < 30; i++) {
            Transform t = Transform.of(new Vec3(r.nextDouble(0.3, 1.5), r.nextDouble(0.3, 1.5), r.nextDouble(0.3, 1.5)),
                    new Vec3(r.nextDouble(-90, 90), r.nextDouble(-90, 90), r.nextDouble(-90, 90)),
                    new Vec3(r.nextDouble(-20, 20), r.nextDouble(-20, 20), r.nextDouble(-40, -10)));
            instances.add(new Transformed(group, t));
            firstLeaf.add(direct.size());
            for (Shape m : members()) {
                direct.add(new Transformed(m instanceof TriangleMesh mesh ? Bvh.build(List.of(mesh)) : m, t));
            }
        }
        Bvh twoLevel = Bvh.build(instances);
        ShapeList flat = new ShapeList(direct);
        int hits = 0;
        for (int k = 0; k < 4000; k++) {
            Vec3 d = new Vec3(r.nextDouble(-0.6, 0.6), r.nextDouble(-0.6, 0.6), -1).normalized();
            Ray ray = new Ray(0, 0, 0, d.x(), d.y(), d.z());
            Hit a = twoLevel.closestHit(ray, INF), b = flat.closestHit(ray, INF);
            if (b == null) {
                assertNull(a);
                continue;
            }
            assertNotNull(a, "the instances missed what the shapes hit: " + ray);
            hits++;
            assertEquals(b.t(), a.t(), 1e-12 * b.t());
            // Shape b.shape() of the flat list is member (b.shape() % 3) of instance b.shape() / 3.
            int instance = b.shape() / 3, member = b.shape() % 3;
            assertEquals(instance, a.shape());
            int leaf = member == 2 ? 2 + b.leaf() : member;
            assertEquals(leaf, a.leaf());
            SurfacePoint sa = ((Transformed) instances.get(a.shape())).surfaceAt(ray, a.t(), a.leaf(), a.primitive());
            SurfacePoint sb = ((Transformed) direct.get(b.shape())).surfaceAt(ray, b.t(), b.leaf(), b.primitive());
            assertTrue(sa.normal().minus(sb.normal()).length() < 1e-12, "normals " + sa.normal() + " " + sb.normal());
            assertTrue(sa.point().minus(sb.point()).length() < 1e-12 * Math.max(1, sb.point().length()));
        }
        assertTrue(hits > 150, "hits: " + hits);
    }

    @Test
    void instancesNestAndShareTheirGroup() {
        // A group of two instances of the group, itself placed twice: leaves 0-3 and 4-7 per copy.
        Bvh group = Bvh.build(members());
        Bvh pair = Bvh.build(List.of(new Transformed(group, Transform.translate(new Vec3(-5, 0, 0))),
                new Transformed(group, Transform.translate(new Vec3(5, 0, 0)))));
        assertEquals(8, pair.leafCount());
        Bvh scene = Bvh.build(List.of(new Transformed(pair, Transform.translate(new Vec3(0, 0, -10))),
                new Transformed(pair, Transform.translate(new Vec3(0, 0, -30)))));
        // Straight at the second copy of the group's sphere in the first pair: (5, 0, -10), radius 0.7.
        Ray r = new Ray(5, 0, 0, 0, 0, -1);
        Hit h = scene.closestHit(r, INF);
        assertEquals(0, h.shape());
        assertEquals(4, h.leaf());
        assertEquals(10 - 0.7, h.t(), 1e-14);
        SurfacePoint s = scene.surfaceAt(r, h.t(), h.leaf(), h.primitive());
        assertEquals(new Vec3(5, 0, -9.3), s.point());
        assertEquals(Vec3.Z, s.normal());
        assertTrue(scene.occluded(r, INF));
        assertTrue(!scene.occluded(r, 9));
    }
}
