package raytracer.lang;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import raytracer.geometry.Sphere;
import raytracer.scene.Scene;

/** {@code include}: files read relative to the including file, cycles, double includes, and errors with their chain. */
class IncludeTest {

    @TempDir
    Path dir;

    private Path write(String name, String text) throws IOException {
        Path p = dir.resolve(name);
        Files.createDirectories(p.getParent());
        Files.writeString(p, text);
        return p;
    }

    private List<SceneError> errors(Path scene) {
        return assertThrows(SceneException.class, () -> SceneParser.parse(scene)).errors();
    }

    @Test
    void anIncludedFileIsReadRelativeToTheIncludingFileAndRunsInItsScope() throws Exception {
        write("lib/materials.scene", "material stone { kd 0.5 }\ninclude \"sizes/radius.scene\"\n");
        write("lib/sizes/radius.scene", "let r = 0.25 * scale_factor\n");
        Path main = write("main.scene", "let scale_factor = 2\ninclude \"lib/materials.scene\"\n"
                + "sphere { center <0, 0, 0>  radius r  material stone }\n");
        Scene s = SceneParser.parse(main);
        assertEquals(0.5, ((Sphere) s.objects().get(0).shape()).radius());
        assertEquals(0.5, ((raytracer.shading.WhittedMaterial) s.objects().get(0).material()).kd());
    }

