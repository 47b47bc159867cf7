package raytracer.cluster;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.util.Map;
import org.apache.spark.network.TransportContext;
import org.apache.spark.network.client.TransportClient;
import org.apache.spark.network.client.TransportClientBootstrap;
import org.apache.spark.network.crypto.AuthClientBootstrap;
import org.apache.spark.network.sasl.SecretKeyHolder;
import org.apache.spark.network.server.NoOpRpcHandler;
import org.apache.spark.network.util.MapConfigProvider;
import org.apache.spark.network.util.TransportConf;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import org.apache.spark.SparkConf;
import org.apache.spark.api.java.JavaSparkContext;
import org.apache.spark.scheduler.SparkListener;
import org.apache.spark.scheduler.SparkListenerTaskStart;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;
import raytracer.cli.RenderOptions;
import raytracer.cli.RenderPlan;
import raytracer.lang.SceneParser;
import raytracer.lang.SceneSource;
import raytracer.scene.Frame;
import raytracer.scene.Scene;

/**
 * Renders through Spark in local mode ({@code local[2]}: two task threads in this JVM, with the
 * job's closures and broadcasts serialized as on a cluster) and compares every image bit for bit
 * with the desktop renderer's.
 */
class SparkLocalTest {

    private static JavaSparkContext sc;
    private static final AtomicInteger tasksStarted = new AtomicInteger();

    @TempDir
    Path dir;

    @BeforeAll
    static void startSpark() {
        SparkConf conf = new SparkConf().setMaster("local[2]").setAppName("SparkLocalTest");
        assertEquals(null, SecureDefaults.apply(conf));
        assertEquals("true", conf.get("spark.authenticate"));
        sc = new JavaSparkContext(conf);
        sc.setLogLevel("WARN");
        sc.sc().addSparkListener(new SparkListener() {
            @Override
            public void onTaskStart(SparkListenerTaskStart taskStart) {
                tasksStarted.incrementAndGet();
            }
        });
    }

    @AfterAll
    static void stopSpark() {
        if (sc != null) {
            sc.close();
        }
    }

    private static RenderOptions options(String... args) {
        RenderOptions o = new RenderOptions();
        new CommandLine(o).parseArgs(args);
        return o;
    }

    private static String render(RenderPlan plan, raytracer.lang.FrameScenes shipped, boolean resume, int bandRows)
            throws Exception {
        StringWriter err = new StringWriter();
        ClusterRender.render(sc, plan, shipped, resume, bandRows, new PrintWriter(err, true), false);
        return err.toString();
    }

    @Test
    void aTwelveFrameAnimationIsBitIdenticalToTheLocalRenderFrameByFrame() throws Exception {
        OrbitingScene scenes = new OrbitingScene(96, 72, 12, 1, 0.05);
        String pattern = dir.resolve("frame-##.png").toString();
        RenderPlan plan = RenderPlan.make(scenes, "orbit", options("orbit", "-o", pattern));
        assertEquals(12, plan.frames().size());
        String report = render(plan, scenes, false, 0);
        List<int[]> seen = new ArrayList<>();
        for (int k = 1; k <= 12; k++) {
            Path file = dir.resolve(String.format("frame-%02d.png", k));
            assertTrue(report.contains(file.toString()), report);
            Frames.assertSameAsLocal(scenes.scene(new Frame(k, 12)), file);
            seen.add(Frames.pixels(javax.imageio.ImageIO.read(file.toFile())));
        }
        // The frames differ from each other: the camera moves.
        assertFalse(java.util.Arrays.equals(seen.get(0), seen.get(11)));
        assertFalse(java.util.Arrays.equals(seen.get(5), seen.get(6)));
    }

    @Test
    void resumeRendersOnlyTheFramesThatAreMissingOrCutShort() throws Exception {
        OrbitingScene scenes = new OrbitingScene(64, 48, 6, 1, 0);
        String pattern = dir.resolve("f###.png").toString();
        render(RenderPlan.make(scenes, "orbit", options("orbit", "-o", pattern, "--frames", "1-6")), scenes, false, 0);
        Files.delete(dir.resolve("f002.png"));
        byte[] whole = Files.readAllBytes(dir.resolve("f005.png"));
        Files.write(dir.resolve("f005.png"), java.util.Arrays.copyOf(whole, whole.length / 2));
        long kept = Files.getLastModifiedTime(dir.resolve("f001.png")).toMillis();
        int before = tasksStarted.get();
        String report = render(RenderPlan.make(scenes, "orbit", options("orbit", "-o", pattern, "--resume")), scenes,
                true, 0);
        assertEquals(2, tasksStarted.get() - before, report);
        assertTrue(report.contains("4 of 6 frames already written"), report);
        assertEquals(kept, Files.getLastModifiedTime(dir.resolve("f001.png")).toMillis());
        for (int k = 1; k <= 6; k++) {
            Frames.assertSameAsLocal(scenes.scene(new Frame(k, 6)), dir.resolve(String.format("f%03d.png", k)));
        }
    }

