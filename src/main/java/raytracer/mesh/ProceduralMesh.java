package raytracer.mesh;

import raytracer.geometry.TriangleMesh;
import raytracer.math.Vec3;

/** Meshes made by formula, for benchmarks and tests that must run without model files. Stateless. */
public final class ProceduralMesh {

    private ProceduralMesh() {
    }

    /** A UV sphere of {@code 2 u (v - 1)} triangles with a bumpy radius. */
    public static TriangleMesh bumpySphere(int u, int v, Vec3 centre, double radius) {
        int nv = u * (v - 1) + 2;
        double[] p = new double[3 * nv];
        int k = 0;
        for (int j = 1; j < v; j++) {
            double theta = Math.PI * j / v;
            for (int i = 0; i < u; i++) {
                double phi = 2 * Math.PI * i / u;
                double rr = radius * (1 + 0.05 * Math.sin(12 * phi) * Math.sin(9 * theta));
                p[k++] = centre.x() + rr * Math.sin(theta) * Math.cos(phi);
                p[k++] = centre.y() + rr * Math.cos(theta);
                p[k++] = centre.z() + rr * Math.sin(theta) * Math.sin(phi);
            }
        }
        int top = nv - 2, bottom = nv - 1;
        p[3 * top] = centre.x();
        p[3 * top + 1] = centre.y() + radius;
        p[3 * top + 2] = centre.z();
        p[3 * bottom] = centre.x();
        p[3 * bottom + 1] = centre.y() - radius;
        p[3 * bottom + 2] = centre.z();
        int[] t = new int[6 * u * (v - 1)];
        int n = 0;
        for (int i = 0; i < u; i++) {
            int a = i, b = (i + 1) % u;
            t[n++] = top;
            t[n++] = b;
            t[n++] = a;
            int c = (v - 2) * u + i, d = (v - 2) * u + (i + 1) % u;
            t[n++] = bottom;
            t[n++] = c;
            t[n++] = d;
        }
        for (int j = 0; j < v - 2; j++) {
            for (int i = 0; i < u; i++) {
                int a = j * u + i, b = j * u + (i + 1) % u, c = a + u, d = b + u;
                t[n++] = a;
                t[n++] = b;
                t[n++] = d;
                t[n++] = a;
                t[n++] = d;
                t[n++] = c;
            }
        }
        return TriangleMesh.adopt(p, java.util.Arrays.copyOf(t, n), null, null);
    }

}
