package raytracer.scene;

import raytracer.math.Vec3;

/**
 * A pinhole camera. Immutable; safe to share between threads.
 *
 * <p>The reference camera of the model sits at {@code (0, 0, d)} looking at the origin with +y
 * up; its screen is the plane {@code z = 0}, of width {@code l = 2 d tan(fov / 2)}. A general
 * camera is the same construction moved: the screen is the plane through {@code lookAt}
 * perpendicular to the view direction, at distance {@code d = |lookAt - position|}, with its
 * horizontal axis {@code right = forward x up} and its vertical axis {@code right x forward}.
 *
 * @param position   the eye
 * @param lookAt     the centre of the screen
 * @param up         a direction that appears upward in the image; not parallel to the view
 * @param fovDegrees horizontal field of view in degrees, in (0, 180)
 */
public record Camera(Vec3 position, Vec3 lookAt, Vec3 up, double fovDegrees) {

    public Camera {
        if (!position.isFinite() || !lookAt.isFinite() || !up.isFinite()) {
            throw new IllegalArgumentException("camera vectors must be finite");
        }
        if (!(fovDegrees > 0 && fovDegrees < 180)) {
            throw new IllegalArgumentException("fov must lie strictly between 0 and 180 degrees: " + fovDegrees);
        }
        Vec3 view = lookAt.minus(position);
        if (!(view.length() > 0)) {
            throw new IllegalArgumentException("camera position and look_at coincide");
        }
        if (up.isZero() || !(view.normalized().cross(up.normalized()).length() > 1e-9)) {
            throw new IllegalArgumentException("camera up must not be zero or parallel to the view direction");
        }
    }

    /** The reference camera: on +z at {@code distance}, looking at the origin, +y up. */
    public static Camera reference(double distance, double fovDegrees) {
        if (!(distance > 0) || !Double.isFinite(distance)) {
            throw new IllegalArgumentException("camera distance must be a positive finite number: " + distance);
        }
        return new Camera(new Vec3(0, 0, distance), Vec3.ZERO, Vec3.Y, fovDegrees);
    }

    /** Distance {@code d} from the eye to the screen. */
    public double distance() {
        return lookAt.minus(position).length();
    }

    /** Unit view direction. */
    public Vec3 forward() {
        return lookAt.minus(position).normalized();
    }

    /** Unit horizontal axis of the screen (+x of the image). */
    public Vec3 right() {
        Vec3 f = forward();
        // For the reference camera this is exactly (1, 0, 0).
        return f.cross(up).normalized();
    }

    /** Unit vertical axis of the screen (+y of the image). */
    public Vec3 trueUp() {
        return right().cross(forward()).normalized();
    }

    /** Screen width {@code l = 2 d tan(fov / 2)}. */
    public double screenWidth() {
        return 2 * distance() * Math.tan(Math.toRadians(fovDegrees) / 2);
    }
}
