package raytracer.geometry;

import raytracer.math.Vec3;

/**
 * A ring torus about the y axis, centred on the origin: the points at distance {@code minor}
 * from the circle of radius {@code major} in the plane {@code y = 0}, with {@code 0 < minor <
 * major}. A solid. It is placed and oriented by a {@link Transformed}. Immutable; safe to share
 * between threads.
 *
 * <h2>Why the textbook method fails</h2>
 * A ray meets the torus where the quartic {@code P(t) = (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2)}
 * vanishes. Expanded in {@code t} from the ray's origin and solved in closed form (Ferrari's
 * method through the resolvent cubic), it loses its roots three ways: near the tube {@code P} is
 * a difference of two terms of size {@code R^4} whose difference is of size {@code R^2 r^2}, so a
 * thin torus ({@code r / R = 1e-3}) keeps six fewer digits; the coefficients of a torus far from
 * the origin are powers of the distance, which cancel again; and the closed form itself takes
 * square and cube roots of differences that vanish at double roots, which is what a ray grazing
 * the tube is. The result is speckles and holes (docs/accuracy.md, case 12).
 *
 * <h2>The method here</h2>
 * <ol>
 * <li>Units of {@code R} ({@code R = 1}), so no power of a coordinate can overflow, and the ray's
 * origin moved along the ray to the point nearest the centre (the shift added back to the roots):
 * every coordinate that follows is of the size of the torus, however far the ray started.</li>
 * <li>The roots are bracketed between the ends of the ray's span in the bounding sphere and the
 * slab {@code |y| <= r}, and the critical points of the quartic: its derivative's roots are found
 * the same way from the roots of the second derivative, a quadratic (Yuksel, "High-Performance
 * Polynomial Root Finding for Graphics", HPG 2022). Between two critical points the quartic is
 * monotonic, so it has a root there exactly when it changes sign.</li>
 * <li>The signs and the root itself are not taken from the quartic's coefficients but from its
 * factor {@code G = (rho - R)^2 + y^2 - r^2}, {@code rho = sqrt(x^2 + z^2)}, at the point of the
 * ray: the quartic is {@code G ((rho + R)^2 + y^2 - r^2)} and the second factor is positive for a
 * ring torus. {@code G} is the squared distance to the core circle minus {@code r^2}, computed
 * without cancellation beyond the rounding of the point itself, so the root, refined by Newton's
 * method safeguarded by bisection on the bracket until the bracket cannot shrink, is as accurate
 * as the point's coordinates allow. The coefficients only place the critical points, where an
 * error moves the quartic's value by its square.</li>
 * <li>An origin on the surface to within the rounding of {@code G} at the origin gives the root
 * 0, as for the sphere, so a secondary ray never hits the tube it leaves.</li>
 * </ol>
 * A ray that grazes the tube closer than the rounding of its critical point may miss it: the
 * answer is then within rounding of a tangent ray's, not a speckle.
 *
 * <p>Hit points are projected onto the tube (onto the sphere of radius {@code r} about the
 * nearest point of the core circle); the normal points out.
 */
public final class Torus implements Shape {

    /** Bound on the rounding of {@code G} at a point: {@code 32 u} times the size of its terms (see {@link #onSurface}). */
    private static final double G_ROUNDING = 0x1p-48;
    private static final int MAX_ITERATIONS = 100;

    private final double major, minor, rr, magnitude;

    public Torus(double major, double minor) {
        if (!(major > 0) || !(minor > 0) || !GeometryRange.contains(major) || !GeometryRange.contains(minor)) {
            throw new IllegalArgumentException("torus radii must be positive and not exceed " + GeometryRange.MAX);
        }
        if (!(minor < major)) {
            throw new IllegalArgumentException("the minor radius must be smaller than the major one (a ring torus): "
                    + "major " + major + ", minor " + minor);
        }
        this.major = major;
        this.minor = minor;
        this.rr = minor / major;
        if (!(rr > 0)) {
            throw new IllegalArgumentException("the minor radius is too small against the major one: " + minor);
        }
        this.magnitude = major + minor;
    }

    public double major() {
        return major;
    }

