package raytracer.lang;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assumptions.assumeFalse;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import raytracer.math.Vec3;
import raytracer.geometry.Sphere;
import raytracer.scene.Scene;

/** Reading scene files: errors carry the file's name; an unreadable file is one error at 1:1. */
class SceneFileTest {

    @TempDir
    Path dir;

    private static SceneError onlyError(Path file) {
        List<SceneError> errors = assertThrows(SceneException.class, () -> SceneParser.parse(file)).errors();
        assertEquals(1, errors.size());
        return errors.get(0);
    }

    @Test
    void aFileIsReadAndBuilt() throws Exception {
        Path file = Files.writeString(dir.resolve("one.scene"), "sphere { center <1, 2, 3> radius 4 }\n");
        Scene s = SceneParser.parse(file);
        Sphere sphere = (Sphere) s.objects().get(0).shape();
        assertEquals(new Vec3(1, 2, 3), sphere.center());
        assertEquals(4, sphere.radius());
    }

    @Test
    void errorsInAFileAreReportedUnderTheNameItWasGivenBy() throws IOException {
        Path file = Files.writeString(dir.resolve("bad.scene"), "\n\nsphere { center <0, 0, 0> radius 0 }\n");
        SceneError e = onlyError(file);
        assertEquals(file + ":3:34: radius must be positive, found 0\n"
                + "    sphere { center <0, 0, 0> radius 0 }\n"
                + "                                     ^", e.format());
    }

    @Test
    void aMissingFileIsOneErrorAtTheFirstLineAndColumn() {
        Path file = dir.resolve("absent.scene");
        SceneError e = onlyError(file);
        assertEquals(file + ":1:1: cannot read the scene file: file not found", e.format());
        assertEquals(1, e.line());
        assertEquals(1, e.column());
        assertNull(e.sourceLine());
    }

    @Test
    void aFolderIsNotAScene() {
        assertEquals(dir + ":1:1: cannot read the scene file: it is a folder, not a file", onlyError(dir).format());
    }

    @Test
    void aFileThatIsNotUtf8TextIsOneError() throws IOException {
        Path file = Files.write(dir.resolve("binary.scene"), new byte[] {'a', (byte) 0xff, (byte) 0xfe, 0, 1});
        assertEquals(file + ":1:1: cannot read the scene file: not a text file in UTF-8", onlyError(file).format());
    }

    @Test
    void anUnreadableFileIsOneError() throws IOException {
        Path file = Files.writeString(dir.resolve("locked.scene"), "ambient 0.5");
        file.toFile().setReadable(false, false);
        assumeFalse(Files.isReadable(file), "this user can read any file (root), so the case cannot be made");
        assertEquals(file + ":1:1: cannot read the scene file: not readable (permission denied)", onlyError(file).format());
    }

    @Test
    void utf8TextWithAccentsInCommentsIsRead() throws Exception {
        Path file = Files.write(dir.resolve("accents.scene"),
                "// sphère éclairée\nambient 0.25\n".getBytes(StandardCharsets.UTF_8));
        assertEquals(0.25, SceneParser.parse(file).ambient().r());
    }

    @Test
    void theEditorsReaderRefusesWhatTheParserRefuses() throws Exception {
        assertEquals("it is a folder, not a file",
                assertThrows(raytracer.input.InputException.class, () -> SceneParser.readText(dir)).getMessage());
        Path file = Files.writeString(dir.resolve("ok.scene"), "ambient 0.5\n");
        assertEquals("ambient 0.5\n", SceneParser.readText(file));
    }

    @Test
    void theFilesReadAreTheSceneAndItsMeshes() throws Exception {
        Files.copy(Path.of("src/test/resources/obj/no-final-newline.obj"), dir.resolve("m.obj"));
        Path file = Files.writeString(dir.resolve("s.scene"), "mesh { file \"m.obj\" }\nmesh { file \"m.obj\" }\n");
        SceneParser.Parsed p = SceneParser.parseFile(file);
        assertEquals(List.of(file, dir.resolve("m.obj"), dir.resolve("m.obj")), p.files());
        assertEquals(2, p.scene().objects().size());
    }
}
