package raytracer.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import raytracer.geometry.Box;
import raytracer.geometry.Csg;
import raytracer.geometry.Cylinder;
import raytracer.geometry.Plane;
import raytracer.geometry.Ray;
import raytracer.geometry.Sphere;
import raytracer.geometry.Transformed;
import raytracer.math.Rgb;
import raytracer.math.Transform;
import raytracer.math.Vec3;
import raytracer.scene.Camera;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.DirectionalLight;
import raytracer.shading.Material;
import raytracer.shading.WhittedMaterial;

/**
 * Constructive solid geometry under the shading model: shadows through a hole, a mirror's
 * reflection out of a cavity, the material of a hole's wall. Each pixel value worked out by hand.
 */
class CsgShadingTest {

    private static final double EPS = 1e-12;

    private static double[] centrePixel(Scene scene) {
        Framebuffer fb = Renderer.render(scene, 2).framebuffer();
        int c = fb.width() / 2;
        return new double[] {fb.get(c, c, 0), fb.get(c, c, 1), fb.get(c, c, 2)};
    }

    private static Scene scene(int depth, Rgb background, List<DirectionalLight> lights, List<SceneObject> objects) {
        return new Scene(RenderSettings.DEFAULT.withSize(11, 11).withDepth(depth), Camera.reference(5, 60),
                Rgb.gray(0.2), background, lights, objects);
    }

    @Test
    void lightPassesThroughAHole() {
        // A plate z in [0.5, 1] minus a cylinder of radius 0.5 along z: a hole on the axis. The
        // centre ray (0, 0, 5) -> -z goes through it to the floor z = -1 (N = +z); the light along
        // +z reaches the floor through the hole: kd (Ia + N.L) C = 0.8 (0.2 + 1) C.
        Material floor = new WhittedMaterial(new Rgb(0.5, 0.6, 0.7), 0.8, 0, 1);
        Material plate = new WhittedMaterial(new Rgb(0.9, 0.9, 0.9), 0.8, 0, 1);
        Csg holed = new Csg(Csg.Operation.DIFFERENCE, List.of(new Box(new Vec3(-2, -2, 0.5), new Vec3(2, 2, 1)),
                new Cylinder(new Vec3(0, 0, 0), new Vec3(0, 0, 1.5), 0.5, false)));
        Scene s = scene(0, Rgb.BLACK, List.of(new DirectionalLight(Vec3.Z, Rgb.WHITE)),
                List.of(new SceneObject("plane", new Plane(new Vec3(0, 0, -1), Vec3.Z), floor),
                        new SceneObject("difference", holed, plate)));
        double[] c = centrePixel(s);
        assertEquals(0.8 * 1.2 * 0.5, c[0], EPS);
        assertEquals(0.8 * 1.2 * 0.6, c[1], EPS);
        assertEquals(0.8 * 1.2 * 0.7, c[2], EPS);
        // Beside the hole the plate shadows the floor: a shadow ray from (0.8, 0, -1) is blocked,
        // one from (0.3, 0, -1) is not.
        PreparedScene p = new PreparedScene(s);
        assertTrue(p.world().occluded(new Ray(0.8, 0, -1 + 1e-9, 0, 0, 1), Double.POSITIVE_INFINITY));
        assertFalse(p.world().occluded(new Ray(0.3, 0, -1 + 1e-9, 0, 0, 1), Double.POSITIVE_INFINITY));
    }

    @Test
    void aMirrorCavityReflectsTheSkyWithoutHittingItself() {
        // A box with a hemispherical cavity (the sphere of radius 1 at (0, 0, 0.5) subtracted from
        // the box below z = 0.5), turned a quarter about z (through a transform, so that every
        // secondary ray is mapped too). The centre ray meets the cavity's bottom (0, 0, -0.5),
        // where the wall's normal points into the cavity, +z; the mirror ray goes back up and out,
        // into the grey sky: kd Ia C + ks C bg = 0.2 * 0.2 + 0.8 * 0.5 = 0.44.
        Material mirror = new WhittedMaterial(Rgb.WHITE, 0.2, 0.8, 100);
        Csg dented = new Csg(Csg.Operation.DIFFERENCE, List.of(new Box(new Vec3(-2, -2, -2), new Vec3(2, 2, 0.5)),
                new Sphere(new Vec3(0, 0, 0.5), 1)));
        Scene s = scene(1, Rgb.gray(0.5), List.of(), List.of(new SceneObject("difference",
                new Transformed(dented, Transform.rotateDegrees(new Vec3(0, 0, 90))), mirror)));
        double[] c = centrePixel(s);
        assertEquals(0.44, c[0], EPS);
        assertEquals(0.44, c[1], EPS);
        assertEquals(0.44, c[2], EPS);
    }

    @Test
    void theWallOfAHoleHasTheSubtractedShapesMaterial() {
        // The same cavity, unturned, with the subtracted sphere in red: the centre pixel, on the
        // cavity's bottom, is red's kd Ia C (no light): 1 * 0.2 * (1, 0, 0).
        Material grey = new WhittedMaterial(Rgb.gray(0.5), 1, 0, 1), red = new WhittedMaterial(new Rgb(1, 0, 0), 1, 0, 1);
        Csg dented = new Csg(Csg.Operation.DIFFERENCE, List.of(new Box(new Vec3(-2, -2, -2), new Vec3(2, 2, 0.5)),
                new Sphere(new Vec3(0, 0, 0.5), 1)));
        Scene s = scene(0, Rgb.BLACK, List.of(), List.of(new SceneObject("difference", dented, grey,
                List.of(grey, red))));
        double[] c = centrePixel(s);
        assertEquals(0.2, c[0], EPS);
        assertEquals(0, c[1], EPS);
        assertEquals(0, c[2], EPS);
    }
}
