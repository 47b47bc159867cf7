package raytracer.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import raytracer.geometry.Box;
import raytracer.geometry.Csg;
import raytracer.geometry.Cylinder;
import raytracer.geometry.Plane;
import raytracer.geometry.Ray;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.render.ShadingTrace.Bounce;
import raytracer.render.ShadingTrace.Branch;
import raytracer.scene.Cutoff;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.DirectionalLight;
import raytracer.shading.Light;
import raytracer.shading.Material;
import raytracer.shading.WhittedMaterial;

/**
 * Constructive solid geometry with transparency: a glass slab {@code 1 <= y <= 1.5} with a round
 * hole (the slab minus a vertical cylinder of radius 0.2 about {@code x = 0.5, z = 0}), against
 * values worked out by hand: shadow rays through the solid lose {@code kt C} at each of its two
 * faces and none through the hole, each face in the material of the leaf it belongs to; a ray in
 * the hole enters the glass at the hole's wall, whose normal points into the hole.
 */
class CsgGlassTest {

    private static final Rgb SKY = new Rgb(0.2, 0.4, 0.6);
    private static final WhittedMaterial TINTED = new WhittedMaterial(new Rgb(1, 0.5, 0.25), 0, 0, 1, 0.6, 1.5);
    private static final WhittedMaterial CLEAR = new WhittedMaterial(Rgb.WHITE, 0, 0, 1, 1, 1.5);

    private static SceneObject slabWithHole(Material slab, Material wall) {
        return slabWithHole(slab, slab, wall);
    }

    /** With {@code object} the object's own material, {@code slab} and {@code wall} its two leaves'. */
    private static SceneObject slabWithHole(Material object, Material slab, Material wall) {
        Csg shape = new Csg(Csg.Operation.DIFFERENCE, List.of(new Box(new Vec3(-2, 1, -2), new Vec3(2, 1.5, 2)),
                new Cylinder(new Vec3(0.5, 0, 0), new Vec3(0.5, 3, 0), 0.2, false)));
        return new SceneObject("difference", shape, object, List.of(slab, wall));
    }

    private static Scene scene(Rgb background, List<? extends Light> lights, List<SceneObject> objects) {
        return new Scene(RenderSettings.DEFAULT.withSize(8, 8).withDepth(5).withCutoff(Cutoff.OFF),
                Scene.DEFAULT_CAMERA, Rgb.BLACK, background, lights, objects);
    }

    /** The white diffuse floor's colour at {@code (x, 0, 0)} under the sun straight above (N.L = 1). */
    private static double[] floorAt(double x, Material slab, Material wall) {
        return floorAt(x, slabWithHole(slab, wall));
    }

    private static double[] floorAt(double x, SceneObject slab) {
        List<SceneObject> objects = new ArrayList<>();
        objects.add(new SceneObject("plane", new Plane(Vec3.ZERO, Vec3.Y), Material.DEFAULT));
        objects.add(slab);
        Scene s = scene(Rgb.BLACK, List.of(new DirectionalLight(Vec3.Y, Rgb.WHITE)), objects);
        double[] out = new double[3];
        new Tracer(new PreparedScene(s)).trace(new Ray(new Vec3(x, 0.5, 2), new Vec3(0, -0.5, -2).normalized()), out);
        return out;
    }

    @Test
    void theShadowThroughTheSolidIsKtCSquaredAndNoneThroughTheHole() {
        double[] under = floorAt(0, TINTED, TINTED);
        // kt C = (0.6, 0.3, 0.15) at each face: (0.36, 0.09, 0.0225)
        assertThat(under[0]).isCloseTo(0.36, within(1e-15));
        assertThat(under[1]).isCloseTo(0.09, within(1e-15));
        assertThat(under[2]).isCloseTo(0.0225, within(1e-15));
        // on the hole's axis and 0.1 from it the shadow ray meets no surface: the whole light
        assertThat(floorAt(0.5, TINTED, TINTED)).containsExactly(1, 1, 1);
        assertThat(floorAt(0.6, TINTED, TINTED)).containsExactly(1, 1, 1);
        // an opaque wall does not matter where the shadow ray does not touch it
        Material opaque = new WhittedMaterial(Rgb.WHITE, 1, 0, 1);
        assertThat(floorAt(0.5, TINTED, opaque)).containsExactly(1, 1, 1);
        double[] besideHole = floorAt(0, TINTED, opaque);
        assertThat(besideHole[0]).isCloseTo(0.36, within(1e-15));
        // faces in the slab's material, each in its leaf's: a clear slab casts no shadow
        assertThat(floorAt(0, CLEAR, opaque)).containsExactly(1, 1, 1);
        // the leaves' materials, not the object's own, decide what a shadow ray keeps
        assertThat(floorAt(0, slabWithHole(opaque, CLEAR, CLEAR))).containsExactly(1, 1, 1);
        assertThat(floorAt(0, slabWithHole(CLEAR, opaque, CLEAR))).containsExactly(0, 0, 0);
    }

    @Test
    void aRayInTheHoleEntersTheGlassAtItsWallAndLeavesAtTheSlabsFace() {
        Scene s = scene(SKY, List.of(), List.of(slabWithHole(CLEAR, CLEAR)));
        ShadingTrace t = new Tracer(new PreparedScene(s)).explain(new Ray(new Vec3(0.5, 1.25, 0), Vec3.X));
        List<Bounce> b = t.bounces();
        assertThat(b).hasSize(3);
        // the wall at x = 0.7, whose outward normal points into the hole (-x, against the ray):
        // the ray enters the glass there
        assertThat(b.get(0).t()).isCloseTo(0.2, within(1e-15));
        assertThat(b.get(0).point().x()).isCloseTo(0.7, within(1e-15));
        assertThat(b.get(0).normal().x()).isCloseTo(-1, within(1e-15));
        assertThat(b.get(0).entering()).isTrue();
        assertThat(b.get(0).eta()).isEqualTo(1 / 1.5);
        // straight on (normal incidence) to the box's face x = 2, where it leaves
        assertThat(b.get(1).branch()).isEqualTo(Branch.REFRACTION);
        assertThat(b.get(1).point().x()).isCloseTo(2, within(1e-12));
        assertThat(b.get(1).entering()).isFalse();
        assertThat(b.get(1).eta()).isEqualTo(1.5);
        assertThat(b.get(2).missed()).isTrue();
        // kt C = 1 at both surfaces: the sky, exactly
        assertThat(t.color()).isEqualTo(SKY);
        assertThat(t.sum()).isEqualTo(t.color());
    }
}
