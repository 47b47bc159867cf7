package raytracer.cli;

import java.util.List;
import raytracer.accel.Bvh;
import raytracer.geometry.Plane;
import raytracer.geometry.Ray;
import raytracer.geometry.Sphere;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.mesh.ProceduralMesh;
import raytracer.render.PreparedScene;
import raytracer.render.PrimaryRays;
import raytracer.render.Tracer;
import raytracer.scene.Camera;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.DirectionalLight;
import raytracer.shading.Material;
import raytracer.shading.WhittedMaterial;

/**
 * Runs the hot code of a render (BVH build and traversal, the triangle, sphere and plane tests,
 * the shading loop) on a small made-up scene in a background thread while the main thread reads
 * the scene file, so that the JIT compiler has compiled it by the time the real render starts.
 * It computes nothing that is used; it only moves compilation work onto the core that reading a
 * file leaves idle. Stops at the first of: its fixed amount of work done, or {@link #stop()}.
 * Thread-safe.
 */
final class Warmup implements Runnable {

    /** {@code -Draytracer.warmup=false} turns it off, to measure what it saves (docs/performance.md). */
    static final boolean ENABLED = !"false".equals(System.getProperty("raytracer.warmup"));

    private volatile boolean stopped;
    private final Thread thread;

    private Warmup() {
        thread = new Thread(this, "jit-warmup");
        thread.setDaemon(true);
        thread.setPriority(Thread.MIN_PRIORITY);
    }

    static Warmup start() {
        Warmup w = new Warmup();
        if (!ENABLED) {
            w.stopped = true;
        }
        w.thread.start();
        return w;
    }

    /** Asks the warm-up to end and returns at once. */
    void stop() {
        stopped = true;
    }

    @Override
    public void run() {
        Material m = new WhittedMaterial(new Rgb(0.8, 0.7, 0.6), 0.8, 0.2, 20);
        List<SceneObject> objects = List.of(
                new SceneObject("plane", new Plane(new Vec3(0, -1, 0), Vec3.Y), m),
                new SceneObject("mesh", ProceduralMesh.bumpySphere(96, 48, new Vec3(0, 0, 0), 1), m),
                new SceneObject("sphere", new Sphere(new Vec3(1.5, -0.5, 0.5), 0.5), m));
        Camera camera = Camera.reference(4, 60);
        Scene scene = new Scene(RenderSettings.DEFAULT.withSize(64, 64).withDepth(1), camera, Rgb.gray(0.1), Rgb.BLACK,
                List.of(new DirectionalLight(new Vec3(-1, 2, 1.5), Rgb.WHITE)), objects);
        double[] out = new double[3];
        for (int round = 0; round < 6 && !stopped; round++) {
            PreparedScene prepared = new PreparedScene(scene, Bvh.build(objects.stream().map(SceneObject::shape).toList()));
            Tracer tracer = new Tracer(prepared);
            PrimaryRays rays = new PrimaryRays(camera, 64, 64);
            for (int j = 0; j < 64 && !stopped; j++) {
                for (int i = 0; i < 64; i++) {
                    Ray r = rays.through(i + 0.5, j + 0.5);
                    tracer.trace(r, out);
                }
            }
        }
    }
}
