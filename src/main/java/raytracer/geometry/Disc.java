package raytracer.geometry;

import raytracer.math.Transform;
import raytracer.math.Vec3;

/**
 * A flat disc, or an annulus when it has a hole: the points of a plane within {@code radius} of a
 * centre and at least {@code hole} from it. Two-sided, not a solid. Immutable; safe to share
 * between threads.
 *
 * <p>The plane is met as {@link Plane} meets it: {@code t = (c - o).n / d.n}, with a ray parallel
 * to the disc (edge-on, {@code d.n = +-0}) never a hit, so no NaN or infinity can come out. The
 * distance from the centre is measured from {@code (o - c) + t d}, the offset computed before the
 * step, so that a disc far from the origin keeps its digits. The hit point is projected back onto
 * the plane.
 */
public final class Disc implements Shape {

    private final Vec3 center, normal;
    private final double radius, hole, radius2, hole2, magnitude;

    /** @param normal any non-zero direction (normalised); {@code 0 <= hole < radius} */
    public Disc(Vec3 center, Vec3 normal, double radius, double hole) {
        if (!center.isFinite() || !GeometryRange.contains(center)) {
            throw new IllegalArgumentException("disc centre must be finite and not exceed " + GeometryRange.MAX);
        }
        if (!normal.isFinite() || normal.isZero()) {
            throw new IllegalArgumentException("disc normal must be a non-zero finite vector: " + normal);
        }
        if (!(radius > 0) || !GeometryRange.contains(radius)) {
            throw new IllegalArgumentException("disc radius must be positive and not exceed " + GeometryRange.MAX
                    + ": " + radius);
        }
        if (!(hole >= 0 && hole < radius)) {
            throw new IllegalArgumentException("disc hole must lie in [0, radius): " + hole);
        }
        this.center = center;
        this.normal = normal.normalized();
        this.radius = radius;
        this.hole = hole;
        this.radius2 = radius * radius;
        this.hole2 = hole * hole;
        this.magnitude = center.maxAbs() + radius;
    }

    /** The disc moved by {@code t}: exactly when {@code t} is a similarity, through a {@link Transformed} otherwise. */
    public static Shape of(Vec3 center, Vec3 normal, double radius, double hole, Transform t) {
        double k = t.uniformScale();
        if (Double.isNaN(k)) {
            return new Transformed(new Disc(center, normal, radius, hole), t);
        }
        return new Disc(t.point(center), t.normal(normal), radius * k, hole * k);
    }

    public Vec3 center() {
        return center;
    }

    public Vec3 normal() {
        return normal;
    }

    public double radius() {
        return radius;
    }

    public double hole() {
        return hole;
    }

    @Override
    public double intersect(Ray ray, double tMax, int primitive) {
        double nx = normal.x(), ny = normal.y(), nz = normal.z();
        double denom = nx * ray.dx + ny * ray.dy + nz * ray.dz;
        if (denom == 0) {
            return Double.POSITIVE_INFINITY;
        }
        double fx = ray.ox - center.x(), fy = ray.oy - center.y(), fz = ray.oz - center.z();
        double t = -(fx * nx + fy * ny + fz * nz) / denom;
        if (!(t > 0 && t < tMax)) {
            return Double.POSITIVE_INFINITY;
        }
        double px = fx + t * ray.dx, py = fy + t * ray.dy, pz = fz + t * ray.dz;
        double d2 = px * px + py * py + pz * pz;
        return d2 <= radius2 && d2 >= hole2 ? t : Double.POSITIVE_INFINITY;
    }

    @Override
    public SurfacePoint surfaceAt(Ray ray, double t, int primitive) {
        double px = ray.ox - center.x() + t * ray.dx, py = ray.oy - center.y() + t * ray.dy,
                pz = ray.oz - center.z() + t * ray.dz;
        double h = px * normal.x() + py * normal.y() + pz * normal.z();
        Vec3 p = new Vec3(center.x() + (px - h * normal.x()), center.y() + (py - h * normal.y()),
                center.z() + (pz - h * normal.z()));
        return new SurfacePoint(p, normal, magnitude);
    }

    @Override
    public Aabb bounds(int primitive) {
        Vec3 e = new Vec3(radius * Math.sqrt(Math.max(0, 1 - normal.x() * normal.x())),
                radius * Math.sqrt(Math.max(0, 1 - normal.y() * normal.y())),
                radius * Math.sqrt(Math.max(0, 1 - normal.z() * normal.z())));
        double pad = 0x1p-40 * magnitude;
        Vec3 p = new Vec3(pad, pad, pad);
        return new Aabb(center.minus(e).minus(p), center.plus(e).plus(p));
    }

    @Override
    public String toString() {
        return "Disc[center=" + center + ", normal=" + normal + ", radius=" + radius
                + (hole > 0 ? ", hole=" + hole : "") + "]";
    }
}
