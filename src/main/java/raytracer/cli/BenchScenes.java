package raytracer.cli;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import raytracer.accel.Bvh;
import raytracer.geometry.Box;
import raytracer.geometry.Csg;
import raytracer.geometry.Plane;
import raytracer.geometry.Shape;
import raytracer.geometry.Sphere;
import raytracer.geometry.Transformed;
import raytracer.geometry.TriangleMesh;
import raytracer.math.Rgb;
import raytracer.math.Transform;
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
        return List.of("spheres", "bunny", "bunny-1m", "csg", "instances");
    }

    /** Bunnies in the {@code instances} scene unless the caller asks for another number. */
    public static final int DEFAULT_INSTANCES = 1000;

    /**
     * Builds scene {@code name} at {@code size x size} pixels, one sample per pixel; meshes come
     * from {@code models}; returns {@code null} when a model it needs is absent and no stand-in
     * exists.
     */
    public static Loaded load(String name, Path models, int size) throws ObjException {
        return load(name, models, size, DEFAULT_INSTANCES);
    }

    /** The same, with {@code instances} bunnies in the {@code instances} scene. */
    public static Loaded load(String name, Path models, int size, int instances) throws ObjException {
        return load(name, models, size, instances, false);
    }

    /**
     * The same; {@code flat}: the {@code instances} scene made of transformed copies of the mesh
     * instead of instances (the same picture, for comparing time and memory).
     */
    public static Loaded load(String name, Path models, int size, int instances, boolean flat) throws ObjException {
        RenderSettings settings = RenderSettings.DEFAULT.withSize(size, size).withSamples(1);
        return switch (name) {
            case "spheres" -> spheres(settings);
            case "bunny" -> bunny("bunny", models.resolve("stanford-bunny.obj"), settings, false);
            case "bunny-1m" -> bunny("bunny-1m", models.resolve("stanford-bunny-subdiv2.obj.gz"), settings, true);
            case "csg" -> dice(settings);
            case "instances" -> bunnies(models.resolve("stanford-bunny.obj"), settings, instances, flat);
            default -> throw new IllegalArgumentException("unknown bench scene '" + name + "': one of " + names());
        };
    }

    /**
     * The solid of a die of side 2 about the origin: the cube intersected with a sphere of radius
     * 1.4 (rounded edges), minus 21 small spheres sunk into its faces for the pips (1 opposite 6,
     * 2 opposite 5, 3 opposite 4). Leaves: 0 the cube, 1 the sphere, 2 .. 22 the pips.
     */
    public static Csg die() {
        Shape body = new Csg(Csg.Operation.INTERSECTION, List.of(new Box(new Vec3(-1, -1, -1), new Vec3(1, 1, 1)),
                new Sphere(Vec3.ZERO, 1.4)));
        List<Shape> parts = new ArrayList<>();
        parts.add(body);
        double o = 0.5, r = 0.2, sunk = 1.08;
        double[][] face = {{0, 0}};
        double[][] two = {{-o, -o}, {o, o}};
        double[][] three = {{-o, -o}, {0, 0}, {o, o}};
        double[][] four = {{-o, -o}, {-o, o}, {o, -o}, {o, o}};
        double[][] five = {{-o, -o}, {-o, o}, {0, 0}, {o, -o}, {o, o}};
        double[][] six = {{-o, -o}, {-o, 0}, {-o, o}, {o, -o}, {o, 0}, {o, o}};
        // Faces: +z 1, -z 6, +x 2, -x 5, +y 3, -y 4.
        Object[][] faces = {{face, 2, sunk}, {six, 2, -sunk}, {two, 0, sunk}, {five, 0, -sunk}, {three, 1, sunk},
            {four, 1, -sunk}};
        for (Object[] f : faces) {
            int axis = (Integer) f[1];
            double at = (Double) f[2];
            for (double[] p : (double[][]) f[0]) {
                Vec3 c = switch (axis) {
                    case 0 -> new Vec3(at, p[0], p[1]);
                    case 1 -> new Vec3(p[0], at, p[1]);
                    default -> new Vec3(p[0], p[1], at);
                };
                parts.add(new Sphere(c, r));
            }
        }
        return new Csg(Csg.Operation.DIFFERENCE, parts);
    }

    /** 100 dice (constructive solid geometry, 23 leaves each), turned every way, on a polished floor: depth 2. */
    static Loaded dice(RenderSettings settings) {
        long t0 = System.nanoTime();
        SplittableRandom r = new SplittableRandom(7);
        Material white = new WhittedMaterial(new Rgb(0.92, 0.9, 0.86), 0.8, 0.2, 40);
        Material black = new WhittedMaterial(new Rgb(0.05, 0.05, 0.05), 0.9, 0.1, 10);
        Material polished = new WhittedMaterial(new Rgb(0.55, 0.5, 0.45), 0.7, 0.3, 30);
        Csg die = die();
        List<Material> leaves = new ArrayList<>(List.of(white, white));
        while (leaves.size() < die.leafCount()) {
            leaves.add(black);
        }
        List<SceneObject> objects = new ArrayList<>();
        objects.add(new SceneObject("plane", new Plane(new Vec3(0, 0, 0), Vec3.Y), polished));
        for (int i = 0; i < 10; i++) {
            for (int k = 0; k < 10; k++) {
                Transform t = Transform.of(new Vec3(0.3, 0.3, 0.3),
                        new Vec3(90 * r.nextInt(4), r.nextDouble(0, 360), 90 * r.nextInt(4)),
                        new Vec3(-4.5 + i + r.nextDouble(-0.15, 0.15), 0.3, -9 + k + r.nextDouble(-0.15, 0.15)));
                objects.add(new SceneObject("difference", new Transformed(die, t), white, leaves));
            }
        }
        Camera camera = new Camera(new Vec3(0, 4, 4.5), new Vec3(0, 0, -4.5), Vec3.Y, 55);
        Scene scene = new Scene(settings.withDepth(2), camera, Rgb.gray(0.12), Rgb.BLACK, List.of(light()), objects);
        return new Loaded("csg", scene, 0, System.nanoTime() - t0, "100 dice: (box & sphere) - 21 spheres, depth 2");
    }

    /**
     * {@code count} instances of the bunny on a square grid, each turned about its vertical axis,
     * on a floor: one mesh and one hierarchy shared by every instance, under a hierarchy of the
     * instances. Without the model, a procedural mesh of 69,432 triangles of the bunny's size.
     */
    static Loaded bunnies(Path file, RenderSettings settings, int count, boolean flat) throws ObjException {
        long t0 = System.nanoTime();
        TriangleMesh mesh;
        String note;
        if (Files.isReadable(file)) {
            mesh = ObjReader.read(file, false).mesh();
            note = count + " instances of " + file.getFileName();
        } else {
            mesh = ProceduralMesh.bumpySphere(264, 132, new Vec3(-0.017, 0.11, 0), 0.07);
            note = count + " instances of a procedural stand-in (" + file.getFileName() + " absent)";
        }
        long loaded = System.nanoTime() - t0;
        Bvh group = Bvh.build(List.of(mesh));
        int side = (int) Math.ceil(Math.sqrt(count));
        double spacing = 0.2;
        SplittableRandom r = new SplittableRandom(9);
        List<SceneObject> objects = new ArrayList<>();
        objects.add(new SceneObject("plane", new Plane(new Vec3(0, 0.0329, 0), Vec3.Y), FLOOR));
        for (int n = 0; n < count; n++) {
            int i = n % side, k = n / side;
            Transform t = Transform.of(new Vec3(1, 1, 1), new Vec3(0, r.nextDouble(0, 360), 0),
                    new Vec3((i - (side - 1) / 2.0) * spacing, 0, -k * spacing));
            objects.add(flat ? new SceneObject("mesh", mesh.transformed(t), CLAY)
                    : new SceneObject("object", new Transformed(group, t), CLAY));
        }
        double extent = side * spacing;
        Camera camera = new Camera(new Vec3(0, 0.25 + 0.45 * extent, 0.35 + 0.25 * extent),
                new Vec3(0, 0.06, -0.45 * extent), Vec3.Y, 50);
        Scene scene = new Scene(settings.withDepth(0), camera, Rgb.gray(0.15), Rgb.BLACK, List.of(light()), objects);
        return new Loaded("instances", scene, (long) mesh.triangleCount() * (flat ? count : 1), loaded,
                flat ? note.replace("instances of", "copies of") : note);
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
