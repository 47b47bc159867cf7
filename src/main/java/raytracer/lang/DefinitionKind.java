package raytracer.lang;

import raytracer.scene.SceneObject;

/**
 * A statement that defines a group of objects by name and renders nothing
 * ({@code define pawn { ... }}); instances place it ({@code object pawn { ... }}, an
 * {@link ObjectKind} that finds it through {@link ObjectKind.Context#definitions()}). Its block
 * holds the group's objects as nested statements. {@link #build} returns the group as one object
 * in the group's own frame; the builder keeps it under its name.
 */
public interface DefinitionKind extends StatementKind {

    /** The group, or null when an error has been reported. */
    SceneObject build(Fields f, ObjectKind.Context context);

    @Override
    default boolean takesName() {
        return true;
    }

    @Override
    default boolean acceptsChildren() {
        return true;
    }
}
