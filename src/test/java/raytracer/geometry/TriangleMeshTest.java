package raytracer.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import raytracer.math.Transform;
import raytracer.math.Vec3;

class TriangleMeshTest {

    private static final double[] SQUARE = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    private static final int[] TWO = {0, 1, 2, 0, 2, 3};

    @Test
    void sameHitsAndSurfaceAsSingleTriangles() {
        TriangleMesh m = TriangleMesh.adopt(SQUARE.clone(), TWO.clone(), null, null);
        Triangle t0 = new Triangle(new Vec3(0, 0, 0), new Vec3(1, 0, 0), new Vec3(1, 1, 0));
        Ray ray = new Ray(new Vec3(0.7, 0.2, 2), new Vec3(0.1, 0.05, -1).normalized());
        double t = m.intersect(ray, Double.POSITIVE_INFINITY, 0);
        assertEquals(t0.intersect(ray, Double.POSITIVE_INFINITY, 0), t);
        SurfacePoint a = m.surfaceAt(ray, t, 0), b = t0.surfaceAt(ray, t, 0);
        assertEquals(b.point(), a.point());
        assertEquals(new Vec3(0, 0, 1), a.normal());
        assertFalse(a.isSmooth());
    }

    @Test
    void smoothNormalIsTheBarycentricMixOfTheCornerNormals() {
        // Corner normals: +z at vertex 0, +x at vertex 1, +y at vertex 2 (not unit: they are normalised after mixing).
        float[] n = {0, 0, 1, 2, 0, 0, 0, 1, 0};
        TriangleMesh m = TriangleMesh.adopt(SQUARE.clone(), new int[] {0, 1, 2}, n, new int[] {0, 1, 2});
        // The point (0.5, 0.25) has weights 0.5 (v0), 0.25 (v1), 0.25 (v2): mix (0.5, 0.25, 0.5), length 0.75.
        Ray ray = new Ray(new Vec3(0.5, 0.25, 1), new Vec3(0, 0, -1));
        SurfacePoint sp = m.surfaceAt(ray, m.intersect(ray, 10, 0), 0);
        assertTrue(sp.isSmooth());
        assertEquals(new Vec3(0, 0, 1), sp.normal());
        Vec3 s = sp.shadingNormal();
        assertEquals(2.0 / 3, s.x(), 1e-7);
        assertEquals(1.0 / 3, s.y(), 1e-7);
        assertEquals(2.0 / 3, s.z(), 1e-7);
    }

    @Test
    void transformedMovesVerticesAndNormals() {
        float[] n = {0, 0, 1};
        TriangleMesh m = TriangleMesh.adopt(SQUARE.clone(), TWO.clone(), n, new int[6]);
        TriangleMesh moved = m.transformed(Transform.of(new Vec3(2, 2, 2), new Vec3(90, 0, 0), new Vec3(0, 0, 5)));
        // The square now lies in the plane y = 0, from z = 5 to z = 7: a ray down -y hits it at t = 3.
        Ray ray = new Ray(new Vec3(1, 3, 6), new Vec3(0, -1, 0));
        double t = Math.min(moved.intersect(ray, 10, 0), moved.intersect(ray, 10, 1));
        assertEquals(3, t);
        int p = moved.intersect(ray, 10, 0) == 3 ? 0 : 1;
        SurfacePoint sp = moved.surfaceAt(ray, t, p);
        assertEquals(0, sp.shadingNormal().x(), 1e-7);
        assertEquals(-1, sp.shadingNormal().y(), 1e-7); // +z turned about x by 90 degrees
        assertEquals(1, Math.abs(sp.normal().y()));
    }

    @Test
    void refusesBadArrays() {
        assertThrows(IllegalArgumentException.class, () -> TriangleMesh.adopt(SQUARE.clone(), new int[] {0, 1, 4}, null, null));
        assertThrows(IllegalArgumentException.class, () -> TriangleMesh.adopt(SQUARE.clone(), new int[] {0, 1, 1}, null, null));
        assertThrows(IllegalArgumentException.class, () -> TriangleMesh.adopt(SQUARE.clone(), new int[0], null, null));
        assertThrows(IllegalArgumentException.class,
                () -> TriangleMesh.adopt(new double[] {0, 0, Double.NaN, 1, 0, 0, 0, 1, 0}, new int[] {0, 1, 2}, null, null));
        assertThrows(IllegalArgumentException.class, () -> TriangleMesh.adopt(SQUARE.clone(), TWO.clone(), new float[3], null));
    }

    @Test
    void degeneracyRuleMatchesTriangle() {
        double[] p = {0, 0, 0, 1, 0, 0, 2, 1e-13, 0, 1e-300, 0, 0, 0, 1e-300, 0};
        assertTrue(TriangleMesh.isDegenerate(p, 0, 1, 2)); // collinear to within 1e-13
        assertFalse(TriangleMesh.isDegenerate(p, 0, 3, 4)); // tiny but well shaped: the careful path
        assertEquals(Triangle.checkedNormal(new Vec3(0, 0, 0), new Vec3(1, 0, 0), new Vec3(2, 1e-13, 0)) == null,
                TriangleMesh.isDegenerate(p, 0, 1, 2));
    }

    @Test
    void memoryIsFlatArrays() {
        TriangleMesh m = TriangleMesh.adopt(SQUARE.clone(), TWO.clone(), null, null);
        assertEquals(8L * 12 + 4L * 6, m.memoryBytes());
    }
}
