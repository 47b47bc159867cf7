/**
 * Reading triangle meshes from files: the Wavefront OBJ reader (plain or gzipped) and its
 * positioned errors. Builds {@link raytracer.geometry.TriangleMesh}; depends on geometry, math and input (which reads
 * the file: only a regular file, of bounded size).
 */
package raytracer.mesh;
