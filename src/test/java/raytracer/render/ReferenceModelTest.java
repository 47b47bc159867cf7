package raytracer.render;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import raytracer.geometry.Plane;
import raytracer.geometry.Shape;
import raytracer.geometry.Sphere;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.scene.Camera;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.DirectionalLight;
import raytracer.shading.Material;
import raytracer.shading.WhittedMaterial;

/**
 * Pixels whose value is worked out by hand from the formula of the reference model, compared with
 * what the renderer computes.
 */
class ReferenceModelTest {

    private static final double EPS = 1e-12;
    private static final Camera CAMERA = Camera.reference(5, 60);

    private static SceneObject object(Shape shape, Material m) {
        return new SceneObject("test", shape, m);
    }

    private static Scene scene(int size, int depth, Rgb ambient, Rgb background, List<DirectionalLight> lights,
                               List<SceneObject> objects) {
        return new Scene(RenderSettings.DEFAULT.withSize(size, size).withDepth(depth), CAMERA, ambient, background,
                lights, objects);
    }

    private static double[] centrePixel(Scene scene) {
        Framebuffer fb = Renderer.render(scene, 2).framebuffer();
        int c = fb.width() / 2;
        return new double[] {fb.get(c, c, 0), fb.get(c, c, 1), fb.get(c, c, 2)};
    }

    @Test
    void sphereLitHeadOnHasAmbientPlusDiffusePlusSpecular() {
        // Centre pixel of an 11x11 image: its centre is x = y = 0, so the ray is (0,0,5) -> -z,
        // it hits the unit sphere at (0,0,1) with N = (0,0,1). Light toward +z: N.L = 1,
        // H = normalize(L - dir) = (0,0,1), N.H = 1. C_r = (kd Ia + kd + ks) C = (0.1 + 0.5 + 0.3) C.
        Material m = new WhittedMaterial(new Rgb(0.8, 0.6, 0.4), 0.5, 0.3, 10);
        Scene s = scene(11, 0, Rgb.gray(0.2), Rgb.BLACK,
                List.of(new DirectionalLight(new Vec3(0, 0, 1), Rgb.WHITE)),
                List.of(object(new Sphere(Vec3.ZERO, 1), m)));
        double[] c = centrePixel(s);
        assertEquals(0.9 * 0.8, c[0], EPS);
        assertEquals(0.9 * 0.6, c[1], EPS);
        assertEquals(0.9 * 0.4, c[2], EPS);
        Framebuffer fb = Renderer.render(s, 1).framebuffer();
        // 8-bit: round(255 * 0.72) = 184, round(255 * 0.54) = 138, round(255 * 0.36) = 92
        assertEquals(184 << 16 | 138 << 8 | 92, fb.rgb8(5, 5));
    }

    @Test
    void pointInShadowGetsOnlyTheAmbientTerm() {
        // A wall z = -3 facing the camera; the centre ray hits it at (0,0,-3). The light comes from
        // L = normalize(1,0,1); a small sphere sits on the shadow ray, off the camera ray.
        Vec3 l = new Vec3(1, 0, 1).normalized();
        Material wall = new WhittedMaterial(new Rgb(0.9, 0.5, 0.25), 0.7, 0.2, 5);
        Vec3 blocker = new Vec3(0, 0, -3).plus(l.times(2));
        DirectionalLight light = new DirectionalLight(l, new Rgb(1, 0.8, 0.6));
        Rgb ambient = new Rgb(0.1, 0.2, 0.3);
        Scene shadowed = scene(11, 5, ambient, Rgb.BLACK, List.of(light), List.of(
                object(new Plane(new Vec3(0, 0, -3), Vec3.Z), wall),
                object(new Sphere(blocker, 0.5), Material.DEFAULT)));
        double[] c = centrePixel(shadowed);
        // kd Ia C only; the reflection of the wall goes back along +z and sees black.
        assertEquals(0.7 * 0.1 * 0.9, c[0], EPS);
        assertEquals(0.7 * 0.2 * 0.5, c[1], EPS);
        assertEquals(0.7 * 0.3 * 0.25, c[2], EPS);

        // Without the blocker the light is visible: + kd (N.L) I C + ks (N.H)^n I C.
        Scene lit = scene(11, 5, ambient, Rgb.BLACK, List.of(light),
                List.of(object(new Plane(new Vec3(0, 0, -3), Vec3.Z), wall)));
        double nl = l.z(); // N = (0,0,1)
        Vec3 h = l.minus(new Vec3(0, 0, -1)).normalized();
        double spec = Math.pow(h.z(), 5);
        double[] d = centrePixel(lit);
        assertEquals(0.7 * 0.1 * 0.9 + (0.7 * nl + 0.2 * spec) * 1.0 * 0.9, d[0], EPS);
        assertEquals(0.7 * 0.2 * 0.5 + (0.7 * nl + 0.2 * spec) * 0.8 * 0.5, d[1], EPS);
        assertEquals(0.7 * 0.3 * 0.25 + (0.7 * nl + 0.2 * spec) * 0.6 * 0.25, d[2], EPS);
    }

