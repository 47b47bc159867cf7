package raytracer.shading;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import raytracer.math.Rgb;
import raytracer.math.Vec3;

/** What each kind of light says arrives at a point, against values worked out by hand. */
class LightsTest {

    private static final double EPS = 1e-14;

    private static LightSample at(Light l, double x, double y, double z, int sample) {
        LightSample s = new LightSample();
        assertThat(l.illuminate(x, y, z, sample, 0, s)).isTrue();
        return s;
    }

    @Test
    void aDirectionalLightIsTheSameEverywhereAtInfiniteDistance() {
        DirectionalLight l = new DirectionalLight(new Vec3(0, 3, 4), new Rgb(0.5, 0.25, 1));
        for (double[] p : new double[][] {{0, 0, 0}, {1e6, -3, 2}}) {
            LightSample s = at(l, p[0], p[1], p[2], 0);
            assertThat(new double[] {s.dx, s.dy, s.dz}).containsExactly(0, 0.6, 0.8);
            assertThat(s.distance).isEqualTo(Double.POSITIVE_INFINITY);
            assertThat(new double[] {s.r, s.g, s.b}).containsExactly(0.5, 0.25, 1);
        }
        assertThat(l.fixedDirection()).isTrue();
        assertThat(l.maxArriving()).isEqualTo(l.intensity());
    }

    /**
     * The example of docs/scene-language.md, {@code position <0, 5, 2>  intensity 1  attenuation <1, 0, 0.05>}, seen
     * from (0, 1, -1): the light is (0, 4, 3) away, r = 5, L = (0, 0.8, 0.6), and
     * I / (1 + 0.05 * 25) = 1 / 2.25.
     */
    @Test
    void aPointLightFallsOffAsOneOverTheAttenuationPolynomial() {
        PointLight l = new PointLight(new Vec3(0, 5, 2), Rgb.WHITE, new Attenuation(1, 0, 0.05));
        LightSample s = at(l, 0, 1, -1, 0);
        assertThat(s.distance).isCloseTo(5, within(EPS));
        assertThat(s.dx).isCloseTo(0, within(EPS));
        assertThat(s.dy).isCloseTo(0.8, within(EPS));
        assertThat(s.dz).isCloseTo(0.6, within(EPS));
        assertThat(s.r).isCloseTo(1 / 2.25, within(EPS));
        // linear: 0.5 + 0.1 * 5 = 1; quadratic only: 0.04 * 25 = 1
        assertThat(at(new PointLight(new Vec3(0, 5, 2), Rgb.gray(0.8), new Attenuation(0.5, 0.1, 0)), 0, 1, -1, 0).g)
                .isCloseTo(0.8, within(EPS));
        assertThat(at(new PointLight(new Vec3(0, 5, 2), Rgb.gray(0.8), new Attenuation(0, 0, 0.04)), 0, 1, -1, 0).b)
                .isCloseTo(0.8, within(EPS));
        // no attenuation (the default): the intensity itself, exactly, at any distance
        LightSample far = at(new PointLight(new Vec3(0, 5, 2), new Rgb(0.8, 0.3, 0.1)), 100, -7, 3, 0);
        assertThat(new double[] {far.r, far.g, far.b}).containsExactly(0.8, 0.3, 0.1);
        // the bound the cutoff uses: I / c
        assertThat(l.maxArriving()).isEqualTo(Rgb.WHITE);
        assertThat(new PointLight(Vec3.ZERO, Rgb.gray(0.5), new Attenuation(0.25, 1, 0)).maxArriving())
                .isEqualTo(Rgb.gray(2));
        assertThat(new PointLight(Vec3.ZERO, Rgb.WHITE, new Attenuation(0, 1, 0)).maxArriving().r())
                .isEqualTo(Double.POSITIVE_INFINITY);
    }

    @Test
    void nothingArrivesAtTheLightsOwnPosition() {
        assertThat(new PointLight(new Vec3(1, 2, 3), Rgb.WHITE).illuminate(1, 2, 3, 0, 0, new LightSample())).isFalse();
    }

