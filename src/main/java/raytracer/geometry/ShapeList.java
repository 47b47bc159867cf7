package raytracer.geometry;

import java.util.List;

/**
 * The plain intersector: tests every primitive of every shape. Right for scenes of a handful of
 * shapes, where any structure would cost more than it saves. A {@link Composite} (a CSG solid, a
 * transformed shape, an instance) is tested as one primitive whose hit names its leaf. Immutable;
 * safe to share.
 */
public final class ShapeList implements Intersector {

    private final Shape[] shapes;
    private final Composite[] composites;

    public ShapeList(List<? extends Shape> shapes) {
        this.shapes = shapes.toArray(new Shape[0]);
        this.composites = new Composite[this.shapes.length];
        for (int s = 0; s < this.shapes.length; s++) {
            composites[s] = this.shapes[s] instanceof Composite c ? c : null;
        }
    }

    @Override
    public Hit closestHit(Ray ray, double tMax) {
        double best = tMax;
        int bestShape = -1, bestPrimitive = -1, bestLeaf = 0;
        LeafHit where = null;
        for (int s = 0; s < shapes.length; s++) {
            Composite c = composites[s];
            if (c != null) {
                if (where == null) {
                    where = new LeafHit();
                }
                double t = c.intersect(ray, best, where);
                if (t < best) {
                    best = t;
                    bestShape = s;
                    bestPrimitive = where.primitive;
                    bestLeaf = where.leaf;
                }
                continue;
            }
            Shape shape = shapes[s];
            int n = shape.primitiveCount();
            for (int p = 0; p < n; p++) {
                double t = shape.intersect(ray, best, p);
                if (t < best) {
                    best = t;
                    bestShape = s;
                    bestPrimitive = p;
                    bestLeaf = 0;
                }
            }
        }
        return bestShape < 0 ? null : new Hit(best, bestShape, bestPrimitive, bestLeaf);
    }

    @Override
    public boolean occluded(Ray ray, double tMax) {
        for (int s = 0; s < shapes.length; s++) {
            if (composites[s] != null) {
                if (composites[s].occluded(ray, tMax)) {
                    return true;
                }
                continue;
            }
            Shape shape = shapes[s];
            int n = shape.primitiveCount();
            for (int p = 0; p < n; p++) {
                if (shape.intersect(ray, tMax, p) < tMax) {
                    return true;
                }
            }
        }
        return false;
    }
}
