/**
 * Rendering: the reference shading model ({@link raytracer.render.Tracer}), primary rays,
 * the tiled parallel renderer, its framebuffer and the {@link raytracer.render.TileListener}
 * that receives finished tiles. Depends on the scene model and the layers below it; knows
 * nothing of files, windows or the scene language.
 */
package raytracer.render;