    /**
     * A spot at (0, 5, 0) looking straight down, radius 15, falloff 25 degrees; a point of the
     * floor y = 0 at x = 5 tan(θ) is θ from the axis. Inside the inner cone the factor is 1, on
     * it 1, half-way in cosine between the cones s = 1/2 gives 1/4 (3 - 1) = 1/2, on the outer
     * cone 0, beyond it nothing arrives.
     */
    @Test
    void theSpotFactorInsideAtAndBeyondEachCone() {
        SpotLight spot = new SpotLight(new Vec3(0, 5, 0), Vec3.ZERO, 15, 25, Rgb.gray(0.8), Attenuation.NONE);
        double c15 = Math.cos(Math.toRadians(15)), c25 = Math.cos(Math.toRadians(25));
        assertThat(factorAt(spot, 0)).isEqualTo(1);
        assertThat(factorAt(spot, 10)).isEqualTo(1);
        assertThat(factorAt(spot, 15)).isCloseTo(1, within(1e-12));
        assertThat(factorAt(spot, 14.999)).isEqualTo(1);
        // between: θ with cos θ half-way between the cones' cosines
        double half = Math.toDegrees(Math.acos((c15 + c25) / 2));
        assertThat(factorAt(spot, half)).isCloseTo(0.5, within(1e-12));
        // θ = 20 degrees: s = (cos 20 - cos 25) / (cos 15 - cos 25), factor s^2 (3 - 2 s)
        double s = (Math.cos(Math.toRadians(20)) - c25) / (c15 - c25);
        assertThat(factorAt(spot, 20)).isCloseTo(s * s * (3 - 2 * s), within(1e-12));
        assertThat(factorAt(spot, 25)).isCloseTo(0, within(1e-12));
        assertThat(factorAt(spot, 25.001)).isZero();
        assertThat(factorAt(spot, 60)).isZero();
        LightSample out = new LightSample();
        assertThat(spot.illuminate(5 * Math.tan(Math.toRadians(30)), 0, 0, 0, 0, out)).isFalse();
        // what arrives inside: I times the factor (no attenuation), toward the spot
        LightSample in = at(spot, 5 * Math.tan(Math.toRadians(20)), 0, 0, 0);
        assertThat(in.r).isCloseTo(0.8 * s * s * (3 - 2 * s), within(1e-12));
        assertThat(in.distance).isCloseTo(5 / Math.cos(Math.toRadians(20)), within(1e-12));
        // a sharp edge: radius = falloff
        SpotLight sharp = new SpotLight(new Vec3(0, 5, 0), Vec3.ZERO, 20, 20, Rgb.WHITE, Attenuation.NONE);
        assertThat(factorAt(sharp, 19.99)).isEqualTo(1);
        assertThat(factorAt(sharp, 20.01)).isZero();
    }

    private static double factorAt(SpotLight spot, double degrees) {
        double x = 5 * Math.tan(Math.toRadians(degrees));
        Vec3 d = new Vec3(x, -5, 0).normalized();
        return spot.factor(d.x(), d.y(), d.z());
    }

