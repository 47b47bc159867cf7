/**
 * The scene language: the ANTLR grammar ({@code src/main/antlr4/raytracer/lang/SceneLanguage.g4}),
 * the builder that runs a parse tree (names, includes, loops, conditions, macros) and builds an
 * immutable {@link raytracer.scene.Scene}, and the positioned errors it reports, with the chain of
 * macro calls and includes that led to each. The only package that touches ANTLR; depends on
 * scene, shading, geometry, math, mesh and input.
 *
 * <p>The statements are a registry: each kind of statement is one {@link raytracer.lang.StatementKind}
 * class (in {@code raytracer.lang.statements}) listed in {@link raytracer.lang.StatementKinds}. The
 * grammar knows only the forms of statements and asks the registry which words are keywords;
 * {@code SceneBuilder} finds each statement's kind there, reads its block into
 * {@link raytracer.lang.Fields} (unknown, repeated, missing fields, types and ranges) and lets the
 * kind build its value; {@link raytracer.lang.LanguageWords} gives the registry's words to the
 * editor. {@link raytracer.lang.SceneParser} lexes and parses; syntax errors get readable messages
 * from {@code SyntaxErrorStrategy} and are recorded by {@code SyntaxErrorListener};
 * {@code Expressions} evaluates expressions into typed values with their spans; {@code Scope}
 * holds the names of a body. All errors go to one {@code ErrorLog} and come out, in file order,
 * in a {@link raytracer.lang.SceneException}; {@link raytracer.lang.ErrorReport} prints them,
 * bounded. Files (the scene file, the files it includes, meshes) are read through
 * {@link raytracer.input.InputFiles}, or from the data shipped with a scene
 * ({@link raytracer.lang.SceneFiles}). To add a statement: one class and one line of the registry
 * (see {@link raytracer.lang.StatementKind}).
 */
package raytracer.lang;
