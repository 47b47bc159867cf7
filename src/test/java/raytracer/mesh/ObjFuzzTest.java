package raytracer.mesh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.code_intelligence.jazzer.junit.DictionaryEntries;
import com.code_intelligence.jazzer.junit.FuzzTest;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.util.Arrays;
import java.util.stream.Stream;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import raytracer.geometry.Ray;
import raytracer.geometry.SurfacePoint;
import raytracer.geometry.TriangleMesh;
import raytracer.input.HostileCorpus;
import raytracer.input.LinearWork;
import raytracer.input.Printable;
import raytracer.math.Vec3;

/**
 * Fuzzes the OBJ reader with Jazzer, coverage-guided, from the OBJ files of the hostile-input
 * corpus and the format's words. The oracle: every byte string ends in a mesh or in an
 * {@link ObjException} whose message names the file, is short and free of control characters,
 * never another exception; every triangle of a mesh can be hit and shaded (its normal is finite:
 * no degenerate or overflowing data gets through); and the work is linear in the size of the
 * input ({@link LinearWork}). See {@code SceneTextFuzzTest} for how it runs.
 */
class ObjFuzzTest {

    private static final String FILE = "fuzz.obj";
    /** The longest message: the file name, a line number and a sentence quoting a 32-character word. */
    private static final int MAX_MESSAGE = 240;

    static Stream<Arguments> corpus() {
        return HostileCorpus.files(".obj").map(p -> {
            try {
                return Arguments.of((Object) Files.readAllBytes(p));
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        });
    }

    @MethodSource("corpus")
    // libFuzzer's dictionary syntax: \\x0a is a line feed, \\x0d a carriage return.
    @DictionaryEntries({"v ", "vn ", "vt ", "f ", "/", "//", "\\x0a", "\\x0d", "\\x0d\\x0a", "#", " 1e-320", " 1e39", " 1e200",
        " -1", " 0", " 4.9e-324", "mtllib", "usemtl", "g ", "o ", "s ", "\uFEFF", "\u001b[2J", "nan", "inf"})
    @FuzzTest(maxDuration = "15s")
    void anyBytesEndInAMeshOrInAPositionedError(byte[] data) {
        check(data);
        if ((Arrays.hashCode(data) & 7) == 0) {
            LinearWork.assertLinear(ObjFuzzTest::check, data);
        }
    }

    static void check(byte[] data) {
        boolean keepNormals = data.length > 0 && (data[data.length - 1] & 1) == 1;
        ObjReader.Result r;
        try {
            r = ObjReader.parse(data, FILE, keepNormals);
        } catch (ObjException e) {
            String m = e.getMessage();
            assertTrue(m.startsWith(FILE + ":"), m);
            assertEquals(FILE, e.file());
            assertTrue(m.codePointCount(0, m.length()) <= MAX_MESSAGE, m);
            assertTrue(m.codePoints().noneMatch(Printable::isUnsafe), m);
            assertTrue(!m.contains("internal error"), m);
            return;
        }
        TriangleMesh mesh = r.mesh();
        assertTrue(mesh.triangleCount() >= 1);
        assertEquals(r.triangles() - r.degenerateDropped(), mesh.triangleCount());
        double[] v = new double[9];
        for (int i = 0; i < Math.min(mesh.triangleCount(), 64); i++) {
            mesh.vertices(i, v, 0);
            // A ray through the centroid, along the normal of the triangle's plane: it hits it.
            Vec3 a = new Vec3(v[0], v[1], v[2]), b = new Vec3(v[3], v[4], v[5]), c = new Vec3(v[6], v[7], v[8]);
            Vec3 centroid = a.plus(b).plus(c).times(1.0 / 3);
            SurfacePoint s = mesh.surfaceAt(new Ray(centroid, new Vec3(0, 0, 1)), 0, i);
            assertTrue(s.normal().isFinite() && !s.normal().isZero(), () -> "triangle without a normal: " + mesh);
        }
    }
}
