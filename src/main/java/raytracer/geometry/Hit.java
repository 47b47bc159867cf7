package raytracer.geometry;

/**
 * The nearest intersection found along a ray: its parameter, the index of the shape in the
 * scene's list, and the primitive of that shape (a triangle of a mesh; 0 for single shapes).
 * Immutable.
 */
public record Hit(double t, int shape, int primitive) {
}
