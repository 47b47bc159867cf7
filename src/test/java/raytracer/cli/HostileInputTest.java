package raytracer.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.RandomAccessFile;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * Hostile input, end to end through {@code render}: the corpus of {@code src/test/resources/hostile}
 * (each scene with a {@code .expected} file must exit 2 printing exactly that; the others must
 * render), and the cases that need a file made at run time (a named pipe, a huge file, an output
 * that is an input). The reasons and the figures are in docs/reliability.md.
 */
class HostileInputTest {

    private static final Path CORPUS = Path.of("src/test/resources/hostile");

    @TempDir
    Path dir;

    record Run(int code, String out, String err) {
    }

    private static Run run(String... args) {
        StringWriter out = new StringWriter(), err = new StringWriter();
        int code = Main.run(args, new PrintWriter(out, true), new PrintWriter(err, true));
        return new Run(code, out.toString(), err.toString());
    }

    /** The corpus's scenes, but the one whose fix is the statement registry's (see below). */
    static Stream<String> corpusScenes() throws IOException {
        try (Stream<Path> s = Files.list(CORPUS)) {
            return s.map(p -> p.getFileName().toString()).filter(n -> n.endsWith(".scene"))
                    .sorted().toList().stream();
        }
    }

    @ParameterizedTest
    @MethodSource("corpusScenes")
    void everyCorpusSceneGivesItsExpectedReportOrRenders(String name) throws IOException {
        assumeTrue(!name.equals("mesh-special-files.scene") || Files.exists(Path.of("/proc/self/environ")),
                "no /proc here");
        Path expected = CORPUS.resolve(name.replace(".scene", ".expected"));
        Path out = dir.resolve("out.png");
        Run r = run("render", CORPUS.resolve(name).toString(), "-o", out.toString(), "--width", "16", "--height", "12");
        if (Files.exists(expected)) {
            assertEquals(2, r.code(), r.err());
            assertEquals(Files.readString(expected, StandardCharsets.UTF_8), r.err());
            assertFalse(Files.exists(out));
        } else {
            assertEquals(0, r.code(), r.err());
            assertTrue(Files.size(out) > 0);
        }
    }

    // ------------------------------------------------------------------ the report is bounded

    /** 30,000 errors on one 60 KB line: 100 listed, the line quoted once, cut; the rest counted. */
    @Test
    void thirtyThousandErrorsOnOneLineGiveABoundedReport() throws IOException {
        Path scene = Files.writeString(dir.resolve("dollars.scene"), "$ ".repeat(30_000) + "\n");
        Run r = run("render", scene.toString(), "-o", dir.resolve("out.png").toString());
        assertEquals(2, r.code());
        String[] lines = r.err().split("\n");
        // 100 headers, the excerpt and its carets, "... and 29900 more", the count
        assertEquals(104, lines.length, r.err());
        assertEquals(scene + ":1:1: unexpected character '$'", lines[0]);
        assertEquals(scene + ":1:199: unexpected character '$'", lines[99]);
        assertEquals("    " + "$ ".repeat(60) + "...", lines[100]);
        assertEquals("    " + "^ ".repeat(59) + "^", lines[101]);
        assertEquals("... and 29900 more errors not listed", lines[102]);
        assertEquals("30000 errors in " + scene, lines[103]);
    }

    /** A megabyte of mangled scene text: well under a megabyte of report, whatever the errors. */
    @Test
    void aMegabyteOfMangledSceneTextGivesAReportOfAFewKilobytes() throws IOException {
        String example = Files.readString(Path.of("src/test/resources/raytracer/lang/spec-example.scene"));
        Random random = new Random(14);
        StringBuilder text = new StringBuilder();
        String pieces = "{}<>()$=,\n \"#/*abc019";
        while (text.length() < 1 << 20) {
            char[] c = example.toCharArray();
            for (int i = 0; i < 50; i++) {
                c[random.nextInt(c.length)] = pieces.charAt(random.nextInt(pieces.length()));
            }
            text.append(c);
        }
        Path scene = Files.writeString(dir.resolve("mangled.scene"), text);
        Run r = run("render", scene.toString(), "-o", dir.resolve("out.png").toString());
        assertEquals(2, r.code());
        assertTrue(r.err().length() < 128 * 1024, () -> r.err().length() + " characters");
        assertTrue(r.err().contains(" more errors not listed\n"), r.err());
        assertFalse(r.err().contains("Exception") || r.err().contains("\tat "), r.err());
    }

    // ---------------------------------------------------------------- what is read, and how much

    @Test
    void aDeviceOrANamedPipeAsTheSceneIsRefusedWithoutReadingIt() throws Exception {
        assumeTrue(Files.exists(Path.of("/dev/zero")), "no /dev/zero here");
        Run zero = run("render", "/dev/zero", "-o", dir.resolve("out.png").toString());
        assertEquals(2, zero.code());
        assertEquals("/dev/zero:1:1: cannot read the scene file: it is a character device, not a regular file\n"
                + "1 error in /dev/zero\n", zero.err());

        Path fifo = dir.resolve("pipe.scene");
        assumeTrue(raytracer.input.Fifos.make(fifo), "cannot make a named pipe here");
        // Reading the pipe would wait for a writer forever: the kind is checked before opening it.
        Run pipe = run("render", fifo.toString(), "-o", dir.resolve("out.png").toString());
        assertEquals(2, pipe.code());
        assertEquals(fifo + ":1:1: cannot read the scene file: it is a named pipe (FIFO), not a regular file\n"
                + "1 error in " + fifo + "\n", pipe.err());
    }

