package raytracer.hardcases;

import java.util.ArrayList;
import java.util.List;
import raytracer.geometry.Triangle;
import raytracer.math.Vec3;

/**
 * Closed and open triangle meshes built as lists of {@link Triangle}s whose shared vertices are
 * the same doubles, as a mesh file gives them.
 */
final class Meshes {

    private Meshes() {
    }

    /** cos and sin of {@code k / n} turns, exact at the quarter turns. */
    static double[] cosSin(int k, int n) {
        if ((4 * k) % n == 0) {
            int q = ((4 * k / n) % 4 + 4) % 4;
            return new double[][] {{1, 0}, {0, 1}, {-1, 0}, {0, -1}}[q];
        }
        double a = 2 * Math.PI * k / n;
        return new double[] {Math.cos(a), Math.sin(a)};
    }

    /**
     * A sphere of radius {@code r} tessellated in {@code rings} bands of latitude and
     * {@code segments} of longitude, poles on the z axis (each pole a fan of {@code segments}
     * triangles around one vertex), outward winding. Vertices in the planes x = 0 and y = 0 have
     * those coordinates exactly zero.
     */
    static List<Triangle> uvSphere(Vec3 centre, double r, int rings, int segments) {
        Vec3[][] v = new Vec3[rings + 1][segments];
        for (int i = 0; i <= rings; i++) {
            double[] lat = cosSin(i, 2 * rings); // polar angle i/rings of a half turn
            for (int j = 0; j < segments; j++) {
                double[] lon = cosSin(j, segments);
                v[i][j] = centre.plus(new Vec3(r * lat[1] * lon[0], r * lat[1] * lon[1], r * lat[0]));
            }
        }
        Vec3 north = v[0][0], south = v[rings][0];
        List<Triangle> out = new ArrayList<>();
        for (int j = 0; j < segments; j++) {
            int k = (j + 1) % segments;
            out.add(new Triangle(north, v[1][j], v[1][k]));
            for (int i = 1; i < rings - 1; i++) {
                out.add(new Triangle(v[i][j], v[i + 1][j], v[i + 1][k]));
                out.add(new Triangle(v[i][j], v[i + 1][k], v[i][k]));
            }
            out.add(new Triangle(south, v[rings - 1][k], v[rings - 1][j]));
        }
        return out;
    }

    /**
     * A closed double cone: two fans of {@code n} triangles around the apexes {@code (0, 0, +-h)},
     * sharing a ring of radius {@code r} in the plane z = 0.
     */
    static List<Triangle> doubleCone(double r, double h, int n) {
        Vec3 top = new Vec3(0, 0, h), bottom = new Vec3(0, 0, -h);
        Vec3[] ring = new Vec3[n];
        for (int j = 0; j < n; j++) {
            double[] cs = cosSin(j, n);
            ring[j] = new Vec3(r * cs[0], r * cs[1], 0);
        }
        List<Triangle> out = new ArrayList<>();
        for (int j = 0; j < n; j++) {
            Vec3 a = ring[j], b = ring[(j + 1) % n];
            out.add(new Triangle(top, a, b));
            out.add(new Triangle(bottom, b, a));
        }
        return out;
    }

    /** A flat fan of {@code n} triangles around the origin in the plane z = 0 (an open disc). */
    static List<Triangle> flatFan(double r, int n) {
        Vec3[] ring = new Vec3[n];
        for (int j = 0; j < n; j++) {
            double[] cs = cosSin(j, n);
            ring[j] = new Vec3(r * cs[0], r * cs[1], 0);
        }
        List<Triangle> out = new ArrayList<>();
        for (int j = 0; j < n; j++) {
            out.add(new Triangle(Vec3.ZERO, ring[j], ring[(j + 1) % n]));
        }
        return out;
    }
}
