package raytracer.hardcases;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import raytracer.lang.SceneError;
import raytracer.lang.SceneException;
import raytracer.lang.SceneParser;
import raytracer.scene.Scene;

/**
 * Hard case 11: NaN, infinities, out-of-range numbers, zero vectors and singular inputs in a
 * scene file are scene errors at the right line and column, one per mistake; the extreme
 * numbers the language does accept render without a NaN or infinite pixel.
 */
class BadNumbersTest {

    static List<String> errors(String file) {
        SceneException e = assertThrows(SceneException.class, () -> SceneParser.parse(Path.of(file)));
        return e.errors().stream().map(BadNumbersTest::where).toList();
    }

    static String where(SceneError e) {
        return e.line() + ":" + e.column() + "+" + e.length() + " " + e.message();
    }

    static final String RANGE = " is out of the geometry's range: coordinates and lengths must not exceed 1e100 "
            + "in magnitude";
    static final String NOT_A_NUMBER = " is not a number: the language has no NaN or infinity, write a finite number";

    @Test
    void everyMistakeIsReportedWhereItIs() {
        assertEquals(List.of(
                "3:38+9 camera position and look_at coincide: the camera has no view direction",
                "4:35+3 'NaN'" + NOT_A_NUMBER,
                "5:35+8 'Infinity'" + NOT_A_NUMBER,
                "6:18+5 number out of range: 1e400",
                "7:35+6 number out of range: -1e400",
                "8:35+6 radius must be positive, found 1e-400",
                "9:35+5 radius" + RANGE,
                "10:33+9 normal must not be the zero vector",
                "11:33+15 normal must not be the zero vector",
                "12:31+9 direction must not be the zero vector",
                "13:12+8 degenerate triangle: its vertices are collinear or coincide",
                "14:12+8 degenerate triangle: its vertices are collinear or coincide",
                "15:12+8 degenerate triangle: its vertices are collinear or coincide",
                "16:12+8 vertices" + RANGE,
                "17:29+5 number out of range: 1e400",
                "17:42+1 n must be positive, found 0"), errors("scenes/hard/invalid/bad-numbers.scene"));
    }

    @Test
    void aCameraLookingAlongItsUpIsSingular() {
        assertEquals(List.of("2:19+9 the view direction is parallel to the default up <0, 1, 0>: give an up field"),
                errors("scenes/hard/invalid/singular-camera.scene"));
    }

    @Test
    void theExtremesThatAreAcceptedRenderFinite() throws Exception {
        Scene scene = SceneParser.parse(Path.of("scenes/hard/extreme-numbers.scene"));
        Image img = Renders.project(scene); // fails on any NaN or infinite value
        int yellow = img.count(i -> img.value(i, 0) > 0.5 && img.value(i, 2) < 0.5);
        assertTrue(yellow > 100, "the sphere of radius 1e99 is seen: " + yellow);
    }

    /**
     * What a reader built on {@code Double.parseDouble} and textbook vector code lets through:
     * NaN and infinities parse, 1e400 becomes infinity, a zero vector normalises to NaN, and
     * the diffuse term written {@code max(0, N.L)} turns that NaN into a NaN pixel.
     */
    @Test
    void theTextbookReaderLetsThemThrough() {
        assertTrue(Double.isNaN(Double.parseDouble("NaN")));
        assertTrue(Double.isInfinite(Double.parseDouble("Infinity")));
        assertTrue(Double.isInfinite(Double.parseDouble("1e400")));
        double x = 0, y = 0, z = 0, len = Math.sqrt(x * x + y * y + z * z);
        double lx = x / len, ly = y / len, lz = z / len; // the light direction <0, 0, 0>, normalised
        double diffuse = 0.8 * Math.max(0, 0 * lx + 1 * ly + 0 * lz);
        assertTrue(Double.isNaN(diffuse));
    }
}
