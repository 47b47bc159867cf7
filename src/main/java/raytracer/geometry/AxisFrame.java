package raytracer.geometry;

import raytracer.math.Vec3;

/**
 * The orthonormal frame of a shape with an axis (cylinder, cone, disc): an origin {@code b}, the
 * unit axis {@code a} and two unit vectors {@code u, v} across it (Duff et al., "Building an
 * orthonormal basis, revisited", JCGT 6(1), 2017). Points are taken into the frame as
 * {@code ((p - b).u, (p - b).v, (p - b).a)}: the difference first, so that a shape far from the
 * origin keeps its digits. Immutable.
 */
final class AxisFrame {

    final double bx, by, bz;
    final double ax, ay, az, ux, uy, uz, vx, vy, vz;
    /** The unit axis and its opposite, as vectors (the normals of end discs). */
    final Vec3 axis, minusAxis;

    /** @param axis any non-zero finite vector; it is normalised */
    AxisFrame(Vec3 origin, Vec3 axis) {
        Vec3 a = axis.normalized();
        bx = origin.x();
        by = origin.y();
        bz = origin.z();
        ax = a.x();
        ay = a.y();
        az = a.z();
        double sign = Math.copySign(1, az);
        double p = -1 / (sign + az), q = ax * ay * p;
        ux = 1 + sign * ax * ax * p;
        uy = sign * q;
        uz = -sign * ax;
        vx = q;
        vy = sign + ay * ay * p;
        vz = -ay;
        this.axis = new Vec3(ax, ay, az);
        this.minusAxis = this.axis.negate();
    }

    Vec3 axis() {
        return axis;
    }

    /**
     * The components of vector {@code (x, y, z)} along u, v and the axis. A point is taken into
     * the frame by these of its difference from {@code b} ({@code x - bx, y - by, z - bz}).
     */
    double u(double x, double y, double z) {
        return x * ux + y * uy + z * uz;
    }

    double v(double x, double y, double z) {
        return x * vx + y * vy + z * vz;
    }

    double a(double x, double y, double z) {
        return x * ax + y * ay + z * az;
    }

    /** The world point of frame coordinates {@code (s, t, h)}. */
    Vec3 pointOut(double s, double t, double h) {
        return new Vec3(bx + s * ux + t * vx + h * ax, by + s * uy + t * vy + h * ay, bz + s * uz + t * vz + h * az);
    }

    /** The world direction of frame components {@code (s, t, h)}. */
    Vec3 directionOut(double s, double t, double h) {
        return new Vec3(s * ux + t * vx + h * ax, s * uy + t * vy + h * ay, s * uz + t * vz + h * az);
    }
}