    @Test
    void lightBehindTheSurfaceContributesNothing() {
        Material m = new WhittedMaterial(Rgb.WHITE, 0.6, 0.4, 3);
        Scene s = scene(11, 0, Rgb.gray(0.5), Rgb.BLACK,
                List.of(new DirectionalLight(new Vec3(0, 0, -1), Rgb.WHITE)),
                List.of(object(new Sphere(Vec3.ZERO, 1), m)));
        double[] c = centrePixel(s);
        assertEquals(0.6 * 0.5, c[0], EPS);
    }

    /**
     * Two facing mirrors: the wall A at z = 0 faces the camera, the wall B at z = 10 stands behind
     * it. Lit by the ambient term only, the centre ray bounces between them; depth k adds exactly
     * the k-th term of L_A + w_A L_B + w_A w_B L_A + ..., where L = kd Ia C and w = ks C.
     */
    @ParameterizedTest
    @ValueSource(ints = {0, 1, 2, 3, 4, 5})
    void eachReflectionLevelAddsExactlyItsTerm(int depth) {
        Rgb ia = new Rgb(0.5, 0.4, 0.3);
        Material a = new WhittedMaterial(new Rgb(0.9, 0.8, 0.7), 0.4, 0.6, 1);
        Material b = new WhittedMaterial(new Rgb(0.3, 0.6, 0.9), 0.5, 0.5, 1);
        List<SceneObject> walls = List.of(
                object(new Plane(Vec3.ZERO, Vec3.Z), a),
                object(new Plane(new Vec3(0, 0, 10), Vec3.Z.negate()), b));
        double[] got = centrePixel(scene(11, depth, ia, Rgb.BLACK, List.of(), walls));
        double[] prev = depth == 0 ? new double[3] : centrePixel(scene(11, depth - 1, ia, Rgb.BLACK, List.of(), walls));
        double[] ca = {0.9, 0.8, 0.7}, cb = {0.3, 0.6, 0.9}, i = {0.5, 0.4, 0.3};
        for (int ch = 0; ch < 3; ch++) {
            double weight = 1, sum = 0, term = 0;
            for (int k = 0; k <= depth; k++) {
                boolean onA = k % 2 == 0;
                double kd = onA ? 0.4 : 0.5, ks = onA ? 0.6 : 0.5, c = onA ? ca[ch] : cb[ch];
                term = weight * kd * i[ch] * c;
                sum += term;
                weight *= ks * c;
            }
            assertEquals(sum, got[ch], EPS, "channel " + ch);
            assertEquals(term, got[ch] - prev[ch], EPS, "the term that level " + depth + " adds, channel " + ch);
        }
    }

    @Test
    void missedRaysSeeTheBackgroundAndReflectionsOfItAreWeightedByKsC() {
        Material mirror = new WhittedMaterial(new Rgb(0.5, 1, 0.25), 0, 0.8, 1);
        Rgb bg = new Rgb(0.2, 0.4, 0.6);
        Scene s = scene(11, 1, Rgb.BLACK, bg, List.of(), List.of(object(new Plane(Vec3.ZERO, Vec3.Z), mirror)));
        double[] c = centrePixel(s);
        assertEquals(0.8 * 0.5 * 0.2, c[0], EPS);
        assertEquals(0.8 * 1 * 0.4, c[1], EPS);
        assertEquals(0.8 * 0.25 * 0.6, c[2], EPS);
        Framebuffer fb = Renderer.render(scene(11, 1, Rgb.BLACK, bg, List.of(), List.of()), 1).framebuffer();
        assertEquals(bg.r(), fb.get(0, 0, 0), 0);
    }

