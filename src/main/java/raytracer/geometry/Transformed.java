package raytracer.geometry;

import raytracer.math.Transform;
import raytracer.math.Vec3;

/**
 * A shape seen through an affine transform: the shape is described in its own frame, and this
 * wrapper maps each ray into that frame, lets the shape intersect it there, and maps the hit back
 * out (pbrt's transformed primitive). It is how a shape is scaled non-uniformly (a sphere becomes
 * an ellipsoid), rotated when it cannot be moved exactly, and how an instance places a shared
 * group: any shape, solid or composite, can be wrapped. Immutable; safe to share between threads.
 *
 * <h2>The ray in the shape's frame</h2>
 * The origin maps by {@code M^-1 (o - t)} (the translation removed first, so that a shape far
 * from the origin keeps its digits) and the direction by {@code M^-1 d}, then normalised to unit
 * length {@code L = |M^-1 d|}; a parameter {@code t'} in the frame is {@code t' / L} in the world.
 * The inverse is composed from the factors' own inverses ({@link Transform#inverseX}), so each
 * entry is accurate to a few ulps of its size whatever the scales on the axes.
 *
 * <h2>The hit out of the frame, and its rounding-error bound</h2>
 * The point is the shape's recomputed point mapped by {@code M p + t}; the normal by the inverse
 * transpose, normalised (so it stays perpendicular to the mapped surface, and outward for a
 * solid). The magnitude that secondary rays offset by ({@link RayOffset}) must cover the error of
 * the mapped point and the rounding of mapping a secondary ray's origin back into the frame.
 * Measured along the surface's normal in the frame, every such error is a world-space error
 * multiplied by {@code |M^-T n|}, and so is the offset itself: the ratio does not depend on how
 * unequal the scales are. The world-space errors are a few ulps of the terms the map adds up,
 * {@code max_i (sum_j |M_ij| |p_j| + |t_i|)} ({@link Transform#pointMagnitude}), plus the shape's
 * own error, a few ulps of its magnitude stretched by at most {@code ||M||}. The magnitude
 * reported is twice the larger of the two, so that after the three roundings of the round trip
 * the offset origin still lies on the side it leaves by, in the frame, as the shape's own tests
 * require. {@code TransformedShapeTest} checks this for scales from 1e-3 to 1e3 on different
 * axes and translations of 1e6.
 */
public final class Transformed implements Composite {

    private final Shape shape;
    private final Composite composite;
    private final Transform transform;
    private final Aabb bounds;
    private final double norm;

    /**
     * @param shape     the shape in its own frame; a single primitive, or a composite
     * @param transform the map from the shape's frame to the world
     */
    public Transformed(Shape shape, Transform transform) {
        if (shape.primitiveCount() != 1) {
            throw new IllegalArgumentException("a transformed shape must be a single primitive or a composite, not "
                    + shape);
        }
        this.shape = shape;
        this.composite = shape instanceof Composite c ? c : null;
        this.transform = transform;
        this.norm = transform.norm();
        this.bounds = mappedBounds(shape.bounds(0), transform);
    }

    /** {@code shape} moved by {@code transform}: the shape itself for the identity, else a wrapper. */
    public static Shape of(Shape shape, Transform transform) {
        return transform.isIdentity() ? shape : new Transformed(shape, transform);
    }

    public Shape shape() {
        return shape;
    }

    public Transform transform() {
        return transform;
    }

    /** The box around the eight mapped corners, widened by a relative 2^-40 for their rounding. */
    static Aabb mappedBounds(Aabb b, Transform t) {
        if (!b.isBounded()) {
            return Aabb.UNBOUNDED;
        }
        Vec3[] corners = new Vec3[8];
        for (int i = 0; i < 8; i++) {
            double x = (i & 1) == 0 ? b.min().x() : b.max().x();
            double y = (i & 2) == 0 ? b.min().y() : b.max().y();
            double z = (i & 4) == 0 ? b.min().z() : b.max().z();
            corners[i] = new Vec3(t.px(x, y, z), t.py(x, y, z), t.pz(x, y, z));
        }
        Aabb a = Aabb.of(corners);
        double pad = 0x1p-40 * Math.max(a.magnitude(), t.pointMagnitude(b.magnitude(), b.magnitude(), b.magnitude()));
        Vec3 p = new Vec3(pad, pad, pad);
        return new Aabb(a.min().minus(p), a.max().plus(p));
    }

