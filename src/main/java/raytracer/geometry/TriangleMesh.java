package raytracer.geometry;

import raytracer.math.Transform;
import raytracer.math.Vec3;

/**
 * A triangle mesh kept in flat arrays: vertex positions (three doubles a vertex), the three
 * vertex indices of each triangle, and optionally unit vertex normals (three floats a normal)
 * with the three normal indices of each triangle. Each triangle is one primitive of the shape, so
 * that an acceleration structure holds the triangles individually while the mesh stores no object
 * per triangle. Immutable once built (the arrays are never exposed); safe to share between threads.
 *
 * <p>Intersection is {@link Watertight#intersect} on the raw coordinates, exactly as for a single
 * {@link Triangle}: a ray through an edge shared by two triangles hits one of them.
 *
 * <p>With vertex normals the mesh shades smoothly: {@link SurfacePoint#shadingNormal()} is the
 * barycentric interpolation of the corner normals, while {@link SurfacePoint#normal()} stays the
 * triangle's geometric normal, which secondary rays use to leave the surface on the right side.
 */
public final class TriangleMesh implements Shape {

    private final double[] p;
    private final int[] tri;
    private final float[] normals;
    private final int[] normalTri;
    private final int triangleCount;

    private TriangleMesh(double[] positions, int[] triangles, float[] normals, int[] normalTriangles) {
        this.p = positions;
        this.tri = triangles;
        this.normals = normals;
        this.normalTri = normalTriangles;
        this.triangleCount = triangles.length / 3;
    }

    /**
     * A mesh over the given arrays, which it takes over: the caller must not change them afterwards
     * (this saves a copy of arrays of millions of entries).
     *
     * @param positions       x, y, z of each vertex; finite
     * @param triangles       three vertex indices per triangle; at least one triangle; no
     *                        degenerate triangle (see {@link #isDegenerate})
     * @param normals         x, y, z of each vertex normal (need not be unit), or {@code null} for
     *                        flat shading with the geometric normal
     * @param normalTriangles three indices into {@code normals} per triangle, or {@code null}
     *                        (exactly when {@code normals} is)
     * @throws IllegalArgumentException if any of the above does not hold
     */
    public static TriangleMesh adopt(double[] positions, int[] triangles, float[] normals, int[] normalTriangles) {
        if (positions.length % 3 != 0 || triangles.length % 3 != 0) {
            throw new IllegalArgumentException("mesh arrays must hold whole vertices and triangles");
        }
        if (triangles.length == 0) {
            throw new IllegalArgumentException("a mesh needs at least one triangle");
        }
        for (double v : positions) {
            if (!Double.isFinite(v)) {
                throw new IllegalArgumentException("mesh vertex coordinates must be finite");
            }
        }
        int nv = positions.length / 3;
        for (int i = 0; i < triangles.length; i += 3) {
            int a = triangles[i], b = triangles[i + 1], c = triangles[i + 2];
            if (a < 0 || a >= nv || b < 0 || b >= nv || c < 0 || c >= nv) {
                throw new IllegalArgumentException("triangle " + i / 3 + " refers to a vertex that does not exist");
            }
            if (isDegenerate(positions, a, b, c)) {
                throw new IllegalArgumentException("triangle " + i / 3 + " is degenerate");
            }
        }
        if ((normals == null) != (normalTriangles == null)) {
            throw new IllegalArgumentException("vertex normals and their indices come together");
        }
        if (normals != null) {
            if (normals.length % 3 != 0 || normalTriangles.length != triangles.length) {
                throw new IllegalArgumentException("one normal index per triangle corner is needed");
            }
            for (float v : normals) {
                if (!Float.isFinite(v)) {
                    throw new IllegalArgumentException("vertex normals must be finite");
                }
            }
            int nn = normals.length / 3;
            for (int k : normalTriangles) {
                if (k < 0 || k >= nn) {
                    throw new IllegalArgumentException("a triangle refers to a normal that does not exist");
                }
            }
        }
        return new TriangleMesh(positions, triangles, normals, normalTriangles);
    }

