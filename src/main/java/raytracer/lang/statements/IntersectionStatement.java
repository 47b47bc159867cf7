package raytracer.lang.statements;

import raytracer.geometry.Csg;

/** {@code intersection { solids }}: the points inside all of them; see {@link Combination}. */
public final class IntersectionStatement extends Combination {

    @Override
    Csg.Operation operation() {
        return Csg.Operation.INTERSECTION;
    }
}
