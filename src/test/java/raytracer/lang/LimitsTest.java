package raytracer.lang;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import raytracer.input.InputFiles;
import raytracer.scene.Frame;

/**
 * The bounds of running a scene: objects made (against the memory), statements and computations
 * in all, and files included one inside another. Each is an error at the statement that passes
 * it, and the rest of the scene is not run. The bounds are given small here, as the fuzz test
 * gives them; the program's own are checked by their arithmetic and, on a small heap, by
 * {@code raytracer.cli.LanguageCommandTest}.
 */
class LimitsTest {

    @TempDir
    Path dir;

    private static List<SceneError> errors(String source, SceneBuilder.Limits limits) {
        return assertThrows(SceneException.class, () -> SceneParser.compile(source, "t.scene",
                SceneFiles.folder(Path.of("."), new InputFiles()), Frame.STILL, limits)).errors();
    }

    @Test
    void aLoopThatMakesMoreObjectsThanTheMemoryHoldsStopsAtTheStatementThatPassesTheLimit() {
        List<SceneError> e = errors("for i in 1 .. 10000000 {\n  sphere { center <i, 0, 0>  radius 1 }\n}",
                new SceneBuilder.Limits(SceneBuilder.MAX_STEPS, SceneBuilder.MAX_EVALUATIONS, 1000));
        assertEquals(1, e.size());
        SceneError err = e.get(0);
        assertEquals("2:3+6", err.line() + ":" + err.column() + "+" + err.length(), err.format());
        assertTrue(err.message().startsWith("the scene makes more than 1000 objects (a mesh counts its triangles), "
                + "more than Java's memory of "), err.message());
        assertTrue(err.message().endsWith(" MB holds with their render: give it more, e.g. java -Xmx8g -jar ..."),
                err.message());
    }

    @Test
    void aMeshCountsItsTriangles() throws IOException {
        // 4 triangles a mesh: the third mesh passes 10 objects
        Files.writeString(dir.resolve("tetra.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
        SceneException e = assertThrows(SceneException.class, () -> SceneParser.compile(
                "for i in 1 .. 5 { mesh { file \"tetra.obj\" } }", "t.scene", SceneFiles.folder(dir, new InputFiles()),
                Frame.STILL, new SceneBuilder.Limits(100, 1000, 10)));
        assertEquals(1, e.errors().size());
        assertTrue(e.errors().get(0).message().startsWith("the scene makes more than 10 objects"));
        assertEquals(19, e.errors().get(0).column());
    }

    @Test
    void asManyObjectsAsTheLimitAreAllowed() throws Exception {
        SceneParser.Result r = SceneParser.compile("for i in 1 .. 1000 { sphere { center <i, 0, 0>  radius 1 } }",
                "t.scene", SceneFiles.folder(Path.of("."), new InputFiles()), Frame.STILL,
                new SceneBuilder.Limits(1000, 1_000_000, 1000));
        assertEquals(1000, r.scene().objects().size());
    }

    @Test
    void theObjectsAllowedAreThreeQuartersOfTheHeapAtFiveHundredAndTwelveBytesEach() {
        assertEquals(512, SceneBuilder.BYTES_PER_OBJECT);
        // 4 GiB: 3 GiB for objects, 3 * 2^30 / 2^9 = 3 * 2^21
        assertEquals(6_291_456, SceneBuilder.Limits.objectsFor(4L << 30));
        // 256 MiB: 192 MiB, 192 * 2^20 / 2^9 = 393,216
        assertEquals(393_216, SceneBuilder.Limits.objectsFor(256L << 20));
        assertEquals(SceneBuilder.MAX_OBJECTS, SceneBuilder.Limits.objectsFor(Long.MAX_VALUE));
        assertEquals(SceneBuilder.Limits.objectsFor(Runtime.getRuntime().maxMemory()),
                SceneBuilder.Limits.standard().objects());
        assertEquals(SceneBuilder.MAX_STEPS, SceneBuilder.Limits.standard().steps());
        assertEquals(SceneBuilder.MAX_EVALUATIONS, SceneBuilder.Limits.standard().evaluations());
    }

    @Test
    void aSceneThatComputesTooMuchStopsWhereItPassesTheLimit() {
        // The loop is one statement and its bounds two computations: 3. Each iteration runs the let
        // and computes i * 2 (the product, i and 2): 4. After 249 iterations, 999; the let of the
        // 250th is the 1000th and its product the 1001st.
        List<SceneError> e = errors("for i in 1 .. 1000000 {\n  let a = i * 2\n}",
                new SceneBuilder.Limits(SceneBuilder.MAX_STEPS, 1000, 1000));
        assertEquals(List.of("2:11: the scene runs more than 1000 statements and computations in all: stopped here"),
                e.stream().map(x -> x.line() + ":" + x.column() + ": " + x.message()).toList());
    }

    @Test
    void eachPartOfAValueCounts() {
        // The loop and its bounds: 3. Each iteration runs the let (1), computes max (1) and its 50
        // arguments (50): 52. After 19 iterations, 991; the 20th's let and max make 993, and its 8th
        // argument is the 1001st.
        String line = "for i in 1 .. 10000 { let m = max(" + "1, ".repeat(49) + "1) }";
        List<SceneError> e = errors(line, new SceneBuilder.Limits(SceneBuilder.MAX_STEPS, 1000, 1000));
        assertEquals(1, e.size());
        assertEquals("the scene runs more than 1000 statements and computations in all: stopped here",
                e.get(0).message());
        assertEquals(line.indexOf("max(") + 4 + 1 + 3 * 7, e.get(0).column());
    }

    @Test
    void filesIncludedMoreThanAHundredDeepAreAnError() throws IOException {
        for (int i = 0; i <= 101; i++) {
            Files.writeString(dir.resolve("f" + i + ".scene"), "include \"f" + (i + 1) + ".scene\"\n");
        }
        Path top = dir.resolve("f0.scene");
        List<SceneError> e = assertThrows(SceneException.class, () -> SceneParser.parse(top)).errors();
        assertEquals(1, e.size());
        // the scene file f0 and 100 included files (f1 to f100) are open; f100's include is one more
        assertEquals(dir.resolve("f100.scene").toString(), e.get(0).file());
        assertEquals("files are included more than 100 deep: an included file may include others, up to that depth",
                e.get(0).message());
        assertEquals(100, e.get(0).chain().size());
    }

    @Test
    void aSceneRunOnAThreadThatIsInterruptedStopsWithAnError() throws Exception {
        // ten million iterations would take seconds: the thread is interrupted once it has begun
        String text = "for i in 1 .. 10000000 {\n  let a = i * 2\n}\nsphere { center <0, 0, 0>  radius 1 }\n";
        java.util.concurrent.atomic.AtomicReference<Object> outcome = new java.util.concurrent.atomic.AtomicReference<>();
        java.util.concurrent.CountDownLatch started = new java.util.concurrent.CountDownLatch(1);
        Thread t = new Thread(() -> {
            started.countDown();
            try {
                outcome.set(SceneParser.parse(text, "t.scene", Path.of(".")));
            } catch (SceneException e) {
                outcome.set(e);
            }
        });
        t.start();
        started.await();
        t.interrupt();
        t.join(60_000);
        assertTrue(outcome.get() instanceof SceneException, () -> String.valueOf(outcome.get()));
        assertEquals(List.of("the scene stopped being read: its thread was interrupted"),
                ((SceneException) outcome.get()).errors().stream().map(SceneError::message).toList());
    }
}
