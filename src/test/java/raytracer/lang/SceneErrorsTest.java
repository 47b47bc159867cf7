package raytracer.lang;

import static org.junit.jupiter.api.Assertions.assertAll;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static raytracer.lang.SceneSources.errors;
import static raytracer.lang.SceneSources.positioned;

import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * Every class of error: its exact message, and the line, column and length of the text it
 * underlines (marked in each source with [[...]]).
 */
class SceneErrorsTest {

    private static final String S = "sphere { center <0, 0, 0> radius 1 ";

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

    @ParameterizedTest(name = "{1}")
    @MethodSource
    void unknownWords(String marked, String message) {
        assertOneError(marked, message);
    }

    static Stream<Arguments> unknownWords() {
        return Stream.of(
                error("[[sphear]] { center <0, 0, 0> radius 1 }", "unknown statement 'sphear' (did you mean 'sphere'?)"),
                error("[[Camera]] { fov 30 }", "unknown statement 'Camera' (did you mean 'camera'?)"),
                error("[[fog]] 0.5", "unknown statement 'fog'"),
                error("[[ligth]] directional { direction <0, 1, 0> }", "unknown statement 'ligth' (did you mean 'light'?)"),
                error(S + "[[radiu]] 2 }", "unknown field 'radiu' in sphere (did you mean 'radius'?)"),
                // the suggested field is not reported again as missing
                error("sphere { [[centre]] <2, 0, -3> radius 0.5 }", "unknown field 'centre' in sphere (did you mean 'center'?)"),
                error(S + "[[kd]] 0.5 }", "unknown field 'kd' in sphere (its fields are center, radius, material, scale, rotate and translate)"),
                error("material m { [[colour]] 0.5 }", "unknown field 'colour' in material (did you mean 'color'?)"),
                error(S + "material { [[shine]] 3 } }", "unknown field 'shine' in material (its fields are color, kd, ks, n, kt, ior and fresnel)"),
                error("image { width 10 [[depth]] 2 }", "unknown field 'depth' in image (its fields are width and height)"),
                error("light directional { direction <0, 1, 0> [[color]] 1 }",
                        "unknown field 'color' in light directional (its fields are direction and intensity)"),
                error("light [[laser]] { direction <0, 1, 0> }",
                        "unknown light kind 'laser' (expected directional, point, spot or area)"),
                error("light [[directionnal]] { direction <0, 1, 0> }",
                        "unknown light kind 'directionnal' (did you mean 'directional'?)"),
                error("[[light]] { direction <0, 1, 0> }", "missing light kind: write light directional { ... }"),
                error("[[material]] { kd 0.5 }",
                        "missing material name: write material NAME { ... }, or write the block inline in an object"));
    }

    @ParameterizedTest(name = "{1}")
    @MethodSource
    void materials(String marked, String message) {
        assertOneError(marked, message);
    }

    static Stream<Arguments> materials() {
        return Stream.of(
                error(S + "material [[chrome]] }", "unknown material 'chrome'"),
                error("material chrome { }\n" + S + "material [[chrom]] }", "unknown material 'chrom' (did you mean 'chrome'?)"),
                error(S + "material [[chrome]] }\nmaterial chrome { ks 1 }",
                        "unknown material 'chrome': it is defined later, at 2:10; a material must be defined before it is used"),
                error("material gold { }\nmaterial [[gold]] { kd 0.5 }", "duplicate material 'gold' (the first is defined at 1:10)"),
                error(S + "material [[1]] }", "material must be a material name or a block { ... }, found a number"));
    }

    @ParameterizedTest(name = "{1}")
    @MethodSource
    void ranges(String marked, String message) {
        assertOneError(marked, message);
    }

    static Stream<Arguments> ranges() {
        return Stream.of(
                error("material m { kd [[1.5]] }", "kd must lie in [0, 1], found 1.5"),
                error("material m { kd [[-0.5]] }", "kd must lie in [0, 1], found -0.5"),
                error("material m { ks [[2]] }", "ks must lie in [0, 1], found 2"),
                error(S + "material { ks [[-1e-9]] } }", "ks must lie in [0, 1], found -1e-9"),
                error("material m { n [[0]] }", "n must be positive, found 0"),
                error("material m { n [[-3]] }", "n must be positive, found -3"),
                error("sphere { center <0, 0, 0> radius [[0]] }", "radius must be positive, found 0"),
                error("sphere { center <0, 0, 0> radius [[-1]] }", "radius must be positive, found -1"),
                error("image { width [[0]] }", "width must lie in [1, 16384], found 0"),
                error("image { width [[16385]] }", "width must lie in [1, 16384], found 16385"),
                error("image { height [[-480]] }", "height must lie in [1, 16384], found -480"),
                error("image { width [[640.5]] }", "width must be a whole number, found 640.5"),
                error("image { height [[1e9]] }", "height must lie in [1, 16384], found 1e9"),
                error("render { depth [[-1]] }", "depth must lie in [0, 1000], found -1"),
                error("render { depth [[1001]] }", "depth must lie in [0, 1000], found 1001"),
                error("render { depth [[2.5]] }", "depth must be a whole number, found 2.5"),
                error("render { samples [[0]] }", "samples must lie in [1, 64], found 0"),
                error("render { samples [[65]] }", "samples must lie in [1, 64], found 65"),
                error("render { samples [[1.5]] }", "samples must be a whole number, found 1.5"),
                error("camera { fov [[0]] }", "fov must lie strictly between 0 and 180 degrees, found 0"),
                error("camera { fov [[180]] }", "fov must lie strictly between 0 and 180 degrees, found 180"),
                error("camera { position <0, 0, 5> fov [[-30]] }", "fov must lie strictly between 0 and 180 degrees, found -30"),
                error("camera { distance [[0]] }", "distance must be positive, found 0"),
                error("camera { distance [[-5]] fov 60 }", "distance must be positive, found -5"));
    }

