/**
 * What surfaces and lights are made of: materials (colour and the coefficients of the reference
 * model) and directional lights. Depends on {@code raytracer.math}.
 */
package raytracer.shading;
