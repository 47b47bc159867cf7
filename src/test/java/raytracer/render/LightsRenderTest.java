package raytracer.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.junit.jupiter.api.Test;
import raytracer.geometry.Plane;
import raytracer.geometry.Ray;
import raytracer.geometry.Sphere;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.render.ShadingTrace.Visibility;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.AreaLight;
import raytracer.shading.Attenuation;
import raytracer.shading.Light;
import raytracer.shading.Material;
import raytracer.shading.PointLight;
import raytracer.shading.SpotLight;
import raytracer.shading.WhittedMaterial;

/**
 * Point, spot and area lights in whole traces: the colour at a known point against the formula
 * worked out by hand (docs/model.md), with the light's own {@code L}, {@code H} and distance.
 */
class LightsRenderTest {

    private static final double EPS = 1e-13;
    private static final Rgb C = new Rgb(0.9, 0.6, 0.3);

    private static Scene scene(double ambient, List<? extends Light> lights, List<SceneObject> objects) {
        return new Scene(RenderSettings.DEFAULT.withSize(16, 16).withDepth(0), Scene.DEFAULT_CAMERA,
                Rgb.gray(ambient), Rgb.BLACK, lights, objects);
    }

    private static double[] trace(Scene s, Vec3 from, Vec3 to) {
        double[] out = new double[3];
        new Tracer(new PreparedScene(s)).trace(new Ray(from, to.minus(from).normalized()), out);
        return out;
    }

    /** The wall z = -3 facing the camera, kd 0.6, ks 0.3, n 8. */
    private static SceneObject wall() {
        return new SceneObject("plane", new Plane(new Vec3(0, 0, -3), Vec3.Z), new WhittedMaterial(C, 0.6, 0.3, 8));
    }

    /**
     * A point light at (1, 2, -1), attenuation <1, 0.1, 0.05>, lighting (0, 0, -3) of the wall seen
     * head-on from (0, 0, 5). By hand: the light is (1, 2, 2) away, r = 3, L = (1, 2, 2) / 3,
     * N.L = 2/3; the divisor is 1 + 0.3 + 0.45 = 1.75; H = normalize(L - d) with d = (0, 0, -1),
     * L - d = (1, 2, 5) / 3, N.H = 5 / sqrt(30).
     */
    @Test
    void aPointLightsTermsAtAKnownDistance() {
        PointLight light = new PointLight(new Vec3(1, 2, -1), Rgb.gray(0.8), new Attenuation(1, 0.1, 0.05));
        double[] c = trace(scene(0.2, List.of(light), List.of(wall())), new Vec3(0, 0, 5), new Vec3(0, 0, -3));
        double arriving = 0.8 / 1.75, nl = 2.0 / 3, nh = 5 / Math.sqrt(30);
        double f = 0.6 * 0.2 + (0.6 * nl + 0.3 * Math.pow(nh, 8)) * arriving;
        assertThat(c[0]).isCloseTo(f * 0.9, within(EPS));
        assertThat(c[1]).isCloseTo(f * 0.6, within(EPS));
        assertThat(c[2]).isCloseTo(f * 0.3, within(EPS));
    }

    /** The same light without fall-off brings its whole intensity at any distance. */
    @Test
    void withoutAttenuationAPointLightBringsItsIntensity() {
        PointLight light = new PointLight(new Vec3(30, 60, 57), Rgb.gray(0.8));
        double[] c = trace(scene(0, List.of(light), List.of(wall())), new Vec3(0, 0, 5), new Vec3(0, 0, -3));
        Vec3 l = new Vec3(30, 60, 60).normalized(), h = l.plus(Vec3.Z).normalized();
        double f = (0.6 * l.z() + 0.3 * Math.pow(h.z(), 8)) * 0.8;
        assertThat(c[0]).isCloseTo(f * 0.9, within(EPS));
    }

    /**
     * Shadow rays stop at the light: a sphere beyond the light, on the line from the point through
     * it, casts no shadow; the same sphere between them does.
     */
    @Test
    void aPointLightsShadowRayStopsAtTheLight() {
        PointLight light = new PointLight(new Vec3(0, 0, -1), Rgb.WHITE);
        SceneObject beyond = new SceneObject("sphere", new Sphere(new Vec3(0, 0, 1), 0.5), Material.DEFAULT);
        SceneObject between = new SceneObject("sphere", new Sphere(new Vec3(0, 0, -2), 0.5), Material.DEFAULT);
        // seen from below the axis so that the camera ray misses the spheres
        Vec3 eye = new Vec3(0, -3, 0), p = new Vec3(0, 0, -3);
        double lit = trace(scene(0.1, List.of(light), List.of(wall(), beyond)), eye, p)[0];
        double dark = trace(scene(0.1, List.of(light), List.of(wall(), between)), eye, p)[0];
        Vec3 d = p.minus(eye).normalized(), h = Vec3.Z.minus(d).normalized();
        assertThat(lit).isCloseTo((0.6 * 0.1 + 0.6 + 0.3 * Math.pow(h.z(), 8)) * 0.9, within(EPS));
        assertThat(dark).isCloseTo(0.6 * 0.1 * 0.9, within(EPS));
    }

