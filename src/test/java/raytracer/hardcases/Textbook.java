package raytracer.hardcases;

import raytracer.geometry.Aabb;
import raytracer.geometry.Plane;
import raytracer.geometry.Ray;
import raytracer.geometry.Shape;
import raytracer.geometry.Sphere;
import raytracer.geometry.SurfacePoint;
import raytracer.geometry.Torus;
import raytracer.geometry.Transformed;
import raytracer.geometry.Triangle;
import raytracer.math.Vec3;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;

/**
 * The textbook methods, kept here to show what the project's geometry is for: the quadratic
 * {@code t = (-b -+ sqrt(b^2 - 4ac)) / 2a}, Moller-Trumbore with an absolute determinant
 * epsilon, a plane divided through, hit points taken as {@code o + t d}, and a fixed
 * {@code t > T_MIN} that every ray (primary or secondary) must pass instead of an offset of the
 * origin. They are what a first raytracer is usually written with; they are not used by the
 * program. Each is a {@link Shape}, so a whole scene can be rendered with them, by the project's
 * renderer (primary rays only matter) or by {@link TextbookTracer} (secondary rays start at the
 * hit point itself).
 */
final class Textbook {

    /** The fixed epsilon of the textbook: hits at {@code t <= T_MIN} are ignored. */
    static final double T_MIN = 1e-4;
    /** Moller-Trumbore's absolute determinant epsilon. */
    static final double DET_EPSILON = 1e-8;

    private Textbook() {
    }

    /** The same scene with every sphere, plane and triangle replaced by its textbook version. */
    static Scene of(Scene scene) {
        return of(scene, T_MIN);
    }

    /** The same, with the textbook methods accepting hits at {@code t > tMin} (0: no epsilon). */
    static Scene of(Scene scene, double tMin) {
        return new Scene(scene.settings(), scene.camera(), scene.ambient(), scene.background(), scene.lights(),
                scene.objects().stream()
                        .map(o -> new SceneObject(o.kind(), of(o.shape(), tMin), o.material())).toList());
    }

    static Shape of(Shape shape) {
        return of(shape, T_MIN);
    }

    static Shape of(Shape shape, double tMin) {
        if (shape instanceof Sphere s) {
            return new TextbookSphere(s.center(), s.radius(), tMin);
        }
        if (shape instanceof Plane p) {
            return new TextbookPlane(p.point(), p.normal(), tMin);
        }
        if (shape instanceof Triangle t) {
            return new TextbookTriangle(t.v0(), t.v1(), t.v2(), tMin);
        }
        if (shape instanceof Torus t) {
            return new TextbookTorus(Vec3.ZERO, t.major(), t.minor(), tMin);
        }
        if (shape instanceof Transformed w && w.shape() instanceof Torus t && w.transform().isTranslation()) {
            return new TextbookTorus(w.transform().translation(), t.major(), t.minor(), tMin);
        }
        throw new IllegalArgumentException("no textbook version of " + shape);
    }

    /** The textbook quadratic: both roots from {@code (-b -+ sqrt(b^2 - 4ac)) / 2a}, then {@code t > T_MIN}. */
    static double sphere(Ray ray, double tMax, double cx, double cy, double cz, double r) {
        return sphere(ray, tMax, cx, cy, cz, r, T_MIN);
    }

    /** The textbook quadratic with a chosen {@code tMin} (0: no epsilon at all). */
    static double sphere(Ray ray, double tMax, double cx, double cy, double cz, double r, double tMin) {
        double fx = ray.ox - cx, fy = ray.oy - cy, fz = ray.oz - cz;
        double a = ray.dx * ray.dx + ray.dy * ray.dy + ray.dz * ray.dz;
        double b = 2 * (fx * ray.dx + fy * ray.dy + fz * ray.dz);
        double c = fx * fx + fy * fy + fz * fz - r * r;
        double disc = b * b - 4 * a * c;
        if (disc < 0) {
            return Double.POSITIVE_INFINITY;
        }
        double s = Math.sqrt(disc);
        double t0 = (-b - s) / (2 * a), t1 = (-b + s) / (2 * a);
        if (t0 > tMin && t0 < tMax) {
            return t0;
        }
        if (t1 > tMin && t1 < tMax) {
            return t1;
        }
        return Double.POSITIVE_INFINITY;
    }

