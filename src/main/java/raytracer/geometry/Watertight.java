package raytracer.geometry;

/**
 * The watertight ray/triangle test of Woop, Benthin and Wald (JCGT 2(1), 2013), on raw
 * coordinates so that single triangles and the flat arrays of a mesh share one implementation.
 * Stateless; safe to call from any thread.
 *
 * <h2>Why no ray slips between two triangles, and none hits both</h2>
 * The vertices are translated to the ray origin and sheared so that the ray runs along +z
 * (the shear constants are precomputed per ray in {@link Ray}); the ray then pierces the 2D
 * plane at the origin, and three 2D edge functions decide on which side of each edge it passes.
 * <ol>
 * <li><b>Consistency.</b> A vertex shared by two triangles is transformed from the same doubles
 * by the same operations, so both triangles see the same 2D point; the edge function of a
 * shared edge {@code px qy - py qx} is then computed from the same numbers in both, and comes
 * out exactly negated when the edge is listed the other way round.</li>
 * <li><b>Exact signs.</b> Rounding is monotonic, so the computed difference of the two products
 * never has the wrong sign: it is either right or zero. Where it is zero, it is recomputed with
 * Kahan's fused-multiply-add form ({@link #exactDifference}), whose relative error is below 2
 * ulps: its sign is the sign of the exact edge function of the transformed points, and it is
 * zero only when that is exactly zero. (Woop et al. fall back to double precision from float
 * for the same purpose.)</li>
 * <li><b>Ties.</b> When an edge function is exactly zero the ray passes exactly through the edge,
 * or through a vertex when two are. Counting such a ray as inside both triangles would count
 * one crossing of the surface twice; counting it as outside both would open a crack. The tie
 * is broken by evaluating the edge function at the pierce point pushed by an infinitesimal
 * {@code (delta, delta eta)}, {@code 0 < eta << 1} (a symbolic perturbation, the same for every
 * triangle the ray is tested against): the point is then inside the triangle when the edge's
 * inward gradient {@code g} has {@code g.x > 0}, or {@code g.x == 0} and {@code g.y > 0}. That is
 * the "top-left" rule of rasterisers, written for both windings. The two triangles of a shared
 * edge have exactly opposite gradients, so exactly one of them takes the ray; around a shared
 * vertex, exactly one triangle of the fan contains the perturbed point.</li>
 * </ol>
 * Together: over a closed mesh, each crossing of the surface is counted exactly once.
 *
 * <p>A hit is kept only if its {@code t} is positive beyond a conservative bound on its rounding
 * error: the origin of a ray that starts on the triangle does not count as a hit, and neither
 * does a triangle that the ray sees edge-on to within rounding (its projected area is then
 * rounding noise, and so would be the hit point).
 */
public final class Watertight {

    /** Unit roundoff of double precision. */
    private static final double U = 0x1p-53;
    /** {@code gamma(n) = n u / (1 - n u)}, the bound on the relative error of n roundings. */
    private static final double GAMMA2 = 2 * U / (1 - 2 * U), GAMMA3 = 3 * U / (1 - 3 * U),
            GAMMA5 = 5 * U / (1 - 5 * U);

    private Watertight() {
    }

    private static double pick(int k, double x, double y, double z) {
        return k == 0 ? x : k == 1 ? y : z;
    }

    /**
     * {@code a b - c d} with a relative error below 2 ulps (Kahan's algorithm; Jeannerod, Louvet
     * and Muller, Math. Comp. 82, 2013), so with the sign of the exact value and zero only when
     * the exact value is zero, barring underflow.
     */
    static double exactDifference(double a, double b, double c, double d) {
        double cd = c * d;
        double err = Math.fma(-c, d, cd); // cd - c d exactly
        return Math.fma(a, b, -cd) + err;
    }

