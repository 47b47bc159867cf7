package raytracer.cli;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import raytracer.geometry.Plane;
import raytracer.geometry.Shape;
import raytracer.geometry.Sphere;
import raytracer.geometry.TriangleMesh;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.mesh.ObjException;
import raytracer.mesh.ObjReader;
import raytracer.mesh.ProceduralMesh;
import raytracer.scene.Camera;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.DirectionalLight;
import raytracer.shading.Material;
import raytracer.shading.WhittedMaterial;

/**
 * The fixed scenes of the {@code bench} command, built in code so that they do not change with
 * the scene language. Each one has one directional light with shadows; sizes are set by the
 * caller. Stateless.
 */
public final class BenchScenes {

    /** A scene and what it took to make. */
    public record Loaded(String name, Scene scene, long triangles, long loadNanos, String note) {
    }

    static final Material CLAY = new WhittedMaterial(new Rgb(0.85, 0.8, 0.7), 0.9, 0, 1);
    static final Material FLOOR = new WhittedMaterial(new Rgb(0.6, 0.65, 0.7), 0.8, 0, 1);

    private BenchScenes() {
    }

    public static List<String> names() {
        return List.of("spheres", "bunny", "bunny-1m");
    }

    /**
     * Builds scene {@code name} at {@code size x size} pixels, one sample per pixel; meshes come
     * from {@code models}; returns {@code null} when a model it needs is absent and no stand-in
     * exists.
     */
    public static Loaded load(String name, Path models, int size) throws ObjException {
        RenderSettings settings = RenderSettings.DEFAULT.withSize(size, size).withSamples(1);
        return switch (name) {
            case "spheres" -> spheres(settings);
            case "bunny" -> bunny("bunny", models.resolve("stanford-bunny.obj"), settings, false);
            case "bunny-1m" -> bunny("bunny-1m", models.resolve("stanford-bunny-subdiv2.obj.gz"), settings, true);
            default -> throw new IllegalArgumentException("unknown bench scene '" + name + "': one of " + names());
        };
    }

    /** 1,000 spheres, half of them mirrors, on a floor: reflections to depth 5. */
    static Loaded spheres(RenderSettings settings) {
        long t0 = System.nanoTime();
        SplittableRandom r = new SplittableRandom(42);
        Material mirror = new WhittedMaterial(new Rgb(0.9, 0.9, 0.9), 0.3, 0.7, 60);
        Material matte = new WhittedMaterial(new Rgb(0.8, 0.4, 0.2), 0.9, 0.1, 20);
        List<SceneObject> objects = new ArrayList<>();
        objects.add(new SceneObject("plane", new Plane(new Vec3(0, -1, 0), Vec3.Y), FLOOR));
        for (int i = 0; i < 1000; i++) {
            double radius = r.nextDouble(0.05, 0.25);
            Vec3 c = new Vec3(r.nextDouble(-4, 4), -1 + radius + r.nextDouble(0, 2.5), r.nextDouble(-8, 0));
            objects.add(new SceneObject("sphere", new Sphere(c, radius), i % 2 == 0 ? mirror : matte));
        }
        Scene scene = new Scene(settings.withDepth(5), new Camera(new Vec3(0, 1, 4), new Vec3(0, 0, -3), Vec3.Y, 60),
                Rgb.gray(0.1), Rgb.BLACK, List.of(light()), objects);
        return new Loaded("spheres", scene, 0, System.nanoTime() - t0, "1000 spheres + plane, depth 5");
    }

    private static DirectionalLight light() {
        return new DirectionalLight(new Vec3(-1, 2, 1.5), Rgb.gray(0.9));
    }

    /**
     * A mesh of the bunny's size and place on a floor, seen from the front: the Stanford bunny, or
     * its two-level subdivision, or (when that file is absent) a procedural stand-in.
     */
    static Loaded bunny(String name, Path file, RenderSettings settings, boolean procedural) throws ObjException {
        long t0 = System.nanoTime();
        TriangleMesh mesh;
        String note;
        if (Files.isReadable(file)) {
            mesh = ObjReader.read(file, false).mesh();
            note = file.getFileName().toString();
        } else if (procedural) {
            mesh = ProceduralMesh.bumpySphere(1000, 500, new Vec3(-0.017, 0.11, 0), 0.07);
            note = "procedural stand-in (" + file.getFileName() + " absent)";
        } else {
            return null;
        }
        long loaded = System.nanoTime() - t0;
        List<SceneObject> objects = new ArrayList<>();
        objects.add(new SceneObject("plane", new Plane(new Vec3(0, 0.0329, 0), Vec3.Y), FLOOR));
        objects.add(new SceneObject("mesh", mesh, CLAY));
        Camera camera = new Camera(new Vec3(-0.017, 0.13, 0.34), new Vec3(-0.017, 0.105, 0), Vec3.Y, 40);
        Scene scene = new Scene(settings.withDepth(0), camera, Rgb.gray(0.15), Rgb.BLACK, List.of(light()), objects);
        return new Loaded(name, scene, mesh.triangleCount(), loaded, note);
    }

    /** The shapes of a scene, in order. */
    static List<Shape> shapes(Scene scene) {
        return scene.objects().stream().map(SceneObject::shape).toList();
    }
}