    @Test
    void aStillInBandsOfTileRowsIsTheLocalImageBitForBit() throws Exception {
        // Adaptive sampling decides from neighbouring pixels: the bands must not change a decision.
        OrbitingScene scenes = new OrbitingScene(100, 150, 1, 1, 0.02);
        Path out = dir.resolve("still.png");
        RenderPlan plan = RenderPlan.make(scenes, "still", options("still", "-o", out.toString()));
        int before = tasksStarted.get();
        render(plan, scenes, false, 1);
        assertEquals(5, tasksStarted.get() - before); // 150 rows: 5 bands of one tile row
        Frames.assertSameAsLocal(scenes.scene(Frame.STILL), out);
    }

    @Test
    void theSceneTextAndItsMeshTravelWithTheJobAndNotTheirPaths() throws Exception {
        Path folder = Files.createDirectory(dir.resolve("scene"));
        Files.writeString(folder.resolve("tetra.obj"), """
                v 0 0 0
                v 1 0 0
                v 0 1 0
                v 0 0 1
                f 1 3 2
                f 1 2 4
                f 1 4 3
                f 2 3 4
                """);
        Path file = folder.resolve("mesh.scene");
        Files.writeString(file, """
                image { width 80 height 60 }
                light directional { direction <1, 1, 1>  intensity 1 }
                mesh { file "tetra.obj" rotate <20, 30, 0> translate <0, -0.3, -2> }
                """);
        Scene expected = SceneParser.parse(file);
        SceneSource source = SceneSource.read(file);
        Path out = dir.resolve("mesh.png");
        RenderPlan plan = RenderPlan.make(source, file.toString(), options(file.toString(), "-o", out.toString()));
        plan.check(plan.frames());
        ShippedScene shipped = new ShippedScene(source);
        assertEquals(1, shipped.fileCount());
        // The executors cannot read the scene's folder: it is gone.
        Files.delete(folder.resolve("tetra.obj"));
        Files.delete(file);
        Files.delete(folder);
        render(plan, shipped, false, 1);
        Frames.assertSameAsLocal(expected, out);
    }

    @Test
    void anAnimatedSceneFileWrittenByTheExecutorsToASharedUriGivesTheLocalFrames() throws Exception {
        // Each frame is built on an executor from the shipped text, with the clock of its frame: the
        // sphere moves right by 2 * clock, and the background's red is the clock.
        Path file = dir.resolve("anim.scene");
        Files.writeString(file, """
                animation { frames 3  fps 12 }
                image { width 64  height 48 }
                background rgb(clock, frame / 4, 0)
                light directional { direction <1, 1, 1>  intensity 1 }
                sphere { center <-1 + 2 * clock, 0, -3>  radius 0.5 }
                """);
        SceneSource source = SceneSource.read(file);
        Path shared = Files.createDirectory(dir.resolve("shared"));
        String uri = shared.toUri() + "f-##.png";
        RenderPlan plan = RenderPlan.make(source, file.toString(), options(file.toString(), "-o", uri));
        plan.check(plan.frames());
        render(plan, new ShippedScene(source), false, 0);
        // With 3 frames the clock is (frame - 1) / 2: 0, 0.5, 1. The corner pixel is background,
        // rgb(clock, frame / 4, 0): red round(255 (k - 1) / 2), green round(255 k / 4).
        int[][] corner = {{0, 64}, {128, 128}, {255, 191}};
        for (int k = 1; k <= 3; k++) {
            Path f = shared.resolve(String.format("f-%02d.png", k));
            Frames.assertSameAsLocal(SceneParser.parse(file, new Frame(k, 3)), f);
            int rgb = javax.imageio.ImageIO.read(f.toFile()).getRGB(0, 0);
            assertEquals(corner[k - 1][0], (rgb >> 16) & 0xff, f.toString());
            assertEquals(corner[k - 1][1], (rgb >> 8) & 0xff, f.toString());
        }
        // the sphere, at x = -1, 0 and 1 on the axis of the camera's view at distance 3: the middle
        // of the image is the sphere in frame 2 only (the sky's colour in frames 1 and 3)
        for (int k = 1; k <= 3; k++) {
            java.awt.image.BufferedImage image = javax.imageio.ImageIO.read(shared.resolve(String.format("f-%02d.png", k))
                    .toFile());
            boolean background = image.getRGB(32, 24) == image.getRGB(0, 0);
            assertEquals(k != 2, background, "frame " + k);
        }
        try (var files = Files.list(shared)) {
            assertEquals(3, files.count(), "no temporary or checksum file is left");
        }
    }

