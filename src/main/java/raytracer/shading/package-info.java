/**
 * What surfaces and lights are made of, as the integrator asks them: the {@link raytracer.shading.Light}
 * interface (directional, point, spot and area lights: at a point, the direction toward the light,
 * its distance and the intensity arriving) and the {@link raytracer.shading.Material} interface
 * (its local terms, the secondary rays it spawns with their weights, what it lets through to a
 * shadow ray; {@link raytracer.shading.WhittedMaterial} is the model's material and its transparent
 * extension). Immutable values, apart from the two small buffers the integrator reuses per worker
 * ({@link raytracer.shading.LightSample}, {@link raytracer.shading.Scatter}). Depends on
 * {@code raytracer.math}.
 */
package raytracer.shading;
