package raytracer.geometry;

import java.util.List;

/**
 * The plain intersector: tests every primitive of every shape. Right for scenes of a handful of
 * shapes, where any structure would cost more than it saves. Immutable; safe to share.
 */
public final class ShapeList implements Intersector {

    private final Shape[] shapes;

    public ShapeList(List<? extends Shape> shapes) {
        this.shapes = shapes.toArray(new Shape[0]);
    }

    @Override
    public Hit closestHit(Ray ray, double tMax) {
        double best = tMax;
        int bestShape = -1, bestPrimitive = -1;
        for (int s = 0; s < shapes.length; s++) {
            Shape shape = shapes[s];
            int n = shape.primitiveCount();
            for (int p = 0; p < n; p++) {
                double t = shape.intersect(ray, best, p);
                if (t < best) {
                    best = t;
                    bestShape = s;
                    bestPrimitive = p;
                }
            }
        }
        return bestShape < 0 ? null : new Hit(best, bestShape, bestPrimitive);
    }

    @Override
    public boolean occluded(Ray ray, double tMax) {
        for (Shape shape : shapes) {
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
