/**
 * Vectors and colours: small immutable values with the arithmetic the renderer needs.
 * Depends on nothing but the JDK.
 */
package raytracer.math;
