package raytracer.hardcases;

import java.math.BigDecimal;
import java.math.MathContext;
import raytracer.geometry.Ray;
import raytracer.math.Vec3;

/**
 * Exact references for the intersection tests: the doubles of the ray and the shape are taken
 * as exact rational numbers and every product and sum is computed exactly in BigDecimal; only
 * the final square root and division are rounded, to 60 significant digits (far beyond a
 * double's 16), so the results below are the exact answers rounded once.
 */
final class Exact {

    static final MathContext MC = new MathContext(60);

    private Exact() {
    }

    static BigDecimal bd(double v) {
        return new BigDecimal(v);
    }

    /**
     * The two roots {@code t0 <= t1} of {@code |o + t d - c|^2 = r^2} for the ray's own doubles
     * (its direction need not be exactly unit), or {@code null} when the line misses the sphere.
     */
    static BigDecimal[] sphereRoots(Ray ray, Vec3 c, double r) {
        BigDecimal fx = bd(ray.ox).subtract(bd(c.x())), fy = bd(ray.oy).subtract(bd(c.y())),
                fz = bd(ray.oz).subtract(bd(c.z()));
        BigDecimal dx = bd(ray.dx), dy = bd(ray.dy), dz = bd(ray.dz);
        BigDecimal a = dx.multiply(dx).add(dy.multiply(dy)).add(dz.multiply(dz));
        BigDecimal b = fx.multiply(dx).add(fy.multiply(dy)).add(fz.multiply(dz));
        BigDecimal cc = fx.multiply(fx).add(fy.multiply(fy)).add(fz.multiply(fz)).subtract(bd(r).multiply(bd(r)));
        BigDecimal disc = b.multiply(b).subtract(a.multiply(cc));
        if (disc.signum() < 0) {
            return null;
        }
        BigDecimal s = disc.sqrt(MC);
        return new BigDecimal[] {b.negate().subtract(s).divide(a, MC), b.negate().add(s).divide(a, MC)};
    }

    /** {@code |p - c| - r}, the signed distance of a point from the sphere, to 60 digits. */
    static BigDecimal sphereDistance(Vec3 p, Vec3 c, double r) {
        BigDecimal x = bd(p.x()).subtract(bd(c.x())), y = bd(p.y()).subtract(bd(c.y())), z = bd(p.z()).subtract(bd(c.z()));
        return x.multiply(x).add(y.multiply(y)).add(z.multiply(z)).sqrt(MC).subtract(bd(r));
    }

    /**
     * Where the ray's line meets the plane of triangle {@code (a, b, c)}: {@code {t, u, v, w}}
     * with barycentric weights u, v, w of a, b, c (summing to 1), or {@code null} when the ray is
     * parallel to the plane.
     */
    static BigDecimal[] triangle(Ray ray, Vec3 a, Vec3 b, Vec3 c) {
        BigDecimal[] o = {bd(ray.ox), bd(ray.oy), bd(ray.oz)};
        BigDecimal[] d = {bd(ray.dx), bd(ray.dy), bd(ray.dz)};
        BigDecimal[] e1 = sub(b, a), e2 = sub(c, a);
        BigDecimal[] s = {o[0].subtract(bd(a.x())), o[1].subtract(bd(a.y())), o[2].subtract(bd(a.z()))};
        // o + t d = a + v' e1 + w' e2  <=>  [-d e1 e2] (t, v', w') = s, by Cramer's rule.
        BigDecimal[] md = {d[0].negate(), d[1].negate(), d[2].negate()};
        BigDecimal det = det3(md, e1, e2);
        if (det.signum() == 0) {
            return null;
        }
        BigDecimal t = det3(s, e1, e2).divide(det, MC);
        BigDecimal v = det3(md, s, e2).divide(det, MC);
        BigDecimal w = det3(md, e1, s).divide(det, MC);
        return new BigDecimal[] {t, BigDecimal.ONE.subtract(v).subtract(w), v, w};
    }

    /** Signed distance of a point from the plane through {@code q} with normal {@code n}, to 60 digits. */
    static BigDecimal planeDistance(Vec3 p, Vec3 q, Vec3 n) {
        BigDecimal x = bd(p.x()).subtract(bd(q.x())), y = bd(p.y()).subtract(bd(q.y())), z = bd(p.z()).subtract(bd(q.z()));
        BigDecimal dot = x.multiply(bd(n.x())).add(y.multiply(bd(n.y()))).add(z.multiply(bd(n.z())));
        BigDecimal len = bd(n.x()).pow(2).add(bd(n.y()).pow(2)).add(bd(n.z()).pow(2)).sqrt(MC);
        return dot.divide(len, MC);
    }

    /**
     * Signed distance of a point from the plane through the triangle's three vertices, to 60
     * digits.
     */
    static BigDecimal triangleDistance(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
        return triangleDistance(new BigDecimal[] {bd(p.x()), bd(p.y()), bd(p.z())}, a, b, c);
    }

    /** The same for a point given exactly. */
    static BigDecimal triangleDistance(BigDecimal[] p, Vec3 a, Vec3 b, Vec3 c) {
        BigDecimal[] e1 = sub(b, a), e2 = sub(c, a);
        BigDecimal[] s = {p[0].subtract(bd(a.x())), p[1].subtract(bd(a.y())), p[2].subtract(bd(a.z()))};
        BigDecimal nx = e1[1].multiply(e2[2]).subtract(e1[2].multiply(e2[1]));
        BigDecimal ny = e1[2].multiply(e2[0]).subtract(e1[0].multiply(e2[2]));
        BigDecimal nz = e1[0].multiply(e2[1]).subtract(e1[1].multiply(e2[0]));
        BigDecimal len = nx.pow(2).add(ny.pow(2)).add(nz.pow(2)).sqrt(MC);
        return s[0].multiply(nx).add(s[1].multiply(ny)).add(s[2].multiply(nz)).divide(len, MC);
    }

    private static BigDecimal[] sub(Vec3 p, Vec3 q) {
        return new BigDecimal[] {bd(p.x()).subtract(bd(q.x())), bd(p.y()).subtract(bd(q.y())), bd(p.z()).subtract(bd(q.z()))};
    }

    /** Determinant of the matrix whose columns are p, q, r. */
    private static BigDecimal det3(BigDecimal[] p, BigDecimal[] q, BigDecimal[] r) {
        return p[0].multiply(q[1].multiply(r[2]).subtract(q[2].multiply(r[1])))
                .subtract(q[0].multiply(p[1].multiply(r[2]).subtract(p[2].multiply(r[1]))))
                .add(r[0].multiply(p[1].multiply(q[2]).subtract(p[2].multiply(q[1]))));
    }

    /** |computed - exact| in ulps of the exact value (as a double); +inf if computed is not finite. */
    static double ulps(double computed, BigDecimal exact) {
        if (!Double.isFinite(computed)) {
            return Double.POSITIVE_INFINITY;
        }
        double e = exact.doubleValue();
        return bd(computed).subtract(exact).abs().doubleValue() / Math.ulp(e);
    }
}
