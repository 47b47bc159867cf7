package raytracer.geometry;

import raytracer.math.Vec3;

/**
 * The magnitudes that shapes accept. The intersection tests multiply up to three coordinates
 * or lengths together (the edge functions of a triangle times a depth in its error bound,
 * {@code |f|^2} and {@code r^2} for a sphere); below {@link #MAX} every such product stays
 * finite, above it they overflow and hits would be lost without a word. Shapes refuse such
 * values, and the scene language reports them. Stateless.
 */
public final class GeometryRange {

    /** Largest accepted absolute value of a coordinate or a length: 1e100. */
    public static final double MAX = 1e100;

    private GeometryRange() {
    }

    /** Whether every component of {@code v} is finite and at most {@link #MAX} in magnitude. */
    public static boolean contains(Vec3 v) {
        return v.maxAbs() <= MAX;
    }

    /** Whether {@code x} is finite and at most {@link #MAX} in magnitude. */
    public static boolean contains(double x) {
        return Math.abs(x) <= MAX;
    }
}