    /**
     * Whether the triangle of vertices {@code a, b, c} (indices into {@code positions}) has no
     * well-defined normal, by the rule of {@link Triangle#checkedNormal}: the sine of its angle at
     * {@code a} is at most {@link Triangle#MIN_SINE}. A fast test decides the ordinary case; only
     * when it is near the limit, or could have overflowed or underflowed, is the careful one used.
     */
    public static boolean isDegenerate(double[] positions, int a, int b, int c) {
        int i = 3 * a, j = 3 * b, k = 3 * c;
        double e1x = positions[j] - positions[i], e1y = positions[j + 1] - positions[i + 1],
                e1z = positions[j + 2] - positions[i + 2];
        double e2x = positions[k] - positions[i], e2y = positions[k + 1] - positions[i + 1],
                e2z = positions[k + 2] - positions[i + 2];
        double cx = e1y * e2z - e1z * e2y, cy = e1z * e2x - e1x * e2z, cz = e1x * e2y - e1y * e2x;
        double c2 = cx * cx + cy * cy + cz * cz;
        double l1 = e1x * e1x + e1y * e1y + e1z * e1z, l2 = e2x * e2x + e2y * e2y + e2z * e2z;
        double limit = Triangle.MIN_SINE * Triangle.MIN_SINE * l1 * l2;
        boolean ordinary = l1 > 0x1p-400 && l2 > 0x1p-400 && l1 < 0x1p400 && l2 < 0x1p400;
        if (ordinary && (c2 > 4 * limit || c2 < 0.25 * limit)) {
            return !(c2 > limit);
        }
        return Triangle.checkedNormal(vertex(positions, a), vertex(positions, b), vertex(positions, c)) == null;
    }

