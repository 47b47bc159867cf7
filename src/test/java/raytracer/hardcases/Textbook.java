package raytracer.hardcases;

import raytracer.geometry.Aabb;
import raytracer.geometry.Plane;
import raytracer.geometry.Ray;
import raytracer.geometry.Shape;
import raytracer.geometry.Sphere;
import raytracer.geometry.SurfacePoint;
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
