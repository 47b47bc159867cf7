/**
 * Rays, shapes and their intersection: spheres, planes, triangles, and the {@link
 * raytracer.geometry.Intersector} interface behind which an acceleration structure can replace
 * the plain list of shapes. Depends only on {@code raytracer.math}.
 */
package raytracer.geometry;