    /**
     * Whether an edge function that is exactly zero at the ray counts as inside: the inward
     * gradient of the edge ({@code (gx, gy)}, turned inward by the sign of {@code det}) must point
     * to the side of the symbolic perturbation {@code (delta, delta eta)}.
     */
    private static boolean ownsTie(double gx, double gy, double det) {
        if (det < 0) {
            gx = -gx;
            gy = -gy;
        }
        return gx > 0 || (gx == 0 && gy > 0);
    }

    /**
     * The parameter {@code t} with {@code 0 < t < tMax} at which the ray meets the triangle
     * {@code (a, b, c)}, or {@link Double#POSITIVE_INFINITY}; never NaN. Either winding is hit.
     * A ray through a shared edge or vertex of a closed mesh hits exactly one of the triangles
     * around it (see the class comment); a ray in the triangle's plane does not hit it.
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
        // Edge functions (twice the signed areas seen from the ray), with exact signs.
        double u = cxs * bys - cys * bxs;
        double v = axs * cys - ays * cxs;
        double w = bxs * ays - bys * axs;
        if (u == 0) {
            u = exactDifference(cxs, bys, cys, bxs);
        }
        if (v == 0) {
            v = exactDifference(axs, cys, ays, cxs);
        }
        if (w == 0) {
            w = exactDifference(bxs, ays, bys, axs);
        }
        if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0)) {
            return Double.POSITIVE_INFINITY;
        }
        if (u == 0 || v == 0 || w == 0) { // the ray passes through an edge or a vertex: who owns it
            double det = u + v + w;
            if (det == 0 || (u == 0 && !ownsTie(cys - bys, bxs - cxs, det))
                    || (v == 0 && !ownsTie(ays - cys, cxs - axs, det))
                    || (w == 0 && !ownsTie(bys - ays, axs - bxs, det))) {
                return Double.POSITIVE_INFINITY;
            }
        }
        return distance(ray.sz, tMax, axs, ays, akz, bxs, bys, bkz, cxs, cys, ckz, u, v, w);
    }

    /**
     * The same test as {@link #intersect(Ray, double, double, double, double, double, double,
     * double, double, double, double)}, with the same result bit for bit, on the triangle whose
     * nine coordinates are {@code v[k..k+8]} (vertex a, then b, then c). It is written for the
     * hot loop of an acceleration structure: the vertices are read already permuted by the ray's
     * axes, and the rare case of an edge function that rounds to exactly zero (the exact
     * recomputation and the tie rule) is left to the general method, so that this one stays small
     * enough for the compiler to inline. The translated, permuted and sheared coordinates are
     * computed by the same operations in the same order as there, hence the same doubles.
     */
    public static double intersect(Ray ray, double tMax, double[] v, int k) {
        int kx = ray.kx, ky = ray.ky, kz = ray.kz;
        double ox = pick(kx, ray.ox, ray.oy, ray.oz), oy = pick(ky, ray.ox, ray.oy, ray.oz),
                oz = pick(kz, ray.ox, ray.oy, ray.oz);
        double sx = ray.sx, sy = ray.sy;
        int ix = k + kx, iy = k + ky, iz = k + kz;
        double akz = v[iz] - oz, bkz = v[iz + 3] - oz, ckz = v[iz + 6] - oz;
        return sheared(ray, tMax, v, k,
                (v[ix] - ox) - sx * akz, (v[iy] - oy) - sy * akz, akz,
                (v[ix + 3] - ox) - sx * bkz, (v[iy + 3] - oy) - sy * bkz, bkz,
                (v[ix + 6] - ox) - sx * ckz, (v[iy + 6] - oy) - sy * ckz, ckz);
    }

