package raytracer.lang;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assertions.assertAll;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static raytracer.lang.SceneSources.errors;
import static raytracer.lang.SceneSources.parse;
import static raytracer.lang.SceneSources.positioned;

import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.scene.Scene;
import raytracer.shading.AreaLight;
import raytracer.shading.Attenuation;
import raytracer.shading.Fresnel;
import raytracer.shading.PointLight;
import raytracer.shading.SpotLight;
import raytracer.shading.WhittedMaterial;

/** The statements of point, spot and area lights and the fields of transparent materials: what they build, and every error at its place. */
class LightAndGlassStatementsTest {

    @Test
    void theDocumentedExamplesBuildWhatTheySay() throws Exception {
        Scene s = parse("""
                light point { position <0, 5, 2>  intensity 0.8 }
                light point { position <0, 5, 2>  intensity 1  attenuation <1, 0, 0.05> }
                light spot  { position <0, 5, 0>  look_at <0, 0, -3>  radius 15  falloff 25  intensity 1 }
                light area  { position <0, 6, -2>  u <2, 0, 0>  v <0, 0, 2>  samples 4  intensity 1 }
                light area  { position <0, 6, -2>  u <2, 0, 0>  v <0, 0, 2>  samples <3, 2>  jitter "on" }
                material glass { color rgb(1, 1, 1)  kd 0  ks 0.1  n 200  kt 0.9  ior 1.5 }
                material water { kt 0.8  ior 1.33  fresnel "schlick" }
                sphere { center <0, 0, -3>  radius 1  material glass }
                sphere { center <0, 0, -3>  radius 1  material water }
                sphere { center <0, 0, -3>  radius 1 }
                """);
        assertThat(s.lights()).hasSize(5);
        assertThat(s.lights().get(0)).isEqualTo(new PointLight(new Vec3(0, 5, 2), Rgb.gray(0.8), Attenuation.NONE));
        assertThat(s.lights().get(1)).isEqualTo(new PointLight(new Vec3(0, 5, 2), Rgb.WHITE, new Attenuation(1, 0, 0.05)));
        assertThat(s.lights().get(2)).isEqualTo(new SpotLight(new Vec3(0, 5, 0), new Vec3(0, 0, -3), 15, 25, Rgb.WHITE,
                Attenuation.NONE));
        AreaLight a = (AreaLight) s.lights().get(3);
        assertThat(a).isEqualTo(new AreaLight(new Vec3(0, 6, -2), new Vec3(2, 0, 0), new Vec3(0, 0, 2), 4, 4, Rgb.WHITE,
                Attenuation.NONE, false));
        AreaLight b = (AreaLight) s.lights().get(4);
        assertThat(new int[] {b.nu(), b.nv()}).containsExactly(3, 2);
        assertThat(b.jitter()).isTrue();
        assertThat(s.objects().get(0).material()).isEqualTo(new WhittedMaterial(Rgb.WHITE, 0, 0.1, 200, 0.9, 1.5));
        assertThat(s.objects().get(1).material())
                .isEqualTo(new WhittedMaterial(Rgb.WHITE, 1, 0, 1, 0.8, 1.33, Fresnel.SCHLICK));
        // the defaults: opaque, index 1, no Fresnel
        assertThat(s.objects().get(2).material()).isEqualTo(WhittedMaterial.DEFAULT);
        assertThat(WhittedMaterial.DEFAULT.kt()).isZero();
        assertThat(WhittedMaterial.DEFAULT.ior()).isEqualTo(1);
    }

    @Test
    void theSpotsConesDefaultToThirtyAndFortyFiveDegrees() throws Exception {
        SpotLight l = (SpotLight) parse("light spot { position <0, 5, 0> }").lights().get(0);
        assertThat(l.radius()).isEqualTo(30);
        assertThat(l.falloff()).isEqualTo(45);
        assertThat(l.lookAt()).isEqualTo(Vec3.ZERO);
    }

    /** Asserts that the source has exactly one error, at the marked text, with this message. */
    private static void assertOneError(String marked, String message) {
        MarkedSource m = MarkedSource.of(marked);
        List<SceneError> errors = errors(m.text());
        assertEquals(1, errors.size(), () -> "expected one error, got:\n" + new SceneException(errors).getMessage());
        SceneError e = errors.get(0);
        assertAll(
                () -> assertEquals(message, e.message()),
                () -> assertEquals(SceneSources.FILE, e.file()),
                () -> assertEquals(m.line(), e.line(), "line"),
                () -> assertEquals(m.column(), e.column(), "column"),
                () -> assertEquals(m.length(), e.length(), "length of the underline"));
    }

    private static Arguments error(String marked, String message) {
        return Arguments.of(marked, message);
    }

    private static final String P = "light point { position <0, 5, 0> ";
    private static final String SPOT = "light spot { position <0, 5, 0> ";
    private static final String AREA = "light area { position <0, 6, 0>  u <2, 0, 0> ";
    private static final String M = "material glass { ";

    @ParameterizedTest(name = "{1}")
    @MethodSource
    void eachMistakeIsOneErrorAtItsPlace(String marked, String message) {
        assertOneError(marked, message);
    }