    /**
     * The area light of docs/scene-language.md, {@code position <0, 6, -2>  u <2, 0, 0>  v <0, 0, 2>  samples 2}:
     * four cells of 1 x 1, centred at x = -0.5, 0.5 and z = -2.5, -1.5, each a point light of I / 4.
     */
    @Test
    void anAreaLightIsAGridOfPointLightsAtTheCellCentres() {
        AreaLight l = new AreaLight(new Vec3(0, 6, -2), new Vec3(2, 0, 0), new Vec3(0, 0, 2), 2, 2, Rgb.gray(0.8),
                Attenuation.NONE, false);
        assertThat(l.samples()).isEqualTo(4);
        assertThat(l.samplePosition(0, 0)).isEqualTo(new Vec3(-0.5, 6, -2.5));
        assertThat(l.samplePosition(1, 0)).isEqualTo(new Vec3(0.5, 6, -2.5));
        assertThat(l.samplePosition(2, 0)).isEqualTo(new Vec3(-0.5, 6, -1.5));
        assertThat(l.samplePosition(3, 0)).isEqualTo(new Vec3(0.5, 6, -1.5));
        // seen from (0.5, 0, -1.5): sample 3 is straight above, 6 away, with 0.8 / 4
        LightSample s = at(l, 0.5, 0, -1.5, 3);
        assertThat(new double[] {s.dx, s.dy, s.dz}).containsExactly(0, 1, 0);
        assertThat(s.distance).isEqualTo(6);
        assertThat(s.r).isEqualTo(0.2);
        assertThat(l.maxArriving().r()).isCloseTo(0.8, within(EPS));
    }

    @Test
    void aJitteredAreaLightMovesEachSampleWithinItsCellByTheSeed() {
        AreaLight l = new AreaLight(new Vec3(0, 6, -2), new Vec3(2, 0, 0), new Vec3(0, 0, 2), 2, 2, Rgb.WHITE,
                Attenuation.NONE, true);
        for (long seed = 0; seed < 200; seed++) {
            for (int smp = 0; smp < 4; smp++) {
                Vec3 p = l.samplePosition(smp, seed);
                double x0 = smp % 2 == 0 ? -1 : 0, z0 = smp < 2 ? -3 : -2;
                assertThat(p.x()).isBetween(x0, x0 + 1);
                assertThat(p.z()).isBetween(z0, z0 + 1);
                assertThat(p.y()).isEqualTo(6);
                assertThat(l.samplePosition(smp, seed)).isEqualTo(p); // the same seed, the same place
            }
        }
        assertThat(l.samplePosition(0, 1)).isNotEqualTo(l.samplePosition(0, 2));
    }

    @Test
    void badLightsAreRefused() {
        assertThatThrownBy(() -> new Attenuation(-1, 0, 0)).hasMessageContaining("non-negative");
        assertThatThrownBy(() -> new Attenuation(0, 0, 0)).hasMessageContaining("all zero");
        assertThatThrownBy(() -> new PointLight(Vec3.ZERO, Rgb.gray(1.5))).hasMessageContaining("[0, 1]");
        assertThatThrownBy(() -> new SpotLight(Vec3.ZERO, Vec3.ZERO, 10, 20, Rgb.WHITE, Attenuation.NONE))
                .hasMessageContaining("look_at");
        assertThatThrownBy(() -> new SpotLight(Vec3.ZERO, Vec3.Y, 30, 20, Rgb.WHITE, Attenuation.NONE))
                .hasMessageContaining("radius <= falloff");
        assertThatThrownBy(() -> new SpotLight(Vec3.ZERO, Vec3.Y, 10, 90, Rgb.WHITE, Attenuation.NONE))
                .hasMessageContaining("< 90");
        assertThatThrownBy(() -> new SpotLight(Vec3.ZERO, Vec3.Y, 0, 20, Rgb.WHITE, Attenuation.NONE))
                .hasMessageContaining("0 < radius");
        assertThatThrownBy(() -> new AreaLight(Vec3.ZERO, Vec3.X, Vec3.X.times(2), 2, 2, Rgb.WHITE, Attenuation.NONE,
                false)).hasMessageContaining("parallel");
        assertThatThrownBy(() -> new AreaLight(Vec3.ZERO, Vec3.ZERO, Vec3.Y, 2, 2, Rgb.WHITE, Attenuation.NONE, false))
                .hasMessageContaining("zero");
        assertThatThrownBy(() -> new AreaLight(Vec3.ZERO, Vec3.X, Vec3.Y, 0, 2, Rgb.WHITE, Attenuation.NONE, false))
                .hasMessageContaining("samples");
    }

