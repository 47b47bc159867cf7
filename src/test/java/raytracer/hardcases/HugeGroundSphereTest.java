package raytracer.hardcases;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import raytracer.lang.SceneParser;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import raytracer.geometry.Plane;
import raytracer.geometry.Ray;
import raytracer.geometry.Shape;
import raytracer.geometry.Sphere;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.render.PrimaryRays;
import raytracer.scene.Camera;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.Material;
import raytracer.shading.WhittedMaterial;

/**
 * Hard case 2: a huge sphere used as ground, seen near-tangent, against a plane at the same
 * place (y = 0). Where the two should agree the two images are the same to 1/255, the shadow
 * of a small ball included: in the sky, and where the plane is hit closer than 0.4 of the
 * sphere's horizon distance {@code sqrt(2 R h)}. The ray tangent to the sphere meets the plane
 * at half that distance; nearer, the ray meets the sphere within about {@code sqrt(2 R h)} of
 * the eye, where the sphere's normal is tilted by at most {@code sqrt(2 h / R)} = 2e-3 rad for
 * R = 1e6, too little to change a pixel. Beyond, the sphere curves away under the rays.
 */
class HugeGroundSphereTest {

    static final int SIZE = 96;
    static final double EYE_HEIGHT = 2;
    static final Material GROUND = new WhittedMaterial(new Rgb(0.8, 0.7, 0.5), 0.9, 0.1, 10);
    static final Material BALL = new WhittedMaterial(new Rgb(0.3, 0.5, 0.9), 0.8, 0.2, 30);

    /**
     * @param ground the ground: a plane or a sphere of the given radius
     * @param fov    60 degrees for the whole view, a narrow field of view for the horizon
     */
    static Scene scene(Shape ground, double fov) {
        Vec3 eye = new Vec3(0, EYE_HEIGHT, 0);
        Vec3 lookAt = fov > 10 ? new Vec3(0, 0, -12) : new Vec3(0, 0, -3000);
        List<SceneObject> objects = List.of(HardScenes.object("ground", ground, GROUND),
                HardScenes.object("sphere", new Sphere(new Vec3(1, 1, -12), 1), BALL));
        return new Scene(RenderSettings.DEFAULT.withSize(SIZE, SIZE), new Camera(eye, lookAt, Vec3.Y, fov),
                Rgb.gray(0.1), new Rgb(0.3, 0.5, 0.8), List.of(HardScenes.light(SUN, 0.9)), objects);
    }

    /** A low sun, 86 degrees from the vertical, behind and to the left of the eye. */
    static final Vec3 SUN = new Vec3(-Math.sin(Math.toRadians(86)) * 0.6, Math.cos(Math.toRadians(86)),
            Math.sin(Math.toRadians(86)) * 0.8);

    static Sphere ground(double radius) {
        return new Sphere(new Vec3(0, -radius, 0), radius);
    }

    /** Pixels where the two images should agree but differ by more than 1/255, and how many should. */
    record Agreement(int compared, int different) {
    }

    static Agreement compare(Image plane, Image sphere, Scene scene, double radius) {
        return compare(plane, sphere, scene, radius, null);
    }

    /** The same, marking in {@code marked} (if not null) the pixels that should agree but do not. */
    static Agreement compare(Image plane, Image sphere, Scene scene, double radius, boolean[] marked) {
        int size = scene.settings().width();
        PrimaryRays rays = new PrimaryRays(scene.camera(), size, size);
        Plane p = new Plane(Vec3.ZERO, Vec3.Y);
        double horizon = Math.sqrt(2 * radius * EYE_HEIGHT);
        int compared = 0, different = 0;
        for (int j = 0; j < size; j++) {
            for (int i = 0; i < size; i++) {
                Ray ray = rays.through(i + 0.5, j + 0.5);
                double t = p.intersect(ray, Double.POSITIVE_INFINITY, 0);
                double distance = t < Double.POSITIVE_INFINITY ? Math.hypot(ray.at(t).x(), ray.at(t).z()) : 0;
                if (distance > 0.4 * horizon) {
                    continue; // the sphere curves away from the plane there
                }
                compared++;
                int k = j * size + i;
                for (int c = 0; c < 3; c++) {
                    if (Math.abs(plane.byteOf(k, c) - sphere.byteOf(k, c)) > 1) {
                        different++;
                        if (marked != null) {
                            marked[k] = true;
                        }
                        break;
                    }
                }
            }
        }
        return new Agreement(compared, different);
    }

    @ParameterizedTest(name = "radius {0}, fov {1}")
    @CsvSource({"1e6, 60", "1e6, 0.5", "1e9, 60", "1e9, 0.5"})
    void theSphereLooksLikeThePlane(double radius, double fov) {
        Image plane = Renders.project(scene(new Plane(Vec3.ZERO, Vec3.Y), fov));
        Agreement ours = compare(plane, Renders.project(scene(ground(radius), fov)), scene(ground(radius), fov), radius);
        assertTrue(ours.compared() > SIZE * SIZE / 2, ours.toString());
        assertEquals(0, ours.different(), ours.toString());
    }

    /**
     * In double precision the textbook methods still agree at radius 1e6; at 1e9 the far ground
     * of the narrow view shadows itself under the low sun (the error of c = |f|^2 - r^2 is about
     * 1e-16 R^2, and the fixed t > 1e-4 no longer covers it).
     */
    @ParameterizedTest(name = "radius {0}, fov {1}: {2} pixels differ")
    @CsvSource({"1e6, 60, 0", "1e6, 0.5, 0", "1e9, 0.5, 128"})
    void theTextbookMethodsBreakFirstAtTheHorizon(double radius, double fov, int different) {
        Image plane = Renders.project(scene(new Plane(Vec3.ZERO, Vec3.Y), fov));
        Agreement textbook = compare(plane, Renders.textbook(scene(ground(radius), fov)), scene(ground(radius), fov),
                radius);
        assertEquals(different, textbook.different(), textbook.toString());
    }

    @Test
    void theSceneFilesAgree() throws Exception {
        Scene sphere = SceneParser.parse(Path.of("scenes/hard/huge-ground-sphere.scene"));
        Scene plane = SceneParser.parse(Path.of("scenes/hard/huge-ground-plane.scene"));
        Agreement a = compare(Renders.project(plane), Renders.project(sphere), sphere, 1e6);
        assertEquals(0, a.different(), a.toString());
    }
}
