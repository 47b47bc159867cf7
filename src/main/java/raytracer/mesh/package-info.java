/**
 * Reading triangle meshes from files: the Wavefront OBJ reader (plain or gzipped) and its
 * positioned errors. Builds {@link raytracer.geometry.TriangleMesh}; depends on geometry and math.
 */
package raytracer.mesh;
