package raytracer.mesh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import raytracer.geometry.Aabb;
import raytracer.geometry.Ray;
import raytracer.geometry.TriangleMesh;
import raytracer.math.Vec3;

class ObjReaderTest {

    private static final Path FIXTURES = Path.of("src/test/resources/obj");
    private static final Path MODELS = Path.of("../shared/models");

    private static ObjReader.Result parse(String text) throws ObjException {
        return ObjReader.parse(text, "t.obj", true);
    }

    private static String error(String text) {
        return assertThrows(ObjException.class, () -> parse(text)).getMessage();
    }

    @Test
    void everyFaceFormGroupsMaterialsAndExponents() throws Exception {
        ObjReader.Result r = ObjReader.read(FIXTURES.resolve("all-forms.obj"), "all-forms.obj", true);
        assertEquals(5, r.vertices());
        assertEquals(2, r.normals());
        assertEquals(3, r.texcoords());
        assertEquals(6, r.faces());
        assertEquals(7, r.triangles()); // five triangles and a quad
        assertEquals(0, r.degenerateDropped());
        // Not every corner names a normal: flat shading.
        assertFalse(r.mesh().hasNormals());
        // -1e-1 was read as the z of vertex 5: the bounds reach it exactly.
        Aabb b = r.mesh().bounds(2);
        assertEquals(-0.1, b.min().z());
    }

    @Test
    void quadIsTwoTrianglesFannedFromItsFirstCorner() throws Exception {
        TriangleMesh m = parse("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n").mesh();
        assertEquals(2, m.triangleCount());
        // Fan: (1 2 3) and (1 3 4): the first covers x > y, the second x < y.
        Ray below = new Ray(new Vec3(0.75, 0.25, 1), new Vec3(0, 0, -1));
        Ray above = new Ray(new Vec3(0.25, 0.75, 1), new Vec3(0, 0, -1));
        assertEquals(1.0, m.intersect(below, 10, 0));
        assertEquals(Double.POSITIVE_INFINITY, m.intersect(below, 10, 1));
        assertEquals(1.0, m.intersect(above, 10, 1));
        assertEquals(Double.POSITIVE_INFINITY, m.intersect(above, 10, 0));
    }

    @Test
    void pentagonIsThreeTriangles() throws Exception {
        assertEquals(3, parse("v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 3 0\nv -1 1 0\nf 1 2 3 4 5\n").triangles());
    }

    @Test
    void negativeIndicesAreRelativeToWhatIsDefinedSoFar() throws Exception {
        // The second face's -3 -2 -1 are vertices 4 5 6, not 1 2 3.
        TriangleMesh m = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 0 0 5\nv 1 0 5\nv 0 1 5\nf -3 -2 -1\n").mesh();
        assertEquals(0, m.bounds(0).max().z());
        assertEquals(5, m.bounds(1).min().z());
    }

    @Test
    void positiveIndicesMayReferToVerticesDefinedLater() throws Exception {
        assertEquals(1, parse("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n").triangles());
    }

    @Test
    void crlfLineEndingsAndDoubleSpaces() throws Exception {
        ObjReader.Result r = ObjReader.read(FIXTURES.resolve("crlf-quad.obj"), true);
        assertEquals(2, r.triangles());
        assertEquals(2, parse("v  0 0 0 \r\nv 1  0 0\r\nv 1 1 0\r\nv 0 1 0\r\nf 1 2 3 4 \r\n").triangles());
    }

    @Test
    void lastLineWithoutNewline() throws Exception {
        assertEquals(1, ObjReader.read(FIXTURES.resolve("no-final-newline.obj"), true).triangles());
    }

    @Test
    void gzippedFile() throws Exception {
        ObjReader.Result r = ObjReader.read(FIXTURES.resolve("tiny.obj.gz"), true);
        assertEquals(2, r.triangles());
        assertEquals(2.0, r.mesh().bounds(1).max().x());
    }