    static Stream<Arguments> eachMistakeIsOneErrorAtItsPlace() {
        String angle = " must lie strictly between 0 and 90 degrees, found ";
        return Stream.of(
                // missing fields
                error("[[light]] point { intensity 1 }", "missing field 'position' in light point"),
                error("[[light]] spot { look_at <0, 0, 0> }", "missing field 'position' in light spot"),
                error("[[light]] area { u <1, 0, 0>  v <0, 0, 1> }", "missing field 'position' in light area"),
                error("[[light]] area { position <0, 6, 0>  v <0, 0, 1> }", "missing field 'u' in light area"),
                error("[[light]] area { position <0, 6, 0>  u <1, 0, 0> }", "missing field 'v' in light area"),
                // point
                error(P + "intensity [[1.5]] }", "intensity must lie in [0, 1], found 1.5"),
                error(P + "[[direction]] <0, 1, 0> }",
                        "unknown field 'direction' in light point (its fields are position, intensity and attenuation)"),
                error("light point { position [[<0, 5>]] }", "position must be a vector <x, y, z>, found a pair <u, v>"),
                error(P + "attenuation [[<1, -0.1, 0>]] }", "attenuation must not be negative: its coefficients <c, l, q>"
                        + " divide the intensity by c + l r + q r^2"),
                error(P + "attenuation [[<0, 0, 0>]] }",
                        "attenuation must not be all zero: the light would be infinitely bright"),
                error(P + "attenuation [[1]] }", "attenuation must be a vector <x, y, z>, found a number"),
                error("light point { position [[<1e101, 0, 0>]] }",
                        "position is out of the geometry's range: coordinates and lengths must not exceed 1e100 in magnitude"),
                // spot
                error(SPOT + "look_at [[<0, 5, 0>]] }",
                        "look_at must differ from position: the spot light's axis would have no direction"),
                error("light spot { position [[<0, 0, 0>]] }",
                        "look_at must differ from position: the spot light's axis would have no direction"),
                error(SPOT + "radius [[30]]  falloff 20 }", "radius must not exceed falloff (20 degrees): the light is"
                        + " whole within radius and fades out at falloff"),
                error(SPOT + "radius [[50]] }", "radius must not exceed falloff (the default 45 degrees): the light is"
                        + " whole within radius and fades out at falloff"),
                error(SPOT + "falloff [[90]] }", "falloff" + angle + "90"),
                error(SPOT + "radius [[0]] }", "radius" + angle + "0"),
                error(SPOT + "radius [[-5]] }", "radius" + angle + "-5"),
                error(SPOT + "attenuation [[<0, 0, 0>]] }",
                        "attenuation must not be all zero: the light would be infinitely bright"),
                // area
                error(AREA + "v <0, 0, 2>  samples [[0]] }", "samples must be whole numbers in [1, 64], found 0"),
                error(AREA + "v <0, 0, 2>  samples [[<2, 0>]] }", "samples must be whole numbers in [1, 64], found <2, 0>"),
                error(AREA + "v <0, 0, 2>  samples [[2.5]] }", "samples must be whole numbers in [1, 64], found 2.5"),
                error(AREA + "v <0, 0, 2>  samples [[65]] }", "samples must be whole numbers in [1, 64], found 65"),
                error(AREA + "v <0, 0, 2>  samples [[\"four\"]] }",
                        "samples must be a whole number or a pair <nu, nv>, found a string"),
                error(AREA + "v <0, 0, 2>  samples [[<2, 2, 2>]] }",
                        "samples must be a whole number or a pair <nu, nv>, found a vector"),
                error(AREA + "v [[<0, 0, 0>]] }", "v must not be the zero vector"),
                error(AREA + "v [[<-4, 0, 0>]] }", "u and v must not be parallel: the light would have no area"),
                error(AREA + "v <0, 0, 2>  jitter [[\"yes\"]] }", "jitter must be \"on\" or \"off\", found \"yes\""),
                error(AREA + "v <0, 0, 2>  attenuation [[<-1, 0, 0>]] }", "attenuation must not be negative: its"
                        + " coefficients <c, l, q> divide the intensity by c + l r + q r^2"),
                // materials
                error(M + "kt [[1.5]] }", "kt must lie in [0, 1], found 1.5"),
                error(M + "kt [[-0.1]] }", "kt must lie in [0, 1], found -0.1"),
                error(M + "ior [[0]] }", "ior must be positive, found 0"),
                error(M + "ior [[-1.5]] }", "ior must be positive, found -1.5"),
                error(M + "fresnel [[\"full\"]] }", "fresnel must be \"off\", \"schlick\" or \"exact\", found \"full\""),
                error(M + "fresnel [[1]] }", "fresnel must be a string \"...\", found a number"),
                error("sphere { center <0, 0, 0> radius 1 material { kt 0.5 [[refraction]] 1.5 } }",
                        "unknown field 'refraction' in material (its fields are color, kd, ks, n, kt, ior and fresnel)"));
    }

    /** Every error of a file is reported, each at its line and column. */
    @Test
    void allErrorsAreReported() {
        assertEquals(List.of(
                "1:1: missing field 'position' in light point",
                "2:41: radius must not exceed falloff (20 degrees): the light is whole within radius and fades out at"
                        + " falloff",
                "3:68: samples must be whole numbers in [1, 64], found 0",
                "4:17: kt must lie in [0, 1], found 2",
                "4:24: ior must be positive, found 0"),
                positioned("""
                        light point { intensity 1 }
                        light spot { position <0, 5, 0>  radius 30  falloff 20 }
                        light area { position <0, 6, 0>  u <2, 0, 0>  v <0, 0, 2>  samples 0 }
                        material g { kt 2  ior 0 }
                        """));
    }
}
