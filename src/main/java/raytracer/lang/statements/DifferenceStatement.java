package raytracer.lang.statements;

import raytracer.geometry.Csg;

/** {@code difference { solids }}: the first minus all the others; see {@link Combination}. */
public final class DifferenceStatement extends Combination {

    @Override
    Csg.Operation operation() {
        return Csg.Operation.DIFFERENCE;
    }
}
