package raytracer.lang;

import java.util.List;

/**
 * One kind of statement of the scene language: its words, the form it is written in, the fields
 * its block accepts, and how it is built. Every kind is one class (in
 * {@code raytracer.lang.statements}) plus one line in {@link StatementKinds}; the grammar, the
 * builder, the spelling suggestions and the editor's highlighting all read the registry, so that
 * nothing else names a statement. A kind is stateless and immutable.
 *
 * <p>A kind implements the interface of what it builds:
 * <ul>
 *   <li>{@link ObjectKind}: a shape with a material ({@code sphere}, {@code mesh}), returned to the
 *       caller, which adds it to the scene or, for a group, to the group;</li>
 *   <li>{@link LightKind}: a light ({@code light directional});</li>
 *   <li>{@link MaterialKind}: a material, defined by name ({@code material chrome { ... }}) or
 *       written inline in an object;</li>
 *   <li>{@link SettingKind}: a setting of the scene, at most once per scene ({@code image},
 *       {@code camera}, {@code ambient});</li>
 *   <li>{@link DefinitionKind}: a group of objects defined by name and rendering nothing
 *       ({@code define pawn { ... }}), placed by instances ({@code object pawn { ... }}).</li>
 * </ul>
 *
 * <p>How to write a kind: give its {@link #keyword()} and {@link #fields()}, override the
 * defaults that differ ({@link #subKind()}, {@link #takesValue()}, {@link #acceptsChildren()},
 * {@link #valueWords()}), and write its {@code build} method, which reads each field from the
 * {@link Fields} with the type, default and range it must have. Every reader reports what is
 * wrong at the offending text and returns null; build checks {@link Fields#ok()} before it makes
 * the value, and returns null (or sets nothing) when a field was bad. Rules that tie fields
 * together are reported with {@link Fields#errorAtKey}, {@link Fields#errorAtValue} or
 * {@link Fields#errorAtKeyword}. Then register the class in {@link StatementKinds} and describe the
 * statement in docs/scene-language.md.
 */
public interface StatementKind {

    /** The word that starts the statement: {@code "sphere"}. Several kinds may share one keyword if each has a {@link #subKind()}. */
    String keyword();

    /**
     * The word after the keyword that selects this kind among the kinds of its keyword
     * ({@code "directional"} in {@code light directional { ... }}), or null when the keyword has
     * one kind.
     */
    default String subKind() {
        return null;
    }

    /**
     * Whether the statement is written {@code keyword VALUE} ({@code ambient 0.1}) rather than with
     * a block. Its one value is read as the field named by the keyword:
     * {@code f.color("ambient", ...)}.
     */
    default boolean takesValue() {
        return false;
    }

    /** Whether a name follows the keyword: {@code material chrome { ... }}. */
    default boolean takesName() {
        return false;
    }

    /** The names of the fields its block accepts, in the order that messages list them; empty for a value statement. */
    List<String> fields();

    /**
     * The fields of its block that take no value, flags ({@code cylinder { ... open }}): present
     * or absent, read with {@link Fields#flag(String)}. Each is also one of {@link #fields()} (the
     * registry checks it), so that it counts for the spelling suggestions and the highlighting. A
     * value after a flag is a syntax error at the value ("expected a field name or '}'").
     */
    default List<String> flags() {
        return List.of();
    }

    /**
     * Whether its block may hold nested statements: the objects of a group. A nested statement in
     * a kind that takes none is an error at the nested keyword.
     */
    default boolean acceptsChildren() {
        return false;
    }

    /** Words that are values of its fields ({@code "smooth"}, {@code "auto"}), which the editor highlights. */
    default List<String> valueWords() {
        return List.of();
    }

    /** The statement in messages: {@code "sphere"}, {@code "light directional"}. */
    default String displayName() {
        return subKind() == null ? keyword() : keyword() + " " + subKind();
    }
}
