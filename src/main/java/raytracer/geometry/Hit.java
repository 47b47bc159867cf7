package raytracer.geometry;

/**
 * The nearest intersection found along a ray: its parameter, the index of the shape in the
 * scene's list, and where on that shape it lies. Immutable.
 *
 * <p>For a single shape, {@code primitive} is the primitive of that shape (a triangle of a mesh;
 * 0 for single shapes) and {@code leaf} is 0. For a {@link Composite} (a CSG solid, a
 * transformed shape, an instance of a group), {@code leaf} names the simple shape within it that
 * was hit, in the composite's own numbering of its leaves, and {@code primitive} the primitive of
 * that leaf: what {@link Composite#surfaceAt(Ray, double, int, int)} needs, so that the surface
 * is found without intersecting again.
 *
 * @param t         the ray parameter of the hit, {@code > 0}
 * @param shape     the index of the shape in the intersector's list
 * @param primitive the primitive hit: of the shape, or of the leaf of a composite
 * @param leaf      the leaf of a composite that was hit; 0 for other shapes
 */
public record Hit(double t, int shape, int primitive, int leaf) {

    /** A hit on primitive {@code primitive} of a single shape. */
    public Hit(double t, int shape, int primitive) {
        this(t, shape, primitive, 0);
    }
}
