package raytracer.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import raytracer.geometry.Plane;
import raytracer.geometry.Ray;
import raytracer.geometry.Sphere;
import raytracer.geometry.Triangle;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.render.ShadingTrace.Bounce;
import raytracer.render.ShadingTrace.Branch;
import raytracer.render.ShadingTrace.End;
import raytracer.scene.Cutoff;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.DirectionalLight;
import raytracer.shading.Light;
import raytracer.shading.Material;
import raytracer.shading.PointLight;
import raytracer.shading.WhittedMaterial;

/**
 * Transparency: refraction by Snell's law, total internal reflection, shadows through glass,
 * and the numerical care of rays that cross a surface, against values worked out by hand.
 */
class RefractionTest {

    /** Clear glass that only refracts: kd = ks = 0, kt = 1, ior 1.5. */
    private static final WhittedMaterial CLEAR = new WhittedMaterial(Rgb.WHITE, 0, 0, 1, 1, 1.5);
    private static final Rgb SKY = new Rgb(0.2, 0.4, 0.6);

    private static Scene scene(int depth, Rgb background, List<? extends Light> lights, List<SceneObject> objects) {
        return new Scene(RenderSettings.DEFAULT.withSize(8, 8).withDepth(depth).withCutoff(Cutoff.OFF),
                Scene.DEFAULT_CAMERA, Rgb.BLACK, background, lights, objects);
    }

    private static ShadingTrace explain(Scene s, Vec3 from, Vec3 direction) {
        return new Tracer(new PreparedScene(s)).explain(new Ray(from, direction.normalized()));
    }

    /** The slab -3 <= z <= -2 as two planes, each with its normal outward. */
    private static List<SceneObject> slab(Material m) {
        return List.of(new SceneObject("plane", new Plane(new Vec3(0, 0, -2), Vec3.Z), m),
                new SceneObject("plane", new Plane(new Vec3(0, 0, -3), Vec3.Z.negate()), m));
    }

    /**
     * Through a slab of index 1.5 the ray bends toward the normal on entering (sin θ_t = sin θ_i /
     * 1.5, in the plane of incidence) and back on leaving: it comes out parallel to the way it
     * went in, shifted sideways by tan θ_t times the thickness, and sees the sky.
     */
    @Test
    void throughASlabTheExitRayIsParallelToTheEntryRay() {
        Vec3 d = new Vec3(0.3, 0.1, -1).normalized();
        ShadingTrace t = explain(scene(5, SKY, List.of(), slab(CLEAR)), new Vec3(0, 0, 5), d);
        List<Bounce> b = t.bounces();
        assertThat(b).hasSize(3);
        assertThat(b.get(0).entering()).isTrue();
        assertThat(b.get(0).eta()).isEqualTo(1 / 1.5);
        assertThat(b.get(0).end()).isEqualTo(End.NOT_REFLECTIVE); // ks = 0
        assertThat(b.get(1).branch()).isEqualTo(Branch.REFRACTION);
        assertThat(b.get(1).object()).isEqualTo(1);
        assertThat(b.get(1).entering()).isFalse();
        assertThat(b.get(1).eta()).isEqualTo(1.5);
        assertThat(b.get(2).missed()).isTrue();
        // inside: the tangential part divided by 1.5, the rest along -z
        double sx = d.x() / 1.5, sy = d.y() / 1.5, sz = -Math.sqrt(1 - sx * sx - sy * sy);
        Vec3 in = b.get(1).direction();
        assertThat(in.x()).isCloseTo(sx, within(1e-15));
        assertThat(in.y()).isCloseTo(sy, within(1e-15));
        assertThat(in.z()).isCloseTo(sz, within(1e-15));
        Vec3 out = b.get(2).direction();
        assertThat(out.x()).isCloseTo(d.x(), within(1e-15));
        assertThat(out.y()).isCloseTo(d.y(), within(1e-15));
        assertThat(out.z()).isCloseTo(d.z(), within(1e-15));
        // it enters at (0, 0, 5) + 7 d / |d_z| and leaves one unit of depth further, shifted by s / |s_z|
        double k = 7 / -d.z();
        Vec3 exit = b.get(2).origin();
        assertThat(exit.x()).isCloseTo(k * d.x() + sx / -sz, within(1e-12));
        assertThat(exit.y()).isCloseTo(k * d.y() + sy / -sz, within(1e-12));
        assertThat(exit.z()).isCloseTo(-3, within(1e-12));
        // kt C = 1 at both surfaces: the sky, exactly
        assertThat(t.color()).isEqualTo(SKY);
        assertThat(t.sum()).isEqualTo(t.color());
    }