    /** The material's secondary weights: Snell's law, total internal reflection and Fresnel, by hand. */
    @Test
    void aTransparentMaterialSplitsItsWeightsAsTheFormulasSay() {
        WhittedMaterial glass = new WhittedMaterial(new Rgb(1, 0.5, 0.25), 0, 0.1, 50, 0.8, 1.5);
        Scatter s = new Scatter();
        // entering head-on: eta = 1 / 1.5, cos_t = 1
        glass.scatter(1, true, s);
        assertThat(s.eta).isEqualTo(1 / 1.5);
        assertThat(s.cosT).isEqualTo(1);
        assertThat(s.totalInternalReflection).isFalse();
        assertThat(new double[] {s.reflectR, s.reflectG, s.reflectB}).containsExactly(0.1, 0.05, 0.025);
        assertThat(new double[] {s.refractR, s.refractG, s.refractB}).containsExactly(0.8, 0.4, 0.2);
        // leaving at 60 degrees: k = 1 - 2.25 (1 - 1/4) < 0, total internal reflection: (ks + kt) C
        glass.scatter(0.5, false, s);
        assertThat(s.totalInternalReflection).isTrue();
        assertThat(s.reflectR).isCloseTo(0.9, within(EPS));
        assertThat(s.refractR).isZero();
        // leaving at 30 degrees: k = 1 - 2.25 / 4 = 0.4375
        glass.scatter(Math.sqrt(3) / 2, false, s);
        assertThat(s.totalInternalReflection).isFalse();
        assertThat(s.cosT).isCloseTo(Math.sqrt(0.4375), within(EPS));
        // Schlick at normal incidence: R0 = (0.5 / 2.5)^2 = 0.04
        WhittedMaterial schlick = new WhittedMaterial(Rgb.WHITE, 0, 0.1, 50, 0.8, 1.5, Fresnel.SCHLICK);
        schlick.scatter(1, true, s);
        assertThat(s.reflectR).isCloseTo(0.1 + 0.8 * 0.04, within(EPS));
        assertThat(s.refractR).isCloseTo(0.8 * 0.96, within(EPS));
        // the exact dielectric at normal incidence is R0 as well
        WhittedMaterial exact = new WhittedMaterial(Rgb.WHITE, 0, 0, 50, 1, 1.5, Fresnel.EXACT);
        exact.scatter(1, true, s);
        assertThat(s.reflectR).isCloseTo(0.04, within(EPS));
        // and at 60 degrees entering: r_s, r_p from Snell's law worked out here
        double ci = 0.5, si = Math.sqrt(0.75), st = si / 1.5, ct = Math.sqrt(1 - st * st);
        double rs = (ci - 1.5 * ct) / (ci + 1.5 * ct), rp = (1.5 * ci - ct) / (1.5 * ci + ct);
        exact.scatter(ci, true, s);
        assertThat(s.reflectR).isCloseTo((rs * rs + rp * rp) / 2, within(1e-14));
        assertThat(s.refractR + s.reflectR).isCloseTo(1, within(EPS));
        // the bounds: (ks + kt) C
        assertThat(glass.secondaryBound(0)).isCloseTo(0.9, within(EPS));
        assertThat(glass.secondaryBound(2)).isCloseTo(0.225, within(EPS));
        assertThat(glass.transmittance()).isEqualTo(new Rgb(0.8, 0.4, 0.2));
    }

    @Test
    void badMaterialsAreRefused() {
        assertThatThrownBy(() -> new WhittedMaterial(Rgb.WHITE, 1, 0, 1, 1.5, 1)).hasMessageContaining("kt");
        assertThatThrownBy(() -> new WhittedMaterial(Rgb.WHITE, 1, 0, 1, 0.5, 0)).hasMessageContaining("ior");
        assertThatThrownBy(() -> new WhittedMaterial(Rgb.WHITE, 1, 0, 1, 0.5, Double.NaN)).hasMessageContaining("ior");
    }
}