    @ParameterizedTest(name = "{1}")
    @MethodSource
    void colourChannels(String marked, String message) {
        assertOneError(marked, message);
    }

    static Stream<Arguments> colourChannels() {
        return Stream.of(
                error("material m { color rgb([[1.2]], 0, 0) }", "color channel must lie in [0, 1], found 1.2"),
                error("material m { color rgb(0, 0, [[-0.1]]) }", "color channel must lie in [0, 1], found -0.1"),
                error("material m { color [[2]] }", "color must lie in [0, 1], found 2"),
                error("light directional { direction <0, 1, 0> intensity rgb(0, [[1.5]], 0) }",
                        "intensity channel must lie in [0, 1], found 1.5"),
                error("light directional { direction <0, 1, 0> intensity [[-1]] }", "intensity must lie in [0, 1], found -1"),
                error("ambient [[1.5]]", "ambient must lie in [0, 1], found 1.5"),
                error("ambient rgb(0.1, [[7]], 0.1)", "ambient channel must lie in [0, 1], found 7"),
                error("background rgb([[2]], 0, 0)", "background channel must lie in [0, 1], found 2"),
                error("background [[#ff00zz]]", "malformed colour '#ff00zz': write #rrggbb with six hexadecimal digits"),
                error("background [[#fff]]", "malformed colour '#fff': write #rrggbb with six hexadecimal digits"),
                error("ambient [[<0, 0, 0>]]", "ambient must be a colour (a number, rgb(r, g, b) or #rrggbb), found a vector"));
    }

    @ParameterizedTest(name = "{1}")
    @MethodSource
    void numbers(String marked, String message) {
        assertOneError(marked, message);
    }

    static Stream<Arguments> numbers() {
        return Stream.of(
                error("sphere { center <[[1e400]], 0, 0> radius 1 }", "number out of range: 1e400"),
                error("sphere { center <0, 0, 0> radius [[-2E+999]] }", "number out of range: -2E+999"),
                error("ambient [[1e309]]", "number out of range: 1e309"),
                // too small to represent: reads as 0, which a radius may not be
                error("sphere { center <0, 0, 0> radius [[1e-400]] }", "radius must be positive, found 1e-400"),
                error("sphere { center <0, 0, 0> radius [[10px]] }", "malformed number '10px'"),
                error("sphere { center <0, 0, 0> radius [[1e]] }", "malformed number '1e'"),
                error("sphere { center <0, 0, [[1.2.3]]> radius 1 }", "malformed number '1.2.3'"));
    }

    @ParameterizedTest(name = "{1}")
    @MethodSource
    void geometry(String marked, String message) {
        assertOneError(marked, message);
    }

    static Stream<Arguments> geometry() {
        return Stream.of(
                error("light directional { direction [[<0, 0, 0>]] }", "direction must not be the zero vector"),
                error("plane { point <0, 0, 0> normal [[<0, -0, 0>]] }", "normal must not be the zero vector"),
                error("triangle { [[vertices]] <0, 0, 0> <1, 1, 1> <2, 2, 2> }",
                        "degenerate triangle: its vertices are collinear or coincide"),
                error("triangle { [[vertices]] <1, 2, 3> <1, 2, 3> <0, 0, 0> }",
                        "degenerate triangle: its vertices are collinear or coincide"),
                error("triangle { [[vertices]] <0, 0, 0> <1, 0, 0> }", "vertices takes 3 vectors, found 2"),
                error("triangle { vertices <0, 0, 0> [[1]] <0, 1, 0> }", "vertices must be a vector <x, y, z>, found a number"));
    }

    @ParameterizedTest(name = "{1}")
    @MethodSource
    void camera(String marked, String message) {
        assertOneError(marked, message);
    }