    /**
     * Leaving glass of index 1.5 the critical angle is asin(1 / 1.5) = 41.81 degrees. A ray inside
     * the slab meets its back face at 40 degrees and refracts out at asin(1.5 sin 40) = 74.6
     * degrees; at 42 and at 60 degrees k = 1 - 1.5^2 sin^2 θ < 0 and it is reflected whole.
     */
    @Test
    void totalInternalReflectionBeyondTheCriticalAngle() {
        Scene s = scene(1, SKY, List.of(), slab(CLEAR));
        Vec3 inside = new Vec3(0, 0, -2.5);
        for (double degrees : new double[] {42, 60}) {
            double th = Math.toRadians(degrees);
            Vec3 d = new Vec3(Math.sin(th), 0, -Math.cos(th));
            ShadingTrace t = explain(s, inside, d);
            Bounce hit = t.bounces().get(0);
            assertThat(hit.entering()).isFalse();
            assertThat(hit.refraction()).as("%s degrees", degrees).isEqualTo(End.TOTAL_INTERNAL_REFLECTION);
            assertThat(hit.reflection()).isEqualTo(Rgb.WHITE); // (ks + kt) C
            Bounce reflected = t.bounces().get(1);
            assertThat(reflected.branch()).isEqualTo(Branch.REFLECTION);
            assertThat(reflected.direction().x()).isCloseTo(Math.sin(th), within(1e-15));
            assertThat(reflected.direction().z()).isCloseTo(Math.cos(th), within(1e-15));
            assertThat(t.bounces()).hasSize(2);
        }
        double th = Math.toRadians(40);
        ShadingTrace t = explain(s, inside, new Vec3(Math.sin(th), 0, -Math.cos(th)));
        assertThat(t.bounces().get(0).refraction()).isEqualTo(End.REFRACTED);
        Vec3 out = t.bounces().get(1).direction();
        double st = 1.5 * Math.sin(th);
        assertThat(out.x()).isCloseTo(st, within(1e-15));
        assertThat(out.z()).isCloseTo(-Math.sqrt(1 - st * st), within(1e-15));
        assertThat(t.color()).isEqualTo(SKY);
    }

    /** The floor y = 0 under a pane at y = 1, lit from straight above with intensity 1. */
    private static double[] floorUnderPanes(Material pane, double[] heights, Light light) {
        List<SceneObject> objects = new java.util.ArrayList<>();
        objects.add(new SceneObject("plane", new Plane(Vec3.ZERO, Vec3.Y), Material.DEFAULT));
        for (double y : heights) {
            objects.add(new SceneObject("triangle",
                    new Triangle(new Vec3(-10, y, -10), new Vec3(0, y, 10), new Vec3(10, y, -10)), pane));
        }
        double[] out = new double[3];
        Scene s = scene(0, Rgb.BLACK, List.of(light), objects);
        new Tracer(new PreparedScene(s)).trace(new Ray(new Vec3(0, 0.5, 2), new Vec3(0, -0.5, -2).normalized()), out);
        return out;
    }