    /** {@code L = |M^-1 d|}: a parameter {@code t'} of the frame is {@code t' / L} in the world. */
    private static double length(double dx, double dy, double dz) {
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    /** The ray in the shape's frame, with the unit direction {@code (dx, dy, dz) / len} ({@code M^-1 d / L}). */
    private Ray local(Ray ray, double dx, double dy, double dz, double len) {
        Transform t = transform;
        return new Ray(t.inverseX(ray.ox, ray.oy, ray.oz), t.inverseY(ray.ox, ray.oy, ray.oz),
                t.inverseZ(ray.ox, ray.oy, ray.oz), dx / len, dy / len, dz / len);
    }

    /** The world parameter of a parameter of the frame, or +inf when it is not in {@code (0, tMax)}. */
    private static double world(double tl, double len, double tMax) {
        if (tl == Double.POSITIVE_INFINITY) {
            return tl;
        }
        double t = tl / len;
        return t > 0 && t < tMax ? t : Double.POSITIVE_INFINITY;
    }

    @Override
    public int leafCount() {
        return composite == null ? 1 : composite.leafCount();
    }

    @Override
    public double intersect(Ray ray, double tMax, int primitive) {
        Transform m = transform;
        double dx = m.inverseDx(ray.dx, ray.dy, ray.dz), dy = m.inverseDy(ray.dx, ray.dy, ray.dz),
                dz = m.inverseDz(ray.dx, ray.dy, ray.dz);
        double len = length(dx, dy, dz);
        Ray r = local(ray, dx, dy, dz, len);
        double lMax = tMax * len;
        double tl = composite == null ? shape.intersect(r, lMax, 0) : composite.intersect(r, lMax, 0);
        return world(tl, len, tMax);
    }

    @Override
    public double intersect(Ray ray, double tMax, LeafHit where) {
        Transform m = transform;
        double dx = m.inverseDx(ray.dx, ray.dy, ray.dz), dy = m.inverseDy(ray.dx, ray.dy, ray.dz),
                dz = m.inverseDz(ray.dx, ray.dy, ray.dz);
        double len = length(dx, dy, dz);
        Ray r = local(ray, dx, dy, dz, len);
        double lMax = tMax * len;
        if (composite == null) {
            where.set(0, 0);
            return world(shape.intersect(r, lMax, 0), len, tMax);
        }
        return world(composite.intersect(r, lMax, where), len, tMax);
    }

    @Override
    public boolean occluded(Ray ray, double tMax) {
        Transform m = transform;
        double dx = m.inverseDx(ray.dx, ray.dy, ray.dz), dy = m.inverseDy(ray.dx, ray.dy, ray.dz),
                dz = m.inverseDz(ray.dx, ray.dy, ray.dz);
        double len = length(dx, dy, dz);
        Ray r = local(ray, dx, dy, dz, len);
        double lMax = tMax * len;
        if (composite != null) {
            return composite.occluded(r, lMax);
        }
        return shape.intersect(r, lMax, 0) < lMax;
    }

    @Override
    public SurfacePoint surfaceAt(Ray ray, double t, int primitive) {
        return composite == null ? surfaceAt(ray, t, 0, primitive) : Composite.super.surfaceAt(ray, t, primitive);
    }

    @Override
    public SurfacePoint surfaceAt(Ray ray, double t, int leaf, int primitive) {
        Transform m = transform;
        double dx = m.inverseDx(ray.dx, ray.dy, ray.dz), dy = m.inverseDy(ray.dx, ray.dy, ray.dz),
                dz = m.inverseDz(ray.dx, ray.dy, ray.dz);
        double len = length(dx, dy, dz);
        Ray r = local(ray, dx, dy, dz, len);
        SurfacePoint s = composite == null ? shape.surfaceAt(r, t * len, primitive)
                : composite.surfaceAt(r, t * len, leaf, primitive);
        return out(s);
    }

    /** A surface point of the frame mapped to the world (see the class comment). */
    private SurfacePoint out(SurfacePoint s) {
        Transform t = transform;
        Vec3 p = s.point();
        Vec3 q = new Vec3(t.px(p.x(), p.y(), p.z()), t.py(p.x(), p.y(), p.z()), t.pz(p.x(), p.y(), p.z()));
        Vec3 n = t.normalOut(s.normal().x(), s.normal().y(), s.normal().z()).normalized();
        double magnitude = 2 * Math.max(t.pointMagnitude(p.x(), p.y(), p.z()), norm * s.magnitude());
        if (!s.isSmooth()) {
            return new SurfacePoint(q, n, magnitude);
        }
        Vec3 sn = s.shadingNormal();
        return new SurfacePoint(q, n, magnitude, t.normalOut(sn.x(), sn.y(), sn.z()).normalized());
    }

    @Override
    public Aabb bounds(int primitive) {
        return bounds;
    }

    @Override
    public boolean isSolid() {
        return shape.isSolid();
    }

    @Override
    public boolean crossings(Ray ray, Crossings out) {
        Transform m = transform;
        double dx = m.inverseDx(ray.dx, ray.dy, ray.dz), dy = m.inverseDy(ray.dx, ray.dy, ray.dz),
                dz = m.inverseDz(ray.dx, ray.dy, ray.dz);
        double len = length(dx, dy, dz);
        Ray r = local(ray, dx, dy, dz, len);
        int from = out.size();
        boolean inside = shape.crossings(r, out);
        out.divide(from, len);
        return inside;
    }

    @Override
    public String toString() {
        return "Transformed[" + shape + ", " + transform + "]";
    }
}