    static Stream<Arguments> camera() {
        return Stream.of(
                error("camera { position <1, 2, 3> look_at [[<1, 2, 3>]] }",
                        "camera position and look_at coincide: the camera has no view direction"),
                error("camera { position [[<0, 0, 0>]] }",
                        "camera position and look_at coincide: the camera has no view direction"),
                error("camera { position <0, 0, 5> up [[<0, 0, -2>]] }", "up is parallel to the view direction"),
                error("camera { position [[<1e308, 0, 0>]] look_at <0, 0, 0> }",
                        "position is out of the geometry's range: coordinates and lengths must not exceed 1e100 "
                        + "in magnitude"),
                error("camera { position [[<0, 5, 0>]] }",
                        "the view direction is parallel to the default up <0, 1, 0>: give an up field"),
                error("camera { position <0, 0, 5> up [[<0, 0, 0>]] }", "up must not be the zero vector"),
                error("camera { position <0, 0, 5> [[distance]] 5 }",
                        "distance cannot be combined with position: distance places the reference camera on +z "
                                + "looking at the origin, position places a camera anywhere"),
                error("camera { [[distance]] 5 position <0, 0, 5> }",
                        "distance cannot be combined with position: distance places the reference camera on +z "
                                + "looking at the origin, position places a camera anywhere"),
                error("camera { distance 5 [[look_at]] <0, 1, 0> }",
                        "look_at needs a position: without one the camera is the reference camera, on +z looking at the origin"));
    }

    @ParameterizedTest(name = "{1}")
    @MethodSource
    void fieldsAndStatements(String marked, String message) {
        assertOneError(marked, message);
    }

    static Stream<Arguments> fieldsAndStatements() {
        return Stream.of(
                error("sphere { center <0, 0, 0> radius 1 [[radius]] 2 }",
                        "duplicate field 'radius' in sphere (the first is at 1:27)"),
                error("material m {\n  kd 0.5\n  [[kd]] 0.5\n}", "duplicate field 'kd' in material (the first is at 2:3)"),
                error("[[sphere]] { radius 1 }", "missing field 'center' in sphere"),
                error("[[sphere]] { center <0, 0, 0> }", "missing field 'radius' in sphere"),
                error("[[plane]] { normal <0, 1, 0> }", "missing field 'point' in plane"),
                error("[[plane]] { point <0, 1, 0> }", "missing field 'normal' in plane"),
                error("[[triangle]] { }", "missing field 'vertices' in triangle"),
                error("[[light]] directional { intensity 1 }", "missing field 'direction' in light directional"),
                error("image { width 10 }\n[[image]] { width 20 }",
                        "duplicate image statement: a scene has at most one (the first is at 1:1)"),
                error("camera { }\n[[camera]] { }\n", "duplicate camera statement: a scene has at most one (the first is at 1:1)"),
                error("render { }  [[render]] { depth 1 }", "duplicate render statement: a scene has at most one (the first is at 1:1)"),
                error("ambient 0.1\n\n  [[ambient]] 0.2", "duplicate ambient statement: a scene has at most one (the first is at 1:1)"),
                error("background 0 [[background]] 0", "duplicate background statement: a scene has at most one (the first is at 1:1)"),
                error("sphere { center [[1]] radius 1 }", "center must be a vector <x, y, z>, found a number"),
                error("sphere { center <0, 0, 0> radius [[<1, 1, 1>]] }", "radius must be a number, found a vector"),
                error("sphere { center <0, 0, 0> radius [[\"one\"]] }", "radius must be a number, found a string"),
                error("image { width [[{ }]] }", "width must be a number, found a block"),
                error("sphere { center <0, 0, 0> radius 1 [[2 3]] }", "radius takes one value, found 3"));
    }

    @Test
    void aRepeatedSettingIsStillCheckedAndTheFirstOneIsKept() {
        assertEquals(List.of(
                        "2:1: duplicate image statement: a scene has at most one (the first is at 1:1)",
                        "2:15: width must lie in [1, 16384], found 0"),
                positioned("image { width 10 }\nimage { width 0 }"));
    }

    @Test
    void aMisspeltFieldDoesNotHideAnotherMissingField() {
        assertEquals(List.of("1:1: missing field 'radius' in sphere",
                        "1:10: unknown field 'centre' in sphere (did you mean 'center'?)"),
                positioned("sphere { centre <2, 0, -3> }"));
    }

    @Test
    void aMissingFieldIsReportedForEachFieldMissing() {
        assertEquals(List.of("1:1: missing field 'center' in sphere", "1:1: missing field 'radius' in sphere"),
                positioned("sphere { }"));
    }

    @Test
    void aMaterialWithErrorsIsReportedOnceNotAgainAtEachUse() {
        assertEquals(List.of("1:19: kd must lie in [0, 1], found 3"),
                positioned("material bad { kd 3 }\n" + S + "material bad }\n" + S + "material bad }"));
    }
}
