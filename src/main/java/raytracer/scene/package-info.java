/**
 * The scene model: an immutable description of everything a render needs (image size, camera,
 * render settings, lights, objects). Built by the scene language or directly in code; depends
 * on geometry, shading and math.
 */
package raytracer.scene;