    @Test
    void aNamedPipeAsAMeshIsRefusedWithoutReadingIt() throws Exception {
        Path fifo = dir.resolve("pipe.obj");
        assumeTrue(raytracer.input.Fifos.make(fifo), "cannot make a named pipe here");
        Path scene = Files.writeString(dir.resolve("s.scene"), "mesh { file \"pipe.obj\" }\n");
        Run r = run("render", scene.toString(), "-o", dir.resolve("out.png").toString());
        assertEquals(2, r.code());
        assertTrue(r.err().startsWith(scene + ":1:13: cannot load the mesh: pipe.obj: cannot read the file: it is a "
                + "named pipe (FIFO), not a regular file\n"), r.err());
    }

    @Test
    void aSymbolicLinkToAFileThatIsNoObjFileIsRefusedWithoutQuotingIt() throws Exception {
        Path link = dir.resolve("link.obj");
        Files.createSymbolicLink(link, CORPUS.resolve("passwd-like.txt").toAbsolutePath());
        Path scene = Files.writeString(dir.resolve("s.scene"), "mesh { file \"link.obj\" }\n");
        Run r = run("render", scene.toString(), "-o", dir.resolve("out.png").toString());
        assertEquals(2, r.code());
        assertTrue(r.err().startsWith(scene + ":1:13: cannot load the mesh: link.obj:1: not a Wavefront OBJ file"),
                r.err());
        assertFalse(r.err().contains("root") || r.err().contains("secret"), r.err());
    }

    /** A scene file above the limit is refused from its size (a sparse file: nothing is written or read). */
    @Test
    void aSceneFileAboveTheLimitIsRefusedFromItsSize() throws IOException {
        Path scene = dir.resolve("huge.scene");
        try (RandomAccessFile f = new RandomAccessFile(scene.toFile(), "rw")) {
            f.setLength(17L << 20);
        }
        Run r = run("render", scene.toString(), "-o", dir.resolve("out.png").toString());
        assertEquals(2, r.code());
        assertEquals(scene + ":1:1: cannot read the scene file: it is 17 MiB, more than the 16 MiB a scene file may "
                + "have\n1 error in " + scene + "\n", r.err());
    }

    /** A mesh file above the limit is refused from its size. */
    @Test
    void aMeshFileAboveTheLimitIsRefusedFromItsSize() throws IOException {
        Path mesh = dir.resolve("huge.obj");
        try (RandomAccessFile f = new RandomAccessFile(mesh.toFile(), "rw")) {
            f.setLength((1L << 30) + (1L << 29));
        }
        Path scene = Files.writeString(dir.resolve("s.scene"), "mesh { file \"huge.obj\" }\n");
        Run r = run("render", scene.toString(), "-o", dir.resolve("out.png").toString());
        assertEquals(2, r.code());
        assertTrue(r.err().startsWith(scene + ":1:13: cannot load the mesh: huge.obj: cannot read the file: it is "
                + "1.5 GiB, more than the 1 GiB a mesh file may have\n"), r.err());
    }

    // ------------------------------------------------------------------ the output is no input

    @Test
    void anOutputThatIsTheSceneFileIsRefusedAndTheSceneKept() throws IOException {
        Path scene = Files.writeString(dir.resolve("s.ppm"), "sphere { center <0, 0, -3>  radius 1 }\n");
        byte[] before = Files.readAllBytes(scene);
        Run r = run("render", scene.toString(), "-o", scene.toString(), "--width", "8", "--height", "6");
        assertEquals(2, r.code());
        assertEquals("error: the output " + scene + " is the scene file itself: writing the image would destroy it; "
                + "choose another output file\n", r.err());
        assertArrayEquals(before, Files.readAllBytes(scene));
        // the same file by another path: through "..", and through a hard link
        Path other = dir.resolve("sub");
        Files.createDirectory(other);
        Run dotdot = run("render", scene.toString(), "-o", other.resolve("../s.ppm").toString());
        assertEquals(2, dotdot.code());
        Path hardLink = Files.createLink(dir.resolve("link.ppm"), scene);
        Run linked = run("render", scene.toString(), "-o", hardLink.toString());
        assertEquals(2, linked.code());
        assertArrayEquals(before, Files.readAllBytes(scene));
    }

    @Test
    void anOutputThatIsAMeshOfTheSceneIsRefusedAndTheMeshKept() throws IOException {
        Path mesh = Files.copy(CORPUS.resolve("triangle.obj"), dir.resolve("m.ppm"));
        byte[] before = Files.readAllBytes(mesh);
        Path scene = Files.writeString(dir.resolve("s.scene"), "mesh { file \"m.ppm\" }\n");
        Run r = run("render", scene.toString(), "-o", mesh.toString(), "--width", "8", "--height", "6");
        assertEquals(2, r.code());
        assertEquals("error: the output " + mesh + " is a file the scene reads (" + dir.resolve("m.ppm")
                + "): writing the image would destroy it; choose another output file\n", r.err());
        assertArrayEquals(before, Files.readAllBytes(mesh));
    }

    @Test
    void anOutputBesideTheSceneIsWritten() throws IOException {
        Path scene = Files.writeString(dir.resolve("s.scene"), "sphere { center <0, 0, -3>  radius 1 }\n");
        Path out = Files.writeString(dir.resolve("old.ppm"), "an older image");
        Run r = run("render", scene.toString(), "-o", out.toString(), "--width", "8", "--height", "6");
        assertEquals(0, r.code(), r.err());
        assertEquals('6', Files.readAllBytes(out)[1]);
    }

}