    /** Moller-Trumbore, rejecting {@code |det| < DET_EPSILON}, then {@code t > T_MIN}. */
    static double triangle(Ray ray, double tMax, Vec3 v0, Vec3 v1, Vec3 v2) {
        return triangle(ray, tMax, v0, v1, v2, T_MIN);
    }

    static double triangle(Ray ray, double tMax, Vec3 v0, Vec3 v1, Vec3 v2, double tMin) {
        double e1x = v1.x() - v0.x(), e1y = v1.y() - v0.y(), e1z = v1.z() - v0.z();
        double e2x = v2.x() - v0.x(), e2y = v2.y() - v0.y(), e2z = v2.z() - v0.z();
        double px = ray.dy * e2z - ray.dz * e2y, py = ray.dz * e2x - ray.dx * e2z, pz = ray.dx * e2y - ray.dy * e2x;
        double det = e1x * px + e1y * py + e1z * pz;
        if (Math.abs(det) < DET_EPSILON) {
            return Double.POSITIVE_INFINITY;
        }
        double inv = 1 / det;
        double sx = ray.ox - v0.x(), sy = ray.oy - v0.y(), sz = ray.oz - v0.z();
        double u = (sx * px + sy * py + sz * pz) * inv;
        if (u < 0 || u > 1) {
            return Double.POSITIVE_INFINITY;
        }
        double qx = sy * e1z - sz * e1y, qy = sz * e1x - sx * e1z, qz = sx * e1y - sy * e1x;
        double v = (ray.dx * qx + ray.dy * qy + ray.dz * qz) * inv;
        if (v < 0 || u + v > 1) {
            return Double.POSITIVE_INFINITY;
        }
        double t = (e2x * qx + e2y * qy + e2z * qz) * inv;
        return t > tMin && t < tMax ? t : Double.POSITIVE_INFINITY;
    }

    /** The plane divided through: {@code t = (p - o).n / d.n}, then {@code t > T_MIN}. */
    static double plane(Ray ray, double tMax, Vec3 point, Vec3 n) {
        return plane(ray, tMax, point, n, T_MIN);
    }

    static double plane(Ray ray, double tMax, Vec3 point, Vec3 n, double tMin) {
        double t = ((point.x() - ray.ox) * n.x() + (point.y() - ray.oy) * n.y() + (point.z() - ray.oz) * n.z())
                / (ray.dx * n.x() + ray.dy * n.y() + ray.dz * n.z());
        return t > tMin && t < tMax ? t : Double.POSITIVE_INFINITY;
    }

    /** The textbook hit point {@code o + t d}, without reprojection. */
    static Vec3 at(Ray ray, double t) {
        return new Vec3(ray.ox + t * ray.dx, ray.oy + t * ray.dy, ray.oz + t * ray.dz);
    }

    /**
     * The textbook torus (Suffern, "Ray Tracing from the Ground Up", 2007, chapter 19): the ray
     * moved into the torus's frame by subtracting its centre, the quartic in {@code t} expanded
     * from the ray's origin, solved in closed form by {@link #solveQuartic}, the smallest root
     * beyond {@code tMin} kept; the hit point {@code o + t d} and the normal from the quartic's
     * gradient there.
     */
    static final class TextbookTorus implements Shape {
        final Vec3 c;
        final double a, b, tMin;

        TextbookTorus(Vec3 c, double major, double minor, double tMin) {
            this.c = c;
            this.a = major;
            this.b = minor;
            this.tMin = tMin;
        }