    public double minor() {
        return minor;
    }

    /**
     * The real roots of the ray's line, in increasing order, in ray parameters (0 to 4, a double
     * root twice). With {@code out}: appended to it, and 0 returned. Without: the first of them in
     * {@code (0, tMax)}, or {@link Double#POSITIVE_INFINITY}, found as the roots come (in order),
     * without looking for the later ones.
     */
    private double roots(Ray ray, double tMax, Crossings out) {
        double inv = 1 / major;
        double ox = ray.ox * inv, oy = ray.oy * inv, oz = ray.oz * inv;
        double dx = ray.dx, dy = ray.dy, dz = ray.dz;
        double dd = dx * dx + dy * dy + dz * dz;
        // The point of the line nearest the centre.
        double tc = -(ox * dx + oy * dy + oz * dz) / dd;
        double px = ox + tc * dx, py = oy + tc * dy, pz = oz + tc * dz;
        double m2 = px * px + py * py + pz * pz;
        double bound = 1 + rr;
        double h2 = (bound * bound - m2) / dd;
        if (!(h2 >= 0)) {
            return Double.POSITIVE_INFINITY;
        }
        double half = Math.sqrt(h2);
        // Slightly wider than the bounding sphere and the slab, for their rounding: the signs of G decide.
        double pad = 0x1p-30 * bound;
        double lo = -half - pad, hi = half + pad;
        if (dy == 0) {
            if (Math.abs(py) > rr) {
                return Double.POSITIVE_INFINITY;
            }
        } else {
            double ya = (-rr - py) / dy, yb = (rr - py) / dy;
            lo = Math.max(lo, Math.min(ya, yb) - pad);
            hi = Math.min(hi, Math.max(ya, yb) + pad);
        }
        if (!(lo < hi)) {
            return Double.POSITIVE_INFINITY;
        }
        // The quartic in s (the parameter from the moved origin): |p|^2 = dd s^2 + 2 B s + m2,
        // x^2 + z^2 = a s^2 + 2 b s + c.
        double bq = px * dx + py * dy + pz * dz;
        double kk = m2 + 1 - rr * rr;
        double a = dx * dx + dz * dz, b = px * dx + pz * dz, c = px * px + pz * pz;
        double c4 = dd * dd, c3 = 4 * dd * bq, c2 = 4 * bq * bq + 2 * dd * kk - 4 * a, c1 = 4 * bq * kk - 8 * b;
        // Critical points of the quartic: roots of P' = 4 c4 s^3 + 3 c3 s^2 + 2 c2 s + c1 in (lo, hi),
        // bracketed by lo, the roots of P'' = 12 c4 s^2 + 6 c3 s + 2 c2 inside (lo, hi), and hi
        // (e0 .. e3, the first ne of them).
        double qa = 12 * c4, qb = 6 * c3, qc = 2 * c2;
        double e1 = hi, e2 = hi, e3 = hi;
        int ne = 1;
        if (qa == 0) {
            if (qb != 0) {
                double r = -qc / qb;
                if (r > lo && r < hi) {
                    e1 = r;
                    ne++;
                }
            }
        } else {
            double disc = qb * qb - 4 * qa * qc;
            if (disc >= 0) {
                double q = -0.5 * (qb + Math.copySign(Math.sqrt(disc), qb));
                if (q == 0) {
                    if (0 > lo && 0 < hi) {
                        e1 = 0;
                        ne++;
                    }
                } else {
                    double r0 = q / qa, r1 = qc / q;
                    double rmin = Math.min(r0, r1), rmax = Math.max(r0, r1);
                    if (rmin > lo && rmin < hi) {
                        e1 = rmin;
                        ne++;
                    }
                    if (rmax > lo && rmax < hi) {
                        if (ne == 1) {
                            e1 = rmax;
                        } else {
                            e2 = rmax;
                        }
                        ne++;
                    }
                }
            }
        }
        ne++; // hi: e1, e2 or e3, whichever follows the roots
        // The critical points found in the intervals (e_i, e_i+1) of P', then hi: the roots of G
        // lie between consecutive ones, and are taken as each critical point is found.
        int from = out == null ? 0 : out.size();
        int n = 0; // roots found
        boolean onSurface = false, seenPositive = false, haveNonPositive = false;
        double lastNonPositive = 0;
        double prev = lo, gPrev = g(px, py, pz, dx, dy, dz, lo);
        int interval = 0; // index of the interval (prev, v) among the critical points
        for (int i = 0; i < ne; i++) {
            double v;
            if (i + 1 < ne) {
                double u = i == 0 ? lo : i == 1 ? e1 : e2, w = i == 0 ? e1 : i == 1 ? e2 : e3;
                double fu = cubic(c4, c3, c2, c1, u), fw = cubic(c4, c3, c2, c1, w);
                if (fu == 0) {
                    if (!(u > prev)) {
                        continue;
                    }
                    v = u;
                } else if ((fu < 0) != (fw < 0) && fw != 0) {
                    v = cubicRoot(c4, c3, c2, c1, u, w, fu);
                } else {
                    continue;
                }
            } else {
                v = hi;
            }
            double gu = gPrev, gv = g(px, py, pz, dx, dy, dz, v);
            double u = prev;
            prev = v;
            gPrev = gv;
            int k = interval++;
            // 0, 1 or 2 roots in (u, v): a root exactly at a critical point touches the tube, a
            // double root, counted twice (in and out) as a tangent sphere's is; at the end of the
            // span, a simple one.
            int count;
            double r;
            if (gu == 0) {
                r = tc + u;
                count = k > 0 ? 2 : 1;
            } else if ((gu < 0) != (gv < 0) && gv != 0) {
                r = tc + refine(px, py, pz, dx, dy, dz, u, v, gu);
                count = 1;
            } else {
                continue;
            }
            for (int j = 0; j < count; j++) {
                if (out != null) {
                    out.add(r, 0);
                    n++;
                    continue;
                }
                if (n++ == 0) {
                    onSurface = onSurface(ox, oy, oz);
                }
                // Without the origin on the surface, the first positive root is the hit. With it,
                // the root nearest the origin is the origin itself (0): the last non-positive root
                // or the first positive one, whichever is nearer (the former on a tie).
                if (onSurface) {
                    if (!(r > 0)) {
                        lastNonPositive = r;
                        haveNonPositive = true;
                        continue;
                    }
                    if (!seenPositive) {
                        seenPositive = true;
                        if (!haveNonPositive || Math.abs(r) < Math.abs(lastNonPositive)) {
                            continue;
                        }
                    }
                }
                double t = r * major;
                if (t > 0) {
                    return t < tMax ? t : Double.POSITIVE_INFINITY;
                }
            }
        }
        if (out == null) {
            return Double.POSITIVE_INFINITY;
        }
        if (n > 0 && onSurface(ox, oy, oz)) {
            // The root at the origin, whichever sign rounding gave it, is the origin itself.
            int nearest = from;
            for (int i = from + 1; i < from + n; i++) {
                if (Math.abs(out.t(i)) < Math.abs(out.t(nearest))) {
                    nearest = i;
                }
            }
            out.set(nearest, 0);
            out.sortParameters(from);
        }
        out.multiply(from, major);
        return 0;
    }