    @Test
    void theFilesASceneIncludesAndTheirMeshesTravelWithTheJob() throws Exception {
        Path folder = Files.createDirectory(dir.resolve("with-includes"));
        Files.createDirectories(folder.resolve("lib"));
        Files.writeString(folder.resolve("lib/tetra.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                + "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
        Files.writeString(folder.resolve("lib/objects.scene"), """
                include "../materials.scene"
                macro tetra(x) { mesh { file "tetra.obj"  rotate <20, 30, 0>  translate <x, -0.3, -2>  material clay } }
                """);
        Files.writeString(folder.resolve("materials.scene"), "material clay { color rgb(0.8, 0.5, 0.3) }\n");
        Path file = folder.resolve("scene.scene");
        Files.writeString(file, """
                image { width 80  height 60 }
                light directional { direction <1, 1, 1>  intensity 1 }
                include "lib/objects.scene"
                tetra(-0.8)  tetra(0.4)
                """);
        Scene expected = SceneParser.parse(file);
        assertEquals(2, expected.objects().size());
        SceneSource source = SceneSource.read(file);
        Path out = dir.resolve("includes.png");
        RenderPlan plan = RenderPlan.make(source, file.toString(), options(file.toString(), "-o", out.toString()));
        plan.check(plan.frames());
        ShippedScene shipped = new ShippedScene(source);
        // the two included files and the mesh, by their names relative to the scene's folder
        assertEquals(3, shipped.fileCount());
        assertEquals(List.of("lib/objects.scene", "materials.scene", "lib/tetra.obj"), List.copyOf(source.files().keySet()));
        try (var walk = Files.walk(folder)) {
            for (Path p : walk.sorted(java.util.Comparator.reverseOrder()).toList()) {
                Files.delete(p); // the executors cannot read the scene's folder: it is gone
            }
        }
        render(plan, shipped, false, 1);
        Frames.assertSameAsLocal(expected, out);
    }

    @Test
    void aSceneErrorIsReportedOnceAtTheDriverBeforeAnyTaskStarts() throws IOException {
        Path file = dir.resolve("bad.scene");
        Files.writeString(file, "sphere { radius -1 }\nlight { direction <0, 0, 0> }\n");
        int before = tasksStarted.get();
        StringWriter err = new StringWriter();
        int code = ClusterMain.run(new SparkConf().setMaster("local[2]"),
                new String[] {file.toString(), "-o", dir.resolve("x.png").toString()}, new PrintWriter(new StringWriter()),
                new PrintWriter(err, true));
        assertEquals(2, code, err.toString());
        String[] lines = err.toString().split("\n");
        assertTrue(lines[0].startsWith(file + ":1:"), err.toString());
        assertTrue(err.toString().contains(file + ":2:"), err.toString());
        assertTrue(lines[lines.length - 1].matches("\\d+ errors in " + java.util.regex.Pattern.quote(file.toString())),
                err.toString());
        assertEquals(1, err.toString().split("errors in", -1).length - 1, "reported once: " + err);
        assertEquals(before, tasksStarted.get());
        assertFalse(Files.exists(dir.resolve("x.png")));
    }

    /** A client of the driver's RPC port that authenticates with {@code secret}, or not at all when null. */
    private static TransportClient connect(String secret) throws Exception {
        TransportConf conf = new TransportConf("rpc", new MapConfigProvider(Map.of()));
        TransportContext context = new TransportContext(conf, new NoOpRpcHandler());
        List<TransportClientBootstrap> bootstraps = secret == null ? List.of()
                : List.of(new AuthClientBootstrap(conf, "sparkSaslUser", new SecretKeyHolder() {
                    @Override
                    public String getSaslUser(String appId) {
                        return "sparkSaslUser";
                    }

                    @Override
                    public String getSecretKey(String appId) {
                        return secret;
                    }
                }));
        int port = Integer.parseInt(sc.getConf().get("spark.driver.port"));
        return context.createClientFactory(bootstraps).createClient("127.0.0.1", port);
    }

    @Test
    void theDriversPortTalksOnlyToClientsThatKnowTheSecret() throws Exception {
        String secret = sc.env().securityManager().getSecretKey();
        assertTrue(secret != null && secret.length() >= 32, "Spark made a secret for the local run");
        // Knowing the secret, a client gets in (the check below is not one that always fails).
        connect(secret).close();
        // With a wrong secret, the handshake fails.
        assertThrows(Exception.class, () -> connect("not-" + secret).close());
        // Without authentication, the connection opens but no request is answered.
        TransportClient plain = connect(null);
        try {
            assertThrows(Exception.class, () -> plain.sendRpcSync(ByteBuffer.wrap(new byte[] {1, 2, 3}), 5000));
        } finally {
            plain.close();
        }
    }

    @Test
    void theSecureDefaultsRefuseAClusterWithoutASecret() {
        SparkConf conf = new SparkConf().setMaster("spark://127.0.0.1:7077");
        String why = SecureDefaults.apply(conf);
        assertNotEquals(null, why);
        assertTrue(why.contains("spark.authenticate.secret"), why);
        assertEquals("false", conf.get("spark.ui.enabled"));
        assertEquals(null, SecureDefaults.apply(new SparkConf().setMaster("spark://127.0.0.1:7077")
                .set("spark.authenticate.secret", "s3cret")));
        assertEquals(null, SecureDefaults.apply(new SparkConf().setMaster("spark://127.0.0.1:7077")
                .set("spark.authenticate", "false")));
    }
}