    /**
     * The test on the translated and sheared vertices ({@code axs, ays} and the unsheared depth
     * {@code akz} of vertex a, and so on), split from {@link #intersect(Ray, double, double[], int)}
     * so that each part is small enough to be inlined. The mixed-sign test comes first: a zero
     * edge function, recomputed exactly, cannot make a triangle with edge functions of both signs
     * a hit, so the general method (the exact recomputation and the tie rule) is called only when
     * none are of opposite signs and one is zero.
     */
    private static double sheared(Ray ray, double tMax, double[] v, int k,
                                  double axs, double ays, double akz, double bxs, double bys, double bkz,
                                  double cxs, double cys, double ckz) {
        double u = cxs * bys - cys * bxs;
        double vv = axs * cys - ays * cxs;
        double w = bxs * ays - bys * axs;
        if ((u < 0 || vv < 0 || w < 0) && (u > 0 || vv > 0 || w > 0)) {
            return Double.POSITIVE_INFINITY;
        }
        if (u == 0 || vv == 0 || w == 0) {
            return intersectOnEdge(ray, tMax, v, k);
        }
        return distance(ray.sz, tMax, axs, ays, akz, bxs, bys, bkz, cxs, cys, ckz, u, vv, w);
    }

    /**
     * The last steps of both tests once the edge functions agree in sign (and any tie is owned):
     * the ray's {@code t} if it lies in {@code (0, tMax)} beyond its rounding error, else
     * {@code +inf}. {@code t} is the barycentric mean of the sheared depths, so it lies between the
     * vertices' depths. It is kept only if it is positive beyond its rounding error (pbrt-v4,
     * section 6.8.7): a bound on the error of the sheared coordinates (translation, shear: 5
     * roundings in x and y, 3 in z), carried through the edge functions and the division. This
     * rejects a ray that starts on the triangle, and one that lies in its plane to within
     * rounding, whose tiny det makes the barycentric t meaningless.
     */
    private static double distance(double sz, double tMax, double axs, double ays, double akz,
                                   double bxs, double bys, double bkz, double cxs, double cys, double ckz,
                                   double u, double v, double w) {
        double det = u + v + w; // the terms have one sign, so det has it too, without cancellation
        if (det == 0) { // the ray lies in the triangle's plane, or the triangle is seen edge-on
            return Double.POSITIVE_INFINITY;
        }
        double azs = sz * akz, bzs = sz * bkz, czs = sz * ckz;
        double t = (u * azs + v * bzs + w * czs) / det;
        if (!(t > 0 && t < tMax)) {
            return Double.POSITIVE_INFINITY;
        }
        return t > errorOfT(axs, ays, azs, bxs, bys, bzs, cxs, cys, czs, u, v, w, det)
                ? t : Double.POSITIVE_INFINITY;
    }

    /** The general test on {@code v[k..k+8]}: the cold path of {@link #intersect(Ray, double, double[], int)}. */
    private static double intersectOnEdge(Ray ray, double tMax, double[] v, int k) {
        return intersect(ray, tMax, v[k], v[k + 1], v[k + 2], v[k + 3], v[k + 4], v[k + 5],
                v[k + 6], v[k + 7], v[k + 8]);
    }

    /** The bound on the rounding error of {@code t} described in the general method. */
    private static double errorOfT(double axs, double ays, double azs, double bxs, double bys, double bzs,
                                   double cxs, double cys, double czs, double u, double v, double w, double det) {
        double maxX = Math.max(Math.abs(axs), Math.max(Math.abs(bxs), Math.abs(cxs)));
        double maxY = Math.max(Math.abs(ays), Math.max(Math.abs(bys), Math.abs(cys)));
        double maxZ = Math.max(Math.abs(azs), Math.max(Math.abs(bzs), Math.abs(czs)));
        double maxE = Math.max(Math.abs(u), Math.max(Math.abs(v), Math.abs(w)));
        double errX = GAMMA5 * (maxX + maxZ), errY = GAMMA5 * (maxY + maxZ), errZ = GAMMA3 * maxZ;
        double errE = 2 * (GAMMA2 * maxX * maxY + errY * maxX + errX * maxY);
        return 3 * (GAMMA3 * maxE * maxZ + errE * maxZ + errZ * maxE) / Math.abs(det);
    }

    /**
     * Barycentric weights of vertices {@code a, b, c} of the point where the ray meets the
     * triangle's plane (the ray is assumed to hit the triangle). They sum to 1 up to rounding.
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
