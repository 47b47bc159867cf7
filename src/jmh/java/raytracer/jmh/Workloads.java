package raytracer.jmh;

import java.nio.file.Files;
import java.nio.file.Path;
import raytracer.geometry.Ray;
import raytracer.geometry.TriangleMesh;
import raytracer.math.Vec3;
import raytracer.mesh.ObjReader;
import raytracer.mesh.ProceduralMesh;
import raytracer.render.PrimaryRays;
import raytracer.scene.Camera;

/** Meshes and ray sets shared by the benchmarks. */
final class Workloads {

    static final Path MODELS = Path.of(System.getProperty("models", "../shared/models"));

    private Workloads() {
    }

    /** The Stanford bunny when present, else a procedural mesh of about the same size and place. */
    static TriangleMesh bunny() throws Exception {
        Path file = MODELS.resolve("stanford-bunny.obj");
        if (Files.isReadable(file)) {
            return ObjReader.read(file, false).mesh();
        }
        return ProceduralMesh.bumpySphere(250, 140, new Vec3(-0.017, 0.11, 0), 0.07);
    }

    /** The 1.1-million-triangle subdivided bunny when present, else a procedural mesh of 10^6. */
    static TriangleMesh millionTriangles() throws Exception {
        Path file = MODELS.resolve("stanford-bunny-subdiv2.obj.gz");
        if (Files.isReadable(file)) {
            return ObjReader.read(file, false).mesh();
        }
        return ProceduralMesh.bumpySphere(1000, 500, new Vec3(-0.017, 0.11, 0), 0.07);
    }

    /** The primary rays of the bench command's bunny camera, on an {@code n x n} grid. */
    static Ray[] cameraRays(int n) {
        Camera camera = new Camera(new Vec3(-0.017, 0.13, 0.34), new Vec3(-0.017, 0.105, 0), Vec3.Y, 40);
        PrimaryRays rays = new PrimaryRays(camera, n, n);
        Ray[] out = new Ray[n * n];
        for (int j = 0; j < n; j++) {
            for (int i = 0; i < n; i++) {
                out[j * n + i] = rays.through(i + 0.5, j + 0.5);
            }
        }
        return out;
    }
}
