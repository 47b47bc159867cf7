package raytracer.geometry;

/**
 * The watertight ray/triangle test of Woop, Benthin and Wald (JCGT 2(1), 2013), on raw
 * coordinates so that single triangles and the flat arrays of a mesh share one implementation.
 * Stateless.
 */
public final class Watertight {

    private Watertight() {
    }

    private static double pick(int k, double x, double y, double z) {
        return k == 0 ? x : k == 1 ? y : z;
    }

    /**
     * The parameter {@code t} with {@code 0 < t < tMax} at which the ray meets the triangle
     * {@code (a, b, c)}, or {@link Double#POSITIVE_INFINITY}. A ray through an edge or a vertex
     * hits (edge functions of zero count as inside), a ray in the triangle's plane does not.
     */
    public static double intersect(Ray ray, double tMax,
                                   double ax, double ay, double az,
                                   double bx, double by, double bz,
                                   double cx, double cy, double cz) {
        // Vertices relative to the ray origin.
        ax -= ray.ox; ay -= ray.oy; az -= ray.oz;
        bx -= ray.ox; by -= ray.oy; bz -= ray.oz;
        cx -= ray.ox; cy -= ray.oy; cz -= ray.oz;
        int kx = ray.kx, ky = ray.ky, kz = ray.kz;
        double akz = pick(kz, ax, ay, az), bkz = pick(kz, bx, by, bz), ckz = pick(kz, cx, cy, cz);
        // Shear so that the ray runs along +z.
        double axs = pick(kx, ax, ay, az) - ray.sx * akz, ays = pick(ky, ax, ay, az) - ray.sy * akz;
        double bxs = pick(kx, bx, by, bz) - ray.sx * bkz, bys = pick(ky, bx, by, bz) - ray.sy * bkz;
        double cxs = pick(kx, cx, cy, cz) - ray.sx * ckz, cys = pick(ky, cx, cy, cz) - ray.sy * ckz;
        // Edge functions (twice the signed areas seen from the ray).
        double u = cxs * bys - cys * bxs;
        double v = axs * cys - ays * cxs;
        double w = bxs * ays - bys * axs;
        if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0)) {
            return Double.POSITIVE_INFINITY;
        }
        double det = u + v + w;
        if (det == 0) { // the ray lies in the triangle's plane, or the triangle is seen edge-on
            return Double.POSITIVE_INFINITY;
        }
        double t = (u * ray.sz * akz + v * ray.sz * bkz + w * ray.sz * ckz) / det;
        return t > 0 && t < tMax ? t : Double.POSITIVE_INFINITY;
    }

    /**
     * Barycentric weights of vertices {@code a, b, c} of the point where the ray meets the
     * triangle's plane (the ray is assumed to hit the triangle).
     */
    public static double[] barycentrics(Ray ray,
                                        double ax, double ay, double az,
                                        double bx, double by, double bz,
                                        double cx, double cy, double cz) {
        ax -= ray.ox; ay -= ray.oy; az -= ray.oz;
        bx -= ray.ox; by -= ray.oy; bz -= ray.oz;
        cx -= ray.ox; cy -= ray.oy; cz -= ray.oz;
        int kx = ray.kx, ky = ray.ky, kz = ray.kz;
        double akz = pick(kz, ax, ay, az), bkz = pick(kz, bx, by, bz), ckz = pick(kz, cx, cy, cz);
        double axs = pick(kx, ax, ay, az) - ray.sx * akz, ays = pick(ky, ax, ay, az) - ray.sy * akz;
        double bxs = pick(kx, bx, by, bz) - ray.sx * bkz, bys = pick(ky, bx, by, bz) - ray.sy * bkz;
        double cxs = pick(kx, cx, cy, cz) - ray.sx * ckz, cys = pick(ky, cx, cy, cz) - ray.sy * ckz;
        double u = cxs * bys - cys * bxs;
        double v = axs * cys - ays * cxs;
        double w = bxs * ays - bys * axs;
        double det = u + v + w;
        return new double[] {u / det, v / det, w / det};
    }
}
