/**
 * Image output: turns a framebuffer into 8-bit pixels and writes PNG or binary PPM files through
 * {@code javax.imageio}, atomically. Depends on {@code raytracer.render}.
 */
package raytracer.image;