    @Test
    void onlyTheFinalValueIsClamped() {
        // Two lights of intensity 1 head-on on a white diffuse sphere: kd * 2 = 1.6, kept unclamped in
        // the framebuffer and clamped to 255 in the 8-bit image.
        Material m = new WhittedMaterial(Rgb.WHITE, 0.8, 0, 1);
        Scene s = scene(11, 0, Rgb.BLACK, Rgb.BLACK,
                List.of(new DirectionalLight(Vec3.Z, Rgb.WHITE), new DirectionalLight(Vec3.Z, Rgb.WHITE)),
                List.of(object(new Sphere(Vec3.ZERO, 1), m)));
        Framebuffer fb = Renderer.render(s, 1).framebuffer();
        assertEquals(1.6, fb.get(5, 5, 0), EPS);
        assertEquals(0xFFFFFF, fb.rgb8(5, 5));
    }

    @Test
    void pixelCentresFollowTheModelsConvention() {
        // W = 4, H = 2, d = 5, fov 90: l = 10, pixel (0, 0) has its centre at x = -5 + 0.5 * 2.5,
        // y = (1 - 0.5) * 2.5.
        PrimaryRays rays = new PrimaryRays(Camera.reference(5, 90), 4, 2);
        var ray = rays.through(0.5, 0.5);
        Vec3 expected = new Vec3(-5 + 1.25, 1.25, -5).normalized();
        assertEquals(expected.x(), ray.dx, EPS);
        assertEquals(expected.y(), ray.dy, EPS);
        assertEquals(expected.z(), ray.dz, EPS);
        assertEquals(5, ray.oz, 0);
    }

    @Test
    void quantisationRoundsToNearest() {
        assertEquals(0, Framebuffer.toByte(-0.3));
        assertEquals(0, Framebuffer.toByte(Double.NaN));
        assertEquals(128, Framebuffer.toByte(0.5)); // 127.5 rounds up
        assertEquals(1, Framebuffer.toByte(1.4 / 255));
        assertEquals(2, Framebuffer.toByte(1.6 / 255));
        assertEquals(0, Framebuffer.toByte(0.49 / 255));
        assertEquals(255, Framebuffer.toByte(7));
    }

    @Test
    void quantisationRoundsHalfUpAtEveryStepToTheLastBit() {
        // round(255 v) of the double 255 v, half up, worked out in exact decimal arithmetic, at the
        // 64 doubles around every half step (k + 0.5) / 255, and at the 32 around the v whose 255 v
        // is nearest the largest double below one half (0.49999999999999994, whose sum with 0.5
        // rounds to 1).
        int checked = 0;
        for (int k = 0; k <= 255; k++) {
            double v = (k + 0.5) / 255;
            for (int i = 0; i < 32; i++) {
                v = Math.nextDown(v);
            }
            for (int i = 0; i < 64; i++, v = Math.nextUp(v)) {
                double x = 255 * v;
                int expected = v <= 0 ? 0 : v >= 1 ? 255
                        : new java.math.BigDecimal(x).setScale(0, java.math.RoundingMode.HALF_UP).intValueExact();
                assertEquals(expected, Framebuffer.toByte(v), "v = " + v + ", 255 v = " + x);
                checked++;
            }
        }
        double v = Math.nextDown(0.5) / 255;
        for (int i = 0; i < 16; i++) {
            v = Math.nextDown(v);
        }
        for (int i = 0; i < 32; i++, v = Math.nextUp(v)) {
            double x = 255 * v;
            int expected = new java.math.BigDecimal(x).setScale(0, java.math.RoundingMode.HALF_UP).intValueExact();
            assertEquals(expected, Framebuffer.toByte(v), "v = " + v + ", 255 v = " + x);
        }
        assertEquals(256 * 64, checked);
    }
}