    /**
     * A spot at the origin looking down -z at the wall, radius 10, falloff 20: the point on the
     * axis gets I, a point 15 degrees off the axis s^2 (3 - 2 s) I, a point 25 degrees off nothing.
     */
    @Test
    void aSpotLightsConeOnAWall() {
        SpotLight spot = new SpotLight(Vec3.ZERO, new Vec3(0, 0, -3), 10, 20, Rgb.WHITE, Attenuation.NONE);
        WhittedMaterial matte = new WhittedMaterial(Rgb.WHITE, 1, 0, 1);
        SceneObject w = new SceneObject("plane", new Plane(new Vec3(0, 0, -3), Vec3.Z), matte);
        Scene s = scene(0, List.of(spot), List.of(w));
        Vec3 eye = new Vec3(0, 0, 5);
        assertThat(trace(s, eye, new Vec3(0, 0, -3))[0]).isCloseTo(1, within(EPS));
        double t15 = Math.toRadians(15);
        Vec3 p15 = new Vec3(3 * Math.tan(t15), 0, -3);
        double c10 = Math.cos(Math.toRadians(10)), c20 = Math.cos(Math.toRadians(20));
        double sf = (Math.cos(t15) - c20) / (c10 - c20), factor = sf * sf * (3 - 2 * sf);
        // N.L at that point is cos 15
        assertThat(trace(s, eye, p15)[0]).isCloseTo(factor * Math.cos(t15), within(1e-12));
        Vec3 p25 = new Vec3(3 * Math.tan(Math.toRadians(25)), 0, -3);
        assertThat(trace(s, eye, p25)[0]).isZero();
        ShadingTrace t = new Tracer(new PreparedScene(s)).explain(new Ray(eye, p25.minus(eye).normalized()));
        assertThat(t.bounces().get(0).lights()).singleElement()
                .satisfies(l -> assertThat(l.visibility()).isEqualTo(Visibility.NOT_REACHED));
    }

    /**
     * An area light of 2 x 1 cells, centres (-0.5, 4, 0) and (0.5, 4, 0), over the floor y = 0; a
     * small sphere (radius 0.1) at (0.25, 2, 0) hides the right cell from the origin and leaves the
     * left one (whose ray passes 0.5 from the sphere's centre, at y = 2). At the origin only the
     * left cell counts: kd Ia C + kd (N.L_0) (I / 2) C with N.L_0 = 4 / sqrt(16.25); 3 to the side
     * both cells count, each with its own L.
     */
    @Test
    void anAreaLightsPenumbraValueAtAKnownPoint() {
        AreaLight area = new AreaLight(new Vec3(0, 4, 0), new Vec3(2, 0, 0), new Vec3(0, 0, 0.5), 2, 1, Rgb.WHITE,
                Attenuation.NONE, false);
        WhittedMaterial floor = new WhittedMaterial(C, 0.8, 0, 1);
        List<SceneObject> objects = List.of(new SceneObject("plane", new Plane(Vec3.ZERO, Vec3.Y), floor),
                new SceneObject("sphere", new Sphere(new Vec3(0.25, 2, 0), 0.1), Material.DEFAULT));
        Scene s = scene(0.1, List.of(area), objects);
        Vec3 eye = new Vec3(0, 1, 5);
        double[] penumbra = trace(s, eye, Vec3.ZERO);
        double expected = 0.8 * 0.1 + 0.8 * (4 / Math.sqrt(16.25)) * 0.5;
        assertThat(penumbra[0]).isCloseTo(expected * 0.9, within(EPS));
        assertThat(penumbra[2]).isCloseTo(expected * 0.3, within(EPS));
        // the point (3, 0, 0): cells 3.5 and 2.5 away along x, both visible
        double[] lit = trace(s, new Vec3(3, 1, 5), new Vec3(3, 0, 0));
        double both = 0.8 * 0.1 + 0.8 * 0.5 * (4 / Math.sqrt(3.5 * 3.5 + 16) + 4 / Math.sqrt(2.5 * 2.5 + 16));
        assertThat(lit[0]).isCloseTo(both * 0.9, within(EPS));
        ShadingTrace t = new Tracer(new PreparedScene(s)).explain(new Ray(eye, Vec3.ZERO.minus(eye).normalized()));
        assertThat(t.bounces().get(0).lights()).extracting(ShadingTrace.LightTerm::visibility)
                .containsExactly(Visibility.VISIBLE, Visibility.SHADOWED);
        assertThat(t.sum()).isEqualTo(t.color());
    }
}