    /**
     * The shadow of one transparent pane is kt C of the light: (0.6, 0.3, 0.15) for kt 0.6 and
     * C = (1, 0.5, 0.25) on a white diffuse floor with N.L = 1; two panes give (kt C)^2; an opaque
     * one blocks; a pane beyond a point light does nothing.
     */
    @Test
    void theShadowOfATransparentPaneIsKtCOfTheLight() {
        WhittedMaterial tinted = new WhittedMaterial(new Rgb(1, 0.5, 0.25), 0, 0, 1, 0.6, 1.5);
        Light sun = new DirectionalLight(Vec3.Y, Rgb.WHITE);
        assertThat(floorUnderPanes(tinted, new double[] {1}, sun)).containsExactly(0.6, 0.3, 0.15);
        double[] two = floorUnderPanes(tinted, new double[] {1, 1.2}, sun);
        assertThat(two[0]).isCloseTo(0.36, within(1e-15));
        assertThat(two[1]).isCloseTo(0.09, within(1e-15));
        assertThat(two[2]).isCloseTo(0.0225, within(1e-15));
        assertThat(floorUnderPanes(new WhittedMaterial(Rgb.WHITE, 0, 0, 1), new double[] {1}, sun))
                .containsExactly(0, 0, 0);
        assertThat(floorUnderPanes(Material.DEFAULT, new double[] {}, sun)).containsExactly(1, 1, 1);
        // a point light at y = 3 with the pane between (y = 1) or beyond it (y = 4)
        Light bulb = new PointLight(new Vec3(0, 3, 0), Rgb.WHITE);
        assertThat(floorUnderPanes(tinted, new double[] {1}, bulb)).containsExactly(0.6, 0.3, 0.15);
        assertThat(floorUnderPanes(tinted, new double[] {4}, bulb)).containsExactly(1, 1, 1);
    }

    /**
     * A refracted ray starts inside the sphere it enters (by the error-bound offset) and meets
     * its far side at the chord's length, never the point it left; at the far side the reflected
     * ray stays inside and the refracted one leaves and hits nothing; the reflected ray at the
     * entry leaves too. Spheres of radius 1e-4 to 1e4, up to 1e6 radii from the origin.
     */
    @Test
    void refractedRaysNeitherHitTheirOwnSurfaceNorLeakOutOfASphere() {
        SplittableRandom random = new SplittableRandom(11);
        WhittedMaterial glass = new WhittedMaterial(Rgb.WHITE, 0, 0.5, 10, 0.5, 1.5);
        int inside = 0;
        for (int i = 0; i < 400; i++) {
            double r = Math.pow(10, random.nextDouble(-4, 4));
            Vec3 c = new Vec3(random.nextDouble(-1, 1), random.nextDouble(-1, 1), random.nextDouble(-1, 1))
                    .times(r * Math.pow(10, random.nextDouble(0, 6)));
            Vec3 dir = unit(random);
            Vec3 eye = c.plus(dir.times(r * random.nextDouble(1.5, 20)));
            // aim within 0.9 r of the centre, across the ray
            Vec3 side = dir.cross(unit(random)).normalized().times(r * 0.9 * random.nextDouble());
            Vec3 aim = c.plus(side);
            Scene s = scene(2, Rgb.BLACK, List.of(), List.of(new SceneObject("sphere", new Sphere(c, r), glass)));
            ShadingTrace t = explain(s, eye, aim.minus(eye));
            List<Bounce> b = t.bounces();
            assertThat(b.get(0).object()).isEqualTo(0);
            assertThat(b.get(0).entering()).isTrue();
            for (Bounce n : b.subList(1, b.size())) {
                Bounce parent = b.get(n.parent());
                boolean staysInside = parent.entering() == (n.branch() == Branch.REFRACTION);
                if (!staysInside) {
                    assertThat(n.missed()).as("ray %d leaving the sphere of radius %s", i, r).isTrue();
                    continue;
                }
                inside++;
                Vec3 o = n.origin().minus(c), u = n.direction();
                assertThat(o.length()).as("starts inside").isLessThan(r);
                assertThat(n.object()).as("ray %d inside the sphere of radius %s", i, r).isEqualTo(0);
                assertThat(n.entering()).isFalse();
                double b0 = o.dot(u), chord = -b0 + Math.sqrt(b0 * b0 - o.dot(o) + r * r);
                assertThat(n.t()).isCloseTo(chord, within(1e-9 * r));
            }
        }
        assertThat(inside).isGreaterThan(700);
    }