    @Test
    void aMeshInAnIncludedFileIsReadRelativeToThatFile() throws Exception {
        write("models/lib/cube.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        write("models/lib/objects.scene", "mesh { file \"cube.obj\" }\n");
        Path main = write("main.scene", "include \"models/lib/objects.scene\"\n");
        assertEquals(1, SceneParser.parse(main).objects().size());
    }

    @Test
    void anErrorInAMacroOfAnIncludedFileNamesTheCallAndTheInclude() throws Exception {
        write("pillars.scene", """
                material stone { }

                macro pillar(x, h) {
                    sphere { center <x, -1 + h, -4>  radius h - 3.2  material stone }
                }
                """);
        Path main = write("scene.scene", """
                let r = 0.5
                include "pillars.scene"
                pillar(-2, 3)
                """);
        List<SceneError> e = errors(main);
        assertEquals(1, e.size());
        String pillars = dir.resolve("pillars.scene").toString();
        assertEquals(pillars + ":4:45: radius must be positive, found -0.20000000000000018\n"
                + "        sphere { center <x, -1 + h, -4>  radius h - 3.2  material stone }\n"
                + "                                                ^^^^^^^\n"
                + "  in macro 'pillar' called from " + main + ":3:1 (x = -2, h = 3)\n"
                + "  in file included from " + main + ":2:1", e.get(0).format());
    }

    @Test
    void theNameOfAnIncludedFileIsRelativeToTheNameOfTheIncludingOne() {
        assertEquals("scenes/materials.scene", SceneBuilder.displayName("scenes/room.scene", "materials.scene"));
        assertEquals("scenes/lib/m.scene", SceneBuilder.displayName("scenes/room.scene", "./lib/m.scene"));
        assertEquals("m.scene", SceneBuilder.displayName("scenes/room.scene", "../m.scene"));
        assertEquals("m.scene", SceneBuilder.displayName("room.scene", "m.scene"));
        assertEquals("/abs/m.scene", SceneBuilder.displayName("room.scene", "/abs/m.scene"));
    }

    @Test
    void anIncludeCycleIsAnErrorThatNamesTheFilesOfTheCycle() throws Exception {
        write("a.scene", "include \"b.scene\"\nsphere { center <0, 0, 0>  radius 1 }\n");
        write("b.scene", "include \"c.scene\"\n");
        write("c.scene", "include \"a.scene\"\n");
        List<SceneError> e = errors(dir.resolve("a.scene"));
        assertEquals(1, e.size());
        String a = dir.resolve("a.scene").toString(), b = dir.resolve("b.scene").toString(),
                c = dir.resolve("c.scene").toString();
        assertEquals("include cycle: " + a + " includes " + b + ", which includes " + c + ", which includes " + a,
                e.get(0).message());
        assertEquals(c, e.get(0).file());
        assertEquals("1:9+9", e.get(0).line() + ":" + e.get(0).column() + "+" + e.get(0).length());
        assertEquals(List.of("in file included from " + b + ":1:1", "in file included from " + a + ":1:1"),
                e.get(0).chain().stream().map(SceneError.Origin::describe).toList());
    }

    @Test
    void aFileThatIncludesItselfIsACycleToo() throws Exception {
        Path self = write("self.scene", "include \"self.scene\"\n");
        assertEquals(List.of("include cycle: " + self + " includes itself"),
                errors(self).stream().map(SceneError::message).toList());
        // also when the text is given with its name, as the window does
        SceneException e = assertThrows(SceneException.class,
                () -> SceneParser.parse("include \"self.scene\"\n", self.toString(), dir));
        assertEquals(List.of("include cycle: " + self + " includes itself"),
                e.errors().stream().map(SceneError::message).toList());
    }

    @Test
    void aFileMayBeIncludedTwiceButItsMaterialsAreDefinedOnce() throws Exception {
        write("consts.scene", "let r = 0.5\n");
        Path ok = write("ok.scene", "for i in 1 .. 2 { include \"consts.scene\"  sphere { center <i, 0, 0>  radius r } }\n");
        assertEquals(2, SceneParser.parse(ok).objects().size());

        write("materials.scene", "// materials\nmaterial chrome { ks 0.8 }\n");
        Path twice = write("twice.scene", "include \"materials.scene\"\ninclude \"materials.scene\"\n");
        List<SceneError> e = errors(twice);
        assertEquals(1, e.size());
        String materials = dir.resolve("materials.scene").toString();
        assertEquals(materials + ":2:10: duplicate material 'chrome' (the first is defined at 2:10, in file included "
                + "from " + twice + ":1:1)\n"
                + "    material chrome { ks 0.8 }\n"
                + "             ^^^^^^\n"
                + "  in file included from " + twice + ":2:1", e.get(0).format());
    }

    @Test
    void anUnreadableOrBrokenIncludedFileIsReportedAtItsInclude() throws Exception {
        Path main = write("main.scene", "include \"missing.scene\"\ninclude \"broken.scene\"\n");
        write("broken.scene", "sphere { center <0, 0 0>  radius 1 }\n");
        List<SceneError> e = errors(main);
        assertEquals(2, e.size());
        assertEquals("cannot read the included file \"missing.scene\": file not found", e.get(0).message());
        assertEquals(main.toString(), e.get(0).file());
        assertEquals(9, e.get(0).column());
        assertEquals("expected ',' but found '0' (a vector is written <x, y, z>)", e.get(1).message());
        assertEquals(dir.resolve("broken.scene").toString(), e.get(1).file());
        assertEquals(List.of("in file included from " + main + ":2:1"),
                e.get(1).chain().stream().map(SceneError.Origin::describe).toList());
        Files.createDirectories(dir.resolve("folder.scene"));
        assertEquals(List.of("cannot read the included file \"folder.scene\": it is a folder, not a file"),
                errors(write("f.scene", "include \"folder.scene\"")).stream().map(SceneError::message).toList());
    }

    @Test
    void errorsOfIncludedFilesAreListedAtTheirInclude() throws Exception {
        write("bad.scene", "sphere { center <0, 0, 0>  radius -1 }\n");
        Path main = write("main.scene", "ambient 2\ninclude \"bad.scene\"\nbackground 3\n");
        assertEquals(List.of("main.scene:1", "bad.scene:1", "main.scene:3"),
                errors(main).stream().map(x -> Path.of(x.file()).getFileName() + ":" + x.line()).toList());
    }

    @Test
    void anErrorSeenFromTheIncludingFileIsAtTheInclude() throws Exception {
        write("bad.scene", "sphere { center <0, 0, 0>  radius -1 }\n");
        Path main = write("main.scene", "\n  include \"bad.scene\"\n");
        SceneError e = errors(main).get(0);
        SceneError seen = e.seenFrom(main.toString());
        assertEquals(main.toString(), seen.file());
        assertEquals("2:3+19", seen.line() + ":" + seen.column() + "+" + seen.length());
        assertEquals("in " + dir.resolve("bad.scene") + ":1:35: radius must be positive, found -1", seen.message());
        assertEquals(e, e.seenFrom(e.file()));
        assertEquals(null, e.seenFrom("other.scene"));
    }

    // ------------------------------------------------------- read as the scene file is read

    @Test
    void anIncludedFileIsCheckedAsTheSceneFileIs() throws Exception {
        // larger than a scene file may be: refused from its size, before it is read (a sparse file)
        try (java.io.RandomAccessFile f = new java.io.RandomAccessFile(dir.resolve("big.scene").toFile(), "rw")) {
            f.setLength(SceneParser.MAX_FILE_BYTES + 1);
        }
        Files.write(dir.resolve("latin1.scene"), new byte[] {'l', 'e', 't', ' ', 'x', ' ', '=', ' ', '1', (byte) 0xe9});
        Path main = write("main.scene", "include \"big.scene\"\ninclude \"latin1.scene\"\n");
        assertEquals(List.of("1:9: cannot read the included file \"big.scene\": it is 16.0 MiB, more than the 16 MiB a "
                        + "scene file may have",
                "2:9: cannot read the included file \"latin1.scene\": not a text file in UTF-8"),
                errors(main).stream().map(x -> x.line() + ":" + x.column() + ": " + x.message()).toList());
    }

    @Test
    void aNamedPipeIsNotOpenedAsAnIncludedFile() throws Exception {
        Path fifo = dir.resolve("pipe.scene");
        org.junit.jupiter.api.Assumptions.assumeTrue(raytracer.input.Fifos.make(fifo), "cannot make a named pipe here");
        // Reading it would wait for a writer forever: its kind is checked before it is opened.
        Path main = write("main.scene", "include \"pipe.scene\"\n");
        assertEquals(List.of("cannot read the included file \"pipe.scene\": it is a named pipe (FIFO), not a regular file"),
                errors(main).stream().map(SceneError::message).toList());
    }

    @Test
    void theFilesReadAreTheSceneFileItsIncludesAndTheirMeshes() throws Exception {
        write("lib/cube.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        write("lib/objects.scene", "mesh { file \"cube.obj\" }\ninclude \"../sizes.scene\"\n");
        write("sizes.scene", "let r = 0.5\n");
        Path main = write("main.scene", "include \"lib/objects.scene\"\nsphere { center <0, 0, 0>  radius r }\n");
        SceneParser.Parsed p = SceneParser.parseFile(main);
        assertEquals(2, p.scene().objects().size());
        assertEquals(List.of(main, dir.resolve("lib/objects.scene"), dir.resolve("lib/cube.obj"), dir.resolve("sizes.scene")),
                p.files());
    }

    @Test
    void aSceneAndTheFilesItIncludesTravelAsDataAndBuildWhereNoneOfThemIs() throws Exception {
        write("lib/cube.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        write("lib/objects.scene", "mesh { file \"cube.obj\" }\ninclude \"../sizes.scene\"\n");
        write("sizes.scene", "let r = 0.5 + clock\n");
        Path main = write("main.scene", "animation { frames 3 }\ninclude \"lib/objects.scene\"\n"
                + "sphere { center <0, 0, 0>  radius r }\n");
        SceneSource source = SceneSource.read(main);
        for (int k = 1; k <= 3; k++) {
            source.scene(new raytracer.scene.Frame(k, 3));
        }
        // every file read, by its name relative to the scene's folder, whoever includes it
        assertEquals(List.of("lib/objects.scene", "lib/cube.obj", "sizes.scene"), List.copyOf(source.files().keySet()));
        SceneSource shipped = SceneSource.of(source.text(), source.fileName(), source.files());
        for (String f : List.of("lib/cube.obj", "lib/objects.scene", "sizes.scene", "main.scene")) {
            Files.delete(dir.resolve(f));
        }
        Scene last = shipped.scene(new raytracer.scene.Frame(3, 3));
        assertEquals(2, last.objects().size());
        assertEquals(1, ((raytracer.geometry.TriangleMesh) last.objects().get(0).shape()).triangleCount());
        assertEquals(1.5, ((Sphere) last.objects().get(1).shape()).radius()); // 0.5 + clock, clock 1 at the last frame
        // a file that did not travel is not there
        SceneException e = assertThrows(SceneException.class,
                () -> SceneSource.of("include \"other.scene\"", "x.scene", source.files()).scene(raytracer.scene.Frame.STILL));
        assertEquals("cannot read the included file \"other.scene\": no such file", e.errors().get(0).message());
    }

    @Test
    void onlyAFileNamedLikeASceneFileIsIncludedSoThatNoOtherFileIsQuoted() throws Exception {
        // An included file's errors quote its lines: a file of secrets named by a scene would be shown.
        write("secret.txt", "root:$6$hash:19000:0:99999:7:::\n");
        Path main = write("main.scene", "include \"secret.txt\"\n");
        List<SceneError> e = errors(main);
        assertEquals(List.of("include reads scene files, whose names end in .scene: \"secret.txt\" is not one"),
                e.stream().map(SceneError::message).toList());
        assertEquals(main.toString(), e.get(0).file());
        // and it is not even read
        SceneSource source = SceneSource.read(main);
        assertThrows(SceneException.class, () -> source.scene(raytracer.scene.Frame.STILL));
        assertEquals(java.util.Map.of(), source.files());
    }
}
