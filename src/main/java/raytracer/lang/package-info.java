/**
 * The scene language: the ANTLR grammar ({@code src/main/antlr4}), the builder that turns a parse
 * tree into an immutable {@link raytracer.scene.Scene}, and the positioned errors it reports.
 * The only package that touches ANTLR.
 */
package raytracer.lang;