    /**
     * Whether the point (in units of R) lies on the tube as far as the rounding of {@code G} can
     * tell: {@code |G|} within {@link #G_ROUNDING} times the terms of {@code G} and of the error
     * that the point's own coordinates carry into it ({@code 2 r |p|}, a few ulps of the point
     * moved along the gradient, whose length is {@code 2 r} at the surface).
     */
    private boolean onSurface(double x, double y, double z) {
        double rho = Math.sqrt(x * x + z * z);
        double e = rho - 1;
        double gv = e * e + y * y - rr * rr;
        double size = rho * Math.abs(e) + e * e + y * y + rr * rr
                + rr * (1 + Math.abs(x) + Math.abs(y) + Math.abs(z));
        return Math.abs(gv) <= G_ROUNDING * size;
    }

    /** {@code G} at parameter {@code s} of the moved ray. */
    private double g(double px, double py, double pz, double dx, double dy, double dz, double s) {
        double x = px + s * dx, y = py + s * dy, z = pz + s * dz;
        double e = Math.sqrt(x * x + z * z) - 1;
        return e * e + y * y - rr * rr;
    }

    /**
     * The root of {@code G} in {@code (u, v)}, where it changes sign ({@code gu} at {@code u}):
     * Newton steps, each replaced by a bisection when it would leave the bracket, until the
     * bracket cannot shrink further.
     */
    private double refine(double px, double py, double pz, double dx, double dy, double dz, double u, double v,
                          double gu) {
        double a = u, b = v;
        boolean negAtA = gu < 0;
        double x = 0.5 * (a + b);
        for (int it = 0; it < MAX_ITERATIONS; it++) {
            double qx = px + x * dx, qy = py + x * dy, qz = pz + x * dz;
            double rho = Math.sqrt(qx * qx + qz * qz);
            double e = rho - 1;
            double gx = e * e + qy * qy - rr * rr;
            if (gx == 0) {
                return x;
            }
            if ((gx < 0) == negAtA) {
                a = x;
            } else {
                b = x;
            }
            double drho = rho > 0 ? (qx * dx + qz * dz) / rho : 0;
            double dg = 2 * e * drho + 2 * qy * dy;
            double next = x - gx / dg;
            if (!(next > a && next < b)) {
                next = 0.5 * (a + b);
            }
            if (next == x || !(a < next && next < b)) {
                return x;
            }
            x = next;
        }
        return x;
    }