        @Override
        public double intersect(Ray ray, double tMax, int primitive) {
            double x1 = ray.ox - c.x(), y1 = ray.oy - c.y(), z1 = ray.oz - c.z();
            double d1 = ray.dx, d2 = ray.dy, d3 = ray.dz;
            double sumD = d1 * d1 + d2 * d2 + d3 * d3;
            double e = x1 * x1 + y1 * y1 + z1 * z1 - a * a - b * b;
            double f = x1 * d1 + y1 * d2 + z1 * d3;
            double fourA2 = 4 * a * a;
            double[] coeffs = {
                e * e - fourA2 * (b * b - y1 * y1),
                4 * f * e + 2 * fourA2 * y1 * d2,
                2 * sumD * e + 4 * f * f + fourA2 * d2 * d2,
                4 * sumD * f,
                sumD * sumD,
            };
            double[] roots = new double[4];
            int n = solveQuartic(coeffs, roots);
            double best = Double.POSITIVE_INFINITY;
            for (int i = 0; i < n; i++) {
                if (roots[i] > tMin && roots[i] < best) {
                    best = roots[i];
                }
            }
            return best < tMax ? best : Double.POSITIVE_INFINITY;
        }

        @Override
        public SurfacePoint surfaceAt(Ray ray, double t, int primitive) {
            Vec3 p = at(ray, t);
            double x = p.x() - c.x(), y = p.y() - c.y(), z = p.z() - c.z();
            double params = a * a + b * b, sum = x * x + y * y + z * z;
            Vec3 n = new Vec3(4 * x * (sum - params), 4 * y * (sum - params + 2 * a * a), 4 * z * (sum - params))
                    .normalized();
            return new SurfacePoint(p, n, 0);
        }

        @Override
        public Aabb bounds(int primitive) {
            double e = a + b;
            return new Aabb(c.minus(new Vec3(e, b, e)), c.plus(new Vec3(e, b, e)));
        }
    }

    /** Schwarze's closed-form solvers, "Cubic and quartic roots", Graphics Gems I (1990), with its EQN_EPS. */
    static final double EQN_EPS = 1e-9;

    private static boolean isZero(double x) {
        return x > -EQN_EPS && x < EQN_EPS;
    }

    /** Real roots of {@code c[2] x^2 + c[1] x + c[0]}. */
    static int solveQuadric(double[] c, double[] s, int at) {
        double p = c[1] / (2 * c[2]), q = c[0] / c[2];
        double d = p * p - q;
        if (isZero(d)) {
            s[at] = -p;
            return 1;
        }
        if (d < 0) {
            return 0;
        }
        double sq = Math.sqrt(d);
        s[at] = sq - p;
        s[at + 1] = -sq - p;
        return 2;
    }

    /** Real roots of {@code c[3] x^3 + ... + c[0]}. */
    static int solveCubic(double[] c, double[] s, int at) {
        double a = c[2] / c[3], b = c[1] / c[3], cc = c[0] / c[3];
        double sqA = a * a;
        double p = 1.0 / 3 * (-1.0 / 3 * sqA + b);
        double q = 1.0 / 2 * (2.0 / 27 * a * sqA - 1.0 / 3 * a * b + cc);
        double cbP = p * p * p;
        double d = q * q + cbP;
        int num;
        if (isZero(d)) {
            if (isZero(q)) {
                s[at] = 0;
                num = 1;
            } else {
                double u = Math.cbrt(-q);
                s[at] = 2 * u;
                s[at + 1] = -u;
                num = 2;
            }
        } else if (d < 0) {
            double phi = 1.0 / 3 * Math.acos(-q / Math.sqrt(-cbP));
            double t = 2 * Math.sqrt(-p);
            s[at] = t * Math.cos(phi);
            s[at + 1] = -t * Math.cos(phi + Math.PI / 3);
            s[at + 2] = -t * Math.cos(phi - Math.PI / 3);
            num = 3;
        } else {
            double sqD = Math.sqrt(d);
            s[at] = Math.cbrt(sqD - q) - Math.cbrt(sqD + q);
            num = 1;
        }
        double sub = 1.0 / 3 * a;
        for (int i = 0; i < num; i++) {
            s[at + i] -= sub;
        }
        return num;
    }

