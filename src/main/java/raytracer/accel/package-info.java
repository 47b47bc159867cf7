/**
 * Acceleration structures: the bounding volume hierarchy that replaces the plain list of shapes
 * behind {@link raytracer.geometry.Intersector} for scenes of more than a handful of primitives.
 * Depends on geometry and math.
 */
package raytracer.accel;