    private static double cubic(double c4, double c3, double c2, double c1, double s) {
        return ((4 * c4 * s + 3 * c3) * s + 2 * c2) * s + c1;
    }

    /** The root of the quartic's derivative in {@code (u, v)}, where it changes sign: the same safeguarded Newton. */
    private static double cubicRoot(double c4, double c3, double c2, double c1, double u, double v, double fu) {
        double a = u, b = v;
        boolean negAtA = fu < 0;
        double x = 0.5 * (a + b);
        for (int it = 0; it < MAX_ITERATIONS; it++) {
            double f = cubic(c4, c3, c2, c1, x);
            if (f == 0) {
                return x;
            }
            if ((f < 0) == negAtA) {
                a = x;
            } else {
                b = x;
            }
            double df = (12 * c4 * x + 6 * c3) * x + 2 * c2;
            double next = x - f / df;
            if (!(next > a && next < b)) {
                next = 0.5 * (a + b);
            }
            if (next == x || !(a < next && next < b)) {
                return x;
            }
            x = next;
        }
        return x;
    }

    @Override
    public double intersect(Ray ray, double tMax, int primitive) {
        return roots(ray, tMax, null);
    }

    @Override
    public boolean isSolid() {
        return true;
    }

    @Override
    public boolean crossings(Ray ray, Crossings out) {
        int from = out.size();
        roots(ray, Double.POSITIVE_INFINITY, out);
        if (((out.size() - from) & 1) != 0) { // a root lost to rounding at a tangency: keep inside and outside paired
            out.truncate(from);
        }
        return false;
    }

    @Override
    public SurfacePoint surfaceAt(Ray ray, double t, int primitive) {
        double x = ray.ox + t * ray.dx, y = ray.oy + t * ray.dy, z = ray.oz + t * ray.dz;
        double rho = Math.sqrt(x * x + z * z);
        double cx = rho > 0 ? major * x / rho : major, cz = rho > 0 ? major * z / rho : 0;
        double vx = x - cx, vy = y, vz = z - cz;
        double len = Math.sqrt(vx * vx + vy * vy + vz * vz);
        Vec3 n = len > 0 ? new Vec3(vx / len, vy / len, vz / len) : new Vec3(cx / major, 0, cz / major);
        Vec3 p = new Vec3(cx + minor * n.x(), minor * n.y(), cz + minor * n.z());
        return new SurfacePoint(p, n, magnitude);
    }

    @Override
    public Aabb bounds(int primitive) {
        double e = major + minor;
        return new Aabb(new Vec3(-e, -minor, -e), new Vec3(e, minor, e));
    }

    @Override
    public String toString() {
        return "Torus[major=" + major + ", minor=" + minor + "]";
    }
}