    private static Vec3 vertex(double[] positions, int v) {
        return new Vec3(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
    }

    /**
     * This mesh moved by {@code t}: positions mapped as points, normals by the inverse transpose.
     * Triangles that the map makes degenerate (a very flat scale) are dropped.
     *
     * @throws IllegalArgumentException if every triangle becomes degenerate
     */
    public TriangleMesh transformed(Transform t) {
        if (t.isIdentity()) {
            return this;
        }
        double[] q = new double[p.length];
        for (int i = 0; i < p.length; i += 3) {
            double x = p[i], y = p[i + 1], z = p[i + 2];
            q[i] = t.px(x, y, z);
            q[i + 1] = t.py(x, y, z);
            q[i + 2] = t.pz(x, y, z);
        }
        float[] n = null;
        if (normals != null) {
            n = new float[normals.length];
            for (int i = 0; i < n.length; i += 3) {
                double x = normals[i], y = normals[i + 1], z = normals[i + 2];
                double nx = t.nx(x, y, z), ny = t.ny(x, y, z), nz = t.nz(x, y, z);
                double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
                if (len > 0 && Double.isFinite(len)) {
                    nx /= len;
                    ny /= len;
                    nz /= len;
                }
                n[i] = (float) nx;
                n[i + 1] = (float) ny;
                n[i + 2] = (float) nz;
            }
        }
        int kept = 0;
        int[] keptTri = new int[tri.length];
        int[] keptNormal = normalTri == null ? null : new int[tri.length];
        for (int i = 0; i < tri.length; i += 3) {
            if (!isDegenerate(q, tri[i], tri[i + 1], tri[i + 2])) {
                System.arraycopy(tri, i, keptTri, kept, 3);
                if (keptNormal != null) {
                    System.arraycopy(normalTri, i, keptNormal, kept, 3);
                }
                kept += 3;
            }
        }
        if (kept == 0) {
            throw new IllegalArgumentException("the transform flattens every triangle of the mesh");
        }
        if (kept < tri.length) {
            keptTri = java.util.Arrays.copyOf(keptTri, kept);
            keptNormal = keptNormal == null ? null : java.util.Arrays.copyOf(keptNormal, kept);
        }
        return new TriangleMesh(q, keptTri, n, keptNormal);
    }

    /** The same mesh without its vertex normals: flat shading with the geometric normal. */
    public TriangleMesh withoutNormals() {
        return normals == null ? this : new TriangleMesh(p, tri, null, null);
    }

    public int triangleCount() {
        return triangleCount;
    }

    public int vertexCount() {
        return p.length / 3;
    }

    public boolean hasNormals() {
        return normals != null;
    }

    /** Bytes held by the mesh's arrays (positions, indices, normals and their indices). */
    public long memoryBytes() {
        long b = 8L * p.length + 4L * tri.length;
        if (normals != null) {
            b += 4L * normals.length + 4L * normalTri.length;
        }
        return b;
    }

    @Override
    public int primitiveCount() {
        return triangleCount;
    }

    @Override
    public double intersect(Ray ray, double tMax, int primitive) {
        int k = 3 * primitive;
        int a = 3 * tri[k], b = 3 * tri[k + 1], c = 3 * tri[k + 2];
        double[] q = p;
        return Watertight.intersect(ray, tMax, q[a], q[a + 1], q[a + 2], q[b], q[b + 1], q[b + 2],
                q[c], q[c + 1], q[c + 2]);
    }

    @Override
    public SurfacePoint surfaceAt(Ray ray, double t, int primitive) {
        int k = 3 * primitive;
        int a = 3 * tri[k], b = 3 * tri[k + 1], c = 3 * tri[k + 2];
        double[] q = p;
        double ax = q[a], ay = q[a + 1], az = q[a + 2];
        double bx = q[b], by = q[b + 1], bz = q[b + 2];
        double cx = q[c], cy = q[c + 1], cz = q[c + 2];
        double[] w = Watertight.barycentrics(ray, ax, ay, az, bx, by, bz, cx, cy, cz);
        Vec3 point = new Vec3(w[0] * ax + w[1] * bx + w[2] * cx, w[0] * ay + w[1] * by + w[2] * cy,
                w[0] * az + w[1] * bz + w[2] * cz);
        double e1x = bx - ax, e1y = by - ay, e1z = bz - az;
        double e2x = cx - ax, e2y = cy - ay, e2z = cz - az;
        Vec3 normal = new Vec3(e1y * e2z - e1z * e2y, e1z * e2x - e1x * e2z, e1x * e2y - e1y * e2x).normalized();
        double magnitude = Math.max(Math.max(Math.max(Math.abs(ax), Math.abs(ay)), Math.max(Math.abs(az), Math.abs(bx))),
                Math.max(Math.max(Math.abs(by), Math.abs(bz)), Math.max(Math.abs(cx), Math.max(Math.abs(cy), Math.abs(cz)))));
        if (normals == null) {
            return new SurfacePoint(point, normal, magnitude);
        }
        int na = 3 * normalTri[k], nb = 3 * normalTri[k + 1], nc = 3 * normalTri[k + 2];
        float[] n = normals;
        double sx = w[0] * n[na] + w[1] * n[nb] + w[2] * n[nc];
        double sy = w[0] * n[na + 1] + w[1] * n[nb + 1] + w[2] * n[nc + 1];
        double sz = w[0] * n[na + 2] + w[1] * n[nb + 2] + w[2] * n[nc + 2];
        Vec3 s = new Vec3(sx, sy, sz);
        if (s.isZero() || !s.isFinite()) { // opposite corner normals cancel: no better guess than flat
            return new SurfacePoint(point, normal, magnitude);
        }
        return new SurfacePoint(point, normal, magnitude, s.normalized());
    }

    @Override
    public Aabb bounds(int primitive) {
        double[] b = new double[6];
        bounds(primitive, b, 0);
        return new Aabb(new Vec3(b[0], b[1], b[2]), new Vec3(b[3], b[4], b[5]));
    }

    /** Writes min x, y, z then max x, y, z of triangle {@code primitive} to {@code out[at..at+5]}. */
    public void bounds(int primitive, double[] out, int at) {
        int k = 3 * primitive;
        int a = 3 * tri[k], b = 3 * tri[k + 1], c = 3 * tri[k + 2];
        for (int d = 0; d < 3; d++) {
            double u = p[a + d], v = p[b + d], w = p[c + d];
            out[at + d] = Math.min(u, Math.min(v, w));
            out[at + 3 + d] = Math.max(u, Math.max(v, w));
        }
    }

    /**
     * Writes the coordinates of the three vertices of triangle {@code primitive}, x, y, z of each in
     * order, to {@code out[at..at+8]}: the values {@link #intersect} hands to {@link Watertight}, so
     * that a caller keeping its own copy gets the same results bit for bit.
     */
    public void vertices(int primitive, double[] out, int at) {
        int k = 3 * primitive;
        int a = 3 * tri[k], b = 3 * tri[k + 1], c = 3 * tri[k + 2];
        out[at] = p[a];
        out[at + 1] = p[a + 1];
        out[at + 2] = p[a + 2];
        out[at + 3] = p[b];
        out[at + 4] = p[b + 1];
        out[at + 5] = p[b + 2];
        out[at + 6] = p[c];
        out[at + 7] = p[c + 1];
        out[at + 8] = p[c + 2];
    }

    /** Bounds of all vertices: min x, y, z then max x, y, z. */
    public double[] vertexBounds() {
        double[] b = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY,
            Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};
        for (int i = 0; i < p.length; i += 3) {
            for (int d = 0; d < 3; d++) {
                b[d] = Math.min(b[d], p[i + d]);
                b[3 + d] = Math.max(b[3 + d], p[i + d]);
            }
        }
        return b;
    }

    @Override
    public String toString() {
        return "TriangleMesh[" + triangleCount + " triangles, " + vertexCount() + " vertices"
                + (normals != null ? ", smooth normals" : "") + "]";
    }
}
