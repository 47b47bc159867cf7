package raytracer.geometry;

import raytracer.math.Vec3;

/**
 * A half-line {@code origin + t direction}, {@code t > 0}, with a unit direction.
 * Immutable; safe to share between threads.
 *
 * <p>What every intersection test needs per ray is computed once here: the reciprocal of the
 * direction (for box tests) and the shear that the watertight triangle test of Woop, Benthin
 * and Wald (JCGT 2(1), 2013) applies to move the ray onto the +z axis.
 */
public final class Ray {

    public final double ox, oy, oz;
    public final double dx, dy, dz;
    /** Reciprocal direction components; infinite (with the sign of the zero) where a component is zero. */
    public final double invDx, invDy, invDz;
    /** Axis of the largest direction component, and the two others in an order keeping winding. */
    public final int kx, ky, kz;
    /** Shear constants of the watertight triangle test. */
    public final double sx, sy, sz;

    public Ray(Vec3 origin, Vec3 direction) {
        this(origin.x(), origin.y(), origin.z(), direction.x(), direction.y(), direction.z());
    }

    public Ray(double ox, double oy, double oz, double dx, double dy, double dz) {
        this.ox = ox;
        this.oy = oy;
        this.oz = oz;
        this.dx = dx;
        this.dy = dy;
        this.dz = dz;
        this.invDx = 1.0 / dx;
        this.invDy = 1.0 / dy;
        this.invDz = 1.0 / dz;
        double ax = Math.abs(dx), ay = Math.abs(dy), az = Math.abs(dz);
        int z = ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
        int x = z == 2 ? 0 : z + 1;
        int y = x == 2 ? 0 : x + 1;
        double dk = component(z);
        if (dk < 0) { // swap to keep the winding of triangles
            int t = x;
            x = y;
            y = t;
        }
        this.kz = z;
        this.kx = x;
        this.ky = y;
        this.sx = component(x) / dk;
        this.sy = component(y) / dk;
        this.sz = 1.0 / dk;
    }

    /**
     * A ray from {@code (ox, oy, oz)} in the direction of {@code direction}: the same as
     * {@code new Ray(ox, oy, oz, direction.dx, direction.dy, direction.dz)}, field for field, with
     * the values that depend on the direction alone copied instead of computed again (for the many
     * shadow rays towards one directional light).
     */
    public Ray(double ox, double oy, double oz, Ray direction) {
        this.ox = ox;
        this.oy = oy;
        this.oz = oz;
        this.dx = direction.dx;
        this.dy = direction.dy;
        this.dz = direction.dz;
        this.invDx = direction.invDx;
        this.invDy = direction.invDy;
        this.invDz = direction.invDz;
        this.kx = direction.kx;
        this.ky = direction.ky;
        this.kz = direction.kz;
        this.sx = direction.sx;
        this.sy = direction.sy;
        this.sz = direction.sz;
    }

    private double component(int axis) {
        return axis == 0 ? dx : axis == 1 ? dy : dz;
    }

    public Vec3 origin() {
        return new Vec3(ox, oy, oz);
    }

    public Vec3 direction() {
        return new Vec3(dx, dy, dz);
    }

    /** The point at parameter {@code t}. */
    public Vec3 at(double t) {
        return new Vec3(ox + t * dx, oy + t * dy, oz + t * dz);
    }

    @Override
    public String toString() {
        return "Ray[" + origin() + " + t " + direction() + "]";
    }
}
