package raytracer.render;

import raytracer.geometry.Ray;
import raytracer.math.Vec3;
import raytracer.scene.Camera;

/**
 * The rays of the camera through image positions, with the model's conventions: pixel
 * {@code (i, j)} (column i, row j, row 0 at the top) has its centre at
 * {@code x = -l/2 + (i + 0.5) l/W}, {@code y = (H/2 - (j + 0.5)) l/W} on the screen, and its
 * ray starts at the eye and passes through that point. Immutable.
 */
public final class PrimaryRays {

    private final double ex, ey, ez;
    private final double rx, ry, rz, ux, uy, uz, fx, fy, fz;
    private final double halfWidth, pixel, height;

    public PrimaryRays(Camera camera, int width, int height) {
        Vec3 e = camera.position(), r = camera.right(), u = camera.trueUp(), f = camera.forward();
        double d = camera.distance();
        ex = e.x();
        ey = e.y();
        ez = e.z();
        rx = r.x();
        ry = r.y();
        rz = r.z();
        ux = u.x();
        uy = u.y();
        uz = u.z();
        fx = f.x() * d;
        fy = f.y() * d;
        fz = f.z() * d;
        double l = camera.screenWidth();
        this.halfWidth = l / 2;
        this.pixel = l / width;
        this.height = height;
    }

    /**
     * The ray through image position {@code (px, py)}, in pixel units from the top-left corner of
     * the image: the centre of pixel (i, j) is {@code (i + 0.5, j + 0.5)}.
     */
    public Ray through(double px, double py) {
        double x = -halfWidth + px * pixel;
        double y = (height / 2 - py) * pixel;
        double dx = x * rx + y * ux + fx, dy = x * ry + y * uy + fy, dz = x * rz + y * uz + fz;
        double len = Math.sqrt(dx * dx + dy * dy + dz * dz);
        return new Ray(ex, ey, ez, dx / len, dy / len, dz / len);
    }
}