    /** Real roots of {@code c[4] x^4 + ... + c[0]} (Ferrari's method through the resolvent cubic). */
    static int solveQuartic(double[] c, double[] s) {
        double a = c[3] / c[4], b = c[2] / c[4], cc = c[1] / c[4], d = c[0] / c[4];
        double sqA = a * a;
        double p = -3.0 / 8 * sqA + b;
        double q = 1.0 / 8 * sqA * a - 1.0 / 2 * a * b + cc;
        double r = -3.0 / 256 * sqA * sqA + 1.0 / 16 * sqA * b - 1.0 / 4 * a * cc + d;
        int num;
        double[] coeffs = new double[4];
        if (isZero(r)) {
            coeffs[0] = q;
            coeffs[1] = p;
            coeffs[2] = 0;
            coeffs[3] = 1;
            num = solveCubic(coeffs, s, 0);
            s[num++] = 0;
        } else {
            coeffs[0] = 1.0 / 2 * r * p - 1.0 / 8 * q * q;
            coeffs[1] = -r;
            coeffs[2] = -1.0 / 2 * p;
            coeffs[3] = 1;
            double[] z3 = new double[3];
            solveCubic(coeffs, z3, 0);
            double z = z3[0];
            double u = z * z - r, v = 2 * z - p;
            if (isZero(u)) {
                u = 0;
            } else if (u > 0) {
                u = Math.sqrt(u);
            } else {
                return 0;
            }
            if (isZero(v)) {
                v = 0;
            } else if (v > 0) {
                v = Math.sqrt(v);
            } else {
                return 0;
            }
            double[] q2 = {z - u, q < 0 ? -v : v, 1};
            num = solveQuadric(q2, s, 0);
            q2 = new double[] {z + u, q < 0 ? v : -v, 1};
            num += solveQuadric(q2, s, num);
        }
        double sub = 1.0 / 4 * a;
        for (int i = 0; i < num; i++) {
            s[i] -= sub;
        }
        return num;
    }

    static final class TextbookSphere implements Shape {
        final Vec3 c;
        final double r, tMin;

        TextbookSphere(Vec3 c, double r, double tMin) {
            this.c = c;
            this.r = r;
            this.tMin = tMin;
        }

        @Override
        public double intersect(Ray ray, double tMax, int primitive) {
            return sphere(ray, tMax, c.x(), c.y(), c.z(), r, tMin);
        }

        @Override
        public SurfacePoint surfaceAt(Ray ray, double t, int primitive) {
            Vec3 p = at(ray, t);
            return new SurfacePoint(p, p.minus(c).times(1 / r), 0);
        }

        @Override
        public Aabb bounds(int primitive) {
            return new Aabb(c.minus(new Vec3(r, r, r)), c.plus(new Vec3(r, r, r)));
        }
    }

    static final class TextbookPlane implements Shape {
        final Vec3 point, n;
        final double tMin;

        TextbookPlane(Vec3 point, Vec3 n, double tMin) {
            this.point = point;
            this.n = n;
            this.tMin = tMin;
        }

        @Override
        public double intersect(Ray ray, double tMax, int primitive) {
            return plane(ray, tMax, point, n, tMin);
        }

        @Override
        public SurfacePoint surfaceAt(Ray ray, double t, int primitive) {
            return new SurfacePoint(at(ray, t), n, 0);
        }

        @Override
        public Aabb bounds(int primitive) {
            return Aabb.UNBOUNDED;
        }
    }

    static final class TextbookTriangle implements Shape {
        final Vec3 v0, v1, v2, n;
        final double tMin;

        TextbookTriangle(Vec3 v0, Vec3 v1, Vec3 v2, double tMin) {
            this.v0 = v0;
            this.v1 = v1;
            this.v2 = v2;
            this.n = v1.minus(v0).cross(v2.minus(v0)).normalized();
            this.tMin = tMin;
        }

        @Override
        public double intersect(Ray ray, double tMax, int primitive) {
            return triangle(ray, tMax, v0, v1, v2, tMin);
        }

        @Override
        public SurfacePoint surfaceAt(Ray ray, double t, int primitive) {
            return new SurfacePoint(at(ray, t), n, 0);
        }

        @Override
        public Aabb bounds(int primitive) {
            return Aabb.of(v0, v1, v2);
        }
    }
}