    @Test
    void numbersAreCorrectlyRounded() throws Exception {
        String[] numbers = {"0.1", "-9.28E-4", "-4.33681e-19", "1.7976931348623157e308", "123456789012345678901234",
            "0.30000000000000004", "2.2250738585072014E-308", "4.9e-324", "+1.5", "-0", "7.", ".5", "1e22", "1e23"};
        for (String s : numbers) {
            // An unreferenced vertex: its x is the only non-zero coordinate on that axis.
            TriangleMesh m = parse("v " + s + " 0 0\nv 0 1 0\nv 0 0 1\nv 0 1 1\nf 2 3 4\n").mesh();
            double expected = Double.parseDouble(s);
            double[] b = m.vertexBounds();
            assertEquals(expected, expected <= 0 ? b[0] : b[3], s);
        }
    }

    @Test
    void smoothNormalsKeptWhenEveryCornerHasOne() throws Exception {
        String text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 2\nvn 1 0 0\nf 1//1 2//2 3//1\n";
        assertTrue(parse(text).mesh().hasNormals());
        assertFalse(ObjReader.parse(text, "t.obj", false).mesh().hasNormals());
    }

    @Test
    void degenerateTrianglesAreDroppedAndCounted() throws Exception {
        ObjReader.Result r = parse("v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\nf 1 1 4\n");
        assertEquals(3, r.triangles());
        assertEquals(2, r.degenerateDropped());
        assertEquals(1, r.mesh().triangleCount());
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', textBlock = """
        v 0 0 0\\nv 1 x 0\\n                              | t.obj:2: expected the y coordinate, a number, found 'x'
        v 0 0\\n                                         | t.obj:1: expected the z coordinate, a number, found 'end of line'
        v 0 0 0\\nv 1 0 0\\nv 0 1 0\\n\\nf 1 2\\n        | t.obj:5: a face needs at least three corners, this one has 2
        v 0 0 0\\nv 1 0 0\\nv 0 1 0\\nf 0 1 2\\n         | t.obj:4: vertex index 0 is not valid: indices start at 1 (or -1 for the last one)
        v 0 0 0\\nv 1 0 0\\nv 0 1 0\\nf 1 2 -4\\n        | t.obj:4: vertex index -4 is out of range: 3 defined so far
        v 0 0 0\\nv 1 0 0\\nv 0 1 0\\nf 1 2 3\\nf 1 2 9\\nf 1 2 3\\n | t.obj:5: vertex index 9 is out of range: the file has 3 vertices
        v 0 0 0\\nv 1 0 0\\nv 0 1 0\\nf 1//1 2//1 3//1\\n | t.obj:4: normal index 1 is out of range: the file has 0 normals
        v 0 0 0\\nv 1 0 0\\nv 0 1 0\\nf 1/a 2 3\\n       | t.obj:4: expected a texture coordinate index, found 'a'
        v 0 0 0\\nv 1 0 0\\nv 0 1 0\\nf 1 2 3x\\n        | t.obj:4: malformed face corner: x
        v 0 0 0\\n# one\\nvx 1 2 3\\n                     | t.obj:3: unknown statement 'vx'
        # one\\nvx 1 2 3\\n                              | t.obj:2: not a Wavefront OBJ file: this line starts with no OBJ statement and no vertex or face comes before it
        vn 0 0 1 1\\n                                    | t.obj:1: a normal has three coordinates
        v 1e999 0 0\\n                                   | t.obj:1: the x coordinate 1e999 is not a finite number
        v 0 0 0\\n                                       | t.obj: the file has no face
        """)
    void malformedFilesGiveFileLineAndMessage(String text, String message) {
        assertEquals(message, error(text.replace("\\n", "\n")));
    }

    @Test
    void errorLineCountsCrlfLinesOnce() {
        assertEquals("t.obj:3: expected the x coordinate, a number, found 'q'", error("v 0 0 0\r\n\r\nv q 0 0\r\n"));
    }

    @Test
    void missingFile() {
        ObjException e = assertThrows(ObjException.class, () -> ObjReader.read(FIXTURES.resolve("nope.obj"), "nope.obj", false));
        assertEquals("nope.obj: no such file", e.getMessage());
        assertEquals(0, e.line());
    }

    @ParameterizedTest
    @CsvSource({
        "stanford-bunny.obj, 69451, 35947",
        "teapot.obj, 6320, 3644",
        "suzanne.obj, 968, 507",
        "spot.obj, 5856, 2930",
        "fuze.obj, 1000, 502",
        "stanford-dragon-100k.obj, 100000, 50000",
        "happy-buddha-100k.obj, 100000, 49950",
        "cornell_box.obj, 36, 76",
        "cube.obj, 12, 8",
        "negative_indices.obj, 12, 8",
        "polygonfaces.obj, 3, 5",
        "stanford-bunny-subdiv2.obj.gz, 1111216, 557164",
    })
    void sharedModelsLoadWithTheirKnownCounts(String name, int triangles, int vertices) throws Exception {
        Path file = MODELS.resolve(name);
        assumeTrue(Files.isReadable(file), "shared models are not present");
        ObjReader.Result r = ObjReader.read(file, true);
        assertEquals(triangles, r.triangles());
        assertEquals(vertices, r.vertices());
        assertEquals(0, r.degenerateDropped());
        assertEquals(triangles, r.mesh().triangleCount());
    }

    @Test
    void sharedModelFeatures() throws Exception {
        Path suzanne = MODELS.resolve("suzanne.obj");
        assumeTrue(Files.isReadable(suzanne), "shared models are not present");
        assertTrue(ObjReader.read(suzanne, true).mesh().hasNormals()); // v//vn everywhere
        ObjReader.Result neg = ObjReader.read(MODELS.resolve("negative_indices.obj"), true);
        assertEquals(6, neg.normals());
        assertEquals(14, neg.texcoords());
        // The bunny's bounding box as the models README gives it.
        double[] b = ObjReader.read(MODELS.resolve("stanford-bunny.obj"), false).mesh().vertexBounds();
        assertEquals(-0.09469, b[0]);
        assertEquals(0.187321, b[4]);
    }

    // ------------------------------------------------------------------------ hostile input

    @Test
    void aByteOrderMarkAndCarriageReturnLineEndsAreRead() throws Exception {
        assertEquals(1, ObjReader.parse("\uFEFFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "t.obj", false).triangles());
        ObjReader.Result cr = parse("v 0 0 0\rv 1 0 0\rv 0 1 0\rv 1 1 0\rf 1 2 3\rf 2 4 3\r");
        assertEquals(4, cr.vertices());
        assertEquals(2, cr.triangles());
        // lines are counted at each CR alone, and once at each CRLF
        assertEquals("t.obj:3: expected the x coordinate, a number, found 'q'", error("v 0 0 0\r\rv q 0 0\r\n"));
        assertEquals("t.obj:3: expected the x coordinate, a number, found 'q'", error("v 0 0 0\r\n\nv q 0 0"));
    }

    @Test
    void aFileThatIsNoObjFileIsRefusedWithoutQuotingIt() {
        String shadow = "root:$6$salt$hash:19000:0:99999:7:::\n";
        assertEquals("t.obj:1: not a Wavefront OBJ file: this line starts with no OBJ statement and no vertex or face "
                + "comes before it", error(shadow));
        // comments and ignored statements show nothing: still no OBJ statement before the line
        assertEquals("t.obj:3: not a Wavefront OBJ file: this line starts with no OBJ statement and no vertex or face "
                + "comes before it", error("# a config file\ng group\nSECRET=abc\n"));
        assertEquals("t.obj:1: not a Wavefront OBJ file: this line starts with no OBJ statement and no vertex or face "
                + "comes before it", error("\u007fELF\u0002\u0001\u0001\u0000"));
    }

    @Test
    void wordsQuotedInMessagesAreCutAndTheirControlCharactersEscaped() {
        String v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
        assertEquals("t.obj:4: unknown statement '" + "x".repeat(32) + "...'", error(v + "x".repeat(5000) + " 1\n"));
        assertEquals("t.obj:4: unknown statement 'a\\x1b[2J'", error(v + "a\u001b[2J\n"));
        assertEquals("t.obj:4: malformed face corner: \\x1b]0;t\\x07", error(v + "f 1 2 3\u001b]0;t\u0007\n"));
        assertEquals("t.obj:1: expected the y coordinate, a number, found '" + "9".repeat(32) + "...'",
                error("v 0 " + "9".repeat(1000) + "x 0\n"));
    }

    @Test
    void subnormalTrianglesAreDroppedAsDegenerateNotAnInternalError() throws Exception {
        // Edges of about 1e-320: shorter than the smallest normal double, their normal cannot be computed.
        String denormal = "v 423e-320 330e-320 247e-320\nv 424e-320 331e-320 249e-320\nv 425e-320 333e-320 247e-320\n";
        assertEquals("t.obj: every face of the file is degenerate", error(denormal + "f 1 2 3\n"));
        // A needle with a base of 1e-320 beside an ordinary triangle: the needle is dropped and counted.
        ObjReader.Result r = parse("v 0 0 0\nv 1e-320 0 0\nv 0 1 0\nv 1 0 0\nf 1 2 3\nf 1 4 3\n");
        assertEquals(1, r.degenerateDropped());
        assertEquals(1, r.mesh().triangleCount());
        // Edges of 1e-170 are normal doubles, but their cross product (1e-340) underflows: dropped too.
        ObjReader.Result tiny = parse("v 0 0 0\nv 1e-170 0 0\nv 0 1e-170 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 4 5\n");
        assertEquals(1, tiny.degenerateDropped());
    }

    @Test
    void normalsTooLongOrTooShortForAFloatKeepTheirDirection() throws Exception {
        TriangleMesh m = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1e39\nvn 0 0 1e-50\nvn 0 0 -1e300\n"
                + "f 1//1 2//2 3//3\n").mesh();
        assertTrue(m.hasNormals());
        // The hit at the first corner: the interpolated normal is that corner's, (0, 0, 1).
        Ray down = new Ray(new Vec3(1e-9, 1e-9, 1), new Vec3(0, 0, -1));
        var s = m.surfaceAt(down, m.intersect(down, 10, 0), 0);
        assertEquals(1.0, s.shadingNormal().z(), 1e-8);
    }

    @Test
    void aVertexATriangleUsesMustLieInTheGeometrysRange() {
        assertEquals("t.obj:3: vertex 2 is out of the geometry's range: coordinates must not exceed 1e100 in "
                + "magnitude, found -2.0E101", error("v 0 0 0\n# far\nv -2e101 0 0\nv 0 1 0\nf 1 2 3\n"));
    }

    @Test
    void countsBeyondTheLimitsAreRefused() {
        String four = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n";
        ObjException v = assertThrows(ObjException.class, () -> ObjReader.parse(
                (four + "f 1 2 3\n").getBytes(java.nio.charset.StandardCharsets.US_ASCII), "t.obj", false, 3, 10));
        assertEquals("t.obj:4: the file has more than 3 vertices, the most a mesh may have", v.getMessage());
        ObjException t = assertThrows(ObjException.class, () -> ObjReader.parse(
                (four + "f 1 2 3\nf 1 2 3 4\n").getBytes(java.nio.charset.StandardCharsets.US_ASCII), "t.obj", false,
                10, 2));
        assertEquals("t.obj:6: the faces of the file make more than 2 triangles, the most a mesh may have",
                t.getMessage());
        assertEquals(1 << 25, ObjReader.MAX_VERTICES);
        assertEquals(1 << 25, ObjReader.MAX_TRIANGLES);
        assertEquals(1L << 30, ObjReader.MAX_FILE_BYTES);
    }

    @Test
    void brokenGzipFilesSaySomethingTrue() {
        Path hostile = Path.of("src/test/resources/hostile");
        assertEquals("empty.obj.gz: cannot read the file: it is empty, and a .gz file must hold gzip data",
                assertThrows(ObjException.class, () -> ObjReader.read(hostile.resolve("empty.obj.gz"), "empty.obj.gz",
                        false)).getMessage());
        assertEquals("truncated.obj.gz: cannot read the file: its gzip data is truncated: the file ends before the "
                + "compressed data does", assertThrows(ObjException.class, () -> ObjReader.read(
                        hostile.resolve("truncated.obj.gz"), "truncated.obj.gz", false)).getMessage());
    }
}