    /** A ray that starts inside a sphere finds the exit at the distance worked out by hand. */
    @Test
    void aRayInsideASphereFindsTheExit() {
        Scene s = scene(0, Rgb.BLACK, List.of(),
                List.of(new SceneObject("sphere", new Sphere(new Vec3(1, 2, 3), 2), CLEAR)));
        SplittableRandom random = new SplittableRandom(5);
        for (int i = 0; i < 200; i++) {
            Vec3 o = unit(random).times(2 * random.nextDouble(0, 0.999)), u = unit(random);
            ShadingTrace t = explain(s, o.plus(new Vec3(1, 2, 3)), u);
            Bounce hit = t.bounces().get(0);
            assertThat(hit.object()).isEqualTo(0);
            assertThat(hit.entering()).isFalse();
            double b0 = o.dot(u), exit = -b0 + Math.sqrt(b0 * b0 - o.dot(o) + 4);
            assertThat(hit.t()).isCloseTo(exit, within(1e-12));
        }
    }

    /**
     * Thin glass: two faces 1e-6 apart, 1e6 from the origin (where an ulp is 1.2e-10): the ray
     * refracted at the first face always meets the second, for planes and for triangles.
     */
    @Test
    void refractedRaysDoNotLeakThroughThinGlass() {
        SplittableRandom random = new SplittableRandom(3);
        double z = 1e6, thick = 1e-6;
        List<List<SceneObject>> panes = List.of(
                List.of(new SceneObject("plane", new Plane(new Vec3(0, 0, z), Vec3.Z), CLEAR),
                        new SceneObject("plane", new Plane(new Vec3(0, 0, z - thick), Vec3.Z.negate()), CLEAR)),
                List.of(new SceneObject("triangle", new Triangle(new Vec3(-1e3, -1e3, z), new Vec3(1e3, -1e3, z),
                                new Vec3(0, 1e3, z)), CLEAR),
                        new SceneObject("triangle", new Triangle(new Vec3(-1e3, -1e3, z - thick),
                                new Vec3(0, 1e3, z - thick), new Vec3(1e3, -1e3, z - thick)), CLEAR)));
        for (List<SceneObject> pane : panes) {
            Scene s = scene(3, SKY, List.of(), pane);
            for (int i = 0; i < 300; i++) {
                Vec3 target = new Vec3(random.nextDouble(-100, 100), random.nextDouble(-100, 100), z);
                Vec3 eye = target.plus(new Vec3(random.nextDouble(-1, 1), random.nextDouble(-1, 1),
                        random.nextDouble(0.05, 1)).times(random.nextDouble(1, 50)));
                ShadingTrace t = explain(s, eye, target.minus(eye));
                List<Bounce> b = t.bounces();
                assertThat(b.get(0).object()).isEqualTo(0);
                assertThat(b.get(1).object()).as("%s, ray %d", pane.get(0).kind(), i).isEqualTo(1);
                assertThat(b.get(1).t()).isLessThan(thick * 100);
                assertThat(b.get(2).missed()).isTrue();
                assertThat(t.color()).isEqualTo(SKY);
            }
        }
    }

    private static Vec3 unit(SplittableRandom random) {
        while (true) {
            Vec3 v = new Vec3(random.nextDouble(-1, 1), random.nextDouble(-1, 1), random.nextDouble(-1, 1));
            double l = v.length();
            if (l > 0.1 && l <= 1) {
                return v.times(1 / l);
            }
        }
    }
}
