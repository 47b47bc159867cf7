package raytracer.render;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import raytracer.geometry.Plane;
import raytracer.geometry.Sphere;
import raytracer.geometry.Triangle;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.scene.Camera;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.AreaLight;
import raytracer.shading.Attenuation;
import raytracer.shading.DirectionalLight;
import raytracer.shading.Fresnel;
import raytracer.shading.Light;
import raytracer.shading.PointLight;
import raytracer.shading.SpotLight;
import raytracer.shading.WhittedMaterial;

/** Random scenes of every feature (mirrors, glass, every kind of light), from a seed. */
final class RandomScenes {

    private RandomScenes() {
    }

    /**
     * Scene number {@code seed}: a floor, spheres and triangles of random materials (a quarter of
     * them transparent unless {@code opaque}), one to three lights of random kinds, a random depth.
     */
    static Scene scene(long seed, int width, int height, boolean opaque) {
        SplittableRandom r = new SplittableRandom(seed * 0x9E3779B97F4A7C15L + 17);
        List<SceneObject> objects = new ArrayList<>();
        objects.add(new SceneObject("plane", new Plane(new Vec3(0, -1, 0), Vec3.Y), material(r, false)));
        int spheres = r.nextInt(3, 9);
        for (int i = 0; i < spheres; i++) {
            Vec3 c = new Vec3(r.nextDouble(-2.5, 2.5), r.nextDouble(-0.8, 1.5), r.nextDouble(-4, 0));
            objects.add(new SceneObject("sphere", new Sphere(c, r.nextDouble(0.2, 0.9)), material(r, !opaque)));
        }
        int triangles = r.nextInt(0, 3);
        for (int i = 0; i < triangles; i++) {
            Vec3 a = new Vec3(r.nextDouble(-3, 3), r.nextDouble(-1, 2), r.nextDouble(-5, -1));
            Vec3 b = a.plus(new Vec3(r.nextDouble(-2, 2), r.nextDouble(-2, 2), r.nextDouble(-2, 2)));
            Vec3 c = a.plus(new Vec3(r.nextDouble(-2, 2), r.nextDouble(-2, 2), r.nextDouble(-2, 2)));
            if (Triangle.checkedNormal(a, b, c) != null) {
                objects.add(new SceneObject("triangle", new Triangle(a, b, c), material(r, !opaque)));
            }
        }
        List<Light> lights = new ArrayList<>();
        int n = r.nextInt(1, 4);
        for (int i = 0; i < n; i++) {
            lights.add(light(r));
        }
        int[] depths = {1, 2, 3, 5, 8};
        RenderSettings settings = RenderSettings.DEFAULT.withSize(width, height).withDepth(depths[r.nextInt(depths.length)]);
        Camera camera = new Camera(new Vec3(r.nextDouble(-1, 1), r.nextDouble(0, 1.5), 5), new Vec3(0, 0, -2), Vec3.Y,
                r.nextDouble(40, 70));
        return new Scene(settings, camera, Rgb.gray(r.nextDouble(0, 0.3)), color(r).times(0.3), lights, objects);
    }

    private static Rgb color(SplittableRandom r) {
        return new Rgb(r.nextDouble(), r.nextDouble(), r.nextDouble());
    }

    private static WhittedMaterial material(SplittableRandom r, boolean mayBeGlass) {
        Rgb c = color(r);
        double kd = r.nextDouble(), ks = r.nextDouble(), n = r.nextDouble(1, 200);
        if (mayBeGlass && r.nextInt(4) == 0) {
            Fresnel[] f = Fresnel.values();
            return new WhittedMaterial(c, kd * 0.3, ks * 0.3, n, r.nextDouble(0.3, 1), r.nextDouble(1.05, 2.2),
                    f[r.nextInt(f.length)]);
        }
        return new WhittedMaterial(c, kd, ks, n);
    }

    private static Light light(SplittableRandom r) {
        Rgb i = color(r);
        Vec3 p = new Vec3(r.nextDouble(-4, 4), r.nextDouble(1, 6), r.nextDouble(-4, 3));
        Attenuation att = r.nextBoolean() ? Attenuation.NONE
                : new Attenuation(r.nextDouble(0.2, 1), r.nextDouble(0, 0.3), r.nextDouble(0, 0.1));
        return switch (r.nextInt(4)) {
            case 0 -> new DirectionalLight(new Vec3(r.nextDouble(-1, 1), r.nextDouble(0.2, 1), r.nextDouble(-1, 1)), i);
            case 1 -> new PointLight(p, i, att);
            case 2 -> {
                double radius = r.nextDouble(5, 40);
                yield new SpotLight(p, new Vec3(r.nextDouble(-2, 2), -1, r.nextDouble(-4, 0)), radius,
                        r.nextDouble(radius, 60), i, att);
            }
            default -> new AreaLight(p, new Vec3(r.nextDouble(0.3, 2), 0, 0), new Vec3(0, 0, r.nextDouble(0.3, 2)),
                    r.nextInt(1, 4), r.nextInt(1, 4), i, att, r.nextBoolean());
        };
    }
}
