package raytracer.lang.statements;

import raytracer.geometry.Csg;

/** {@code union { objects }}: every point inside any of them; see {@link Combination}. */
public final class UnionStatement extends Combination {

    @Override
    Csg.Operation operation() {
        return Csg.Operation.UNION;
    }
}
