package raytracer.cluster;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.SecureRandom;
import java.util.HexFormat;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import org.apache.spark.SparkConf;
import org.apache.spark.Success$;
import org.apache.spark.api.java.JavaSparkContext;
import org.apache.spark.scheduler.SparkListener;
import org.apache.spark.scheduler.SparkListenerTaskEnd;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;
import raytracer.cli.RenderOptions;
import raytracer.cli.RenderPlan;
import raytracer.scene.Frame;

/**
 * A cluster of two executor processes on this machine (Spark's {@code local-cluster} mode: a
 * master and two workers in this JVM, each worker starting its executor as a JVM of its own),
 * with authentication by a shared secret and encryption of every connection on. One executor is
 * killed in the middle of the job: Spark runs its tasks again elsewhere, and every frame is
 * complete and bit-identical to the local render.
 */
class KilledExecutorTest {

    @TempDir
    Path dir;

    /** The executor processes this JVM started (children of its workers). */
    private static List<ProcessHandle> executors() {
        return ProcessHandle.current().descendants().filter(KilledExecutorTest::isExecutor).toList();
    }

    private static boolean isExecutor(ProcessHandle p) {
        try {
            // The whole command line: ProcessHandle.Info may leave out a line this long.
            byte[] cmdline = Files.readAllBytes(Path.of("/proc/" + p.pid() + "/cmdline"));
            return new String(cmdline, java.nio.charset.StandardCharsets.UTF_8).contains("CoarseGrainedExecutorBackend");
        } catch (java.io.IOException e) {
            return p.info().commandLine().orElse("").contains("CoarseGrainedExecutorBackend");
        }
    }

    @Test
    void aKilledExecutorsTasksAreRunAgainAndEveryFrameIsCompleteAndIdentical() throws Exception {
        // Executors of local-cluster mode take this JVM's class path when Spark runs its tests so; the
        // launcher still wants a Spark home with a jars folder and a Scala build folder, empty here.
        Path sparkHome = Files.createDirectories(dir.resolve("spark-home"));
        Files.createDirectories(sparkHome.resolve("jars"));
        Files.createDirectories(sparkHome.resolve("launcher/target/scala-2.12"));
        System.setProperty("spark.testing", "true");
        System.setProperty("spark.test.home", sparkHome.toString());
        String secret = HexFormat.of().formatHex(SecureRandom.getInstanceStrong().generateSeed(32));
        SparkConf conf = new SparkConf().setMaster("local-cluster[2,1,1024]").setAppName("KilledExecutorTest")
                .set("spark.authenticate", "true")
                .set("spark.authenticate.secret", secret)
                .set("spark.network.crypto.enabled", "true")
                .set("spark.task.maxFailures", "4")
                .set("spark.driver.bindAddress", "127.0.0.1")
                .set("spark.driver.host", "127.0.0.1");
        assertEquals(null, SecureDefaults.apply(conf));
        OrbitingScene scenes = new OrbitingScene(160, 120, 12, 1, 0.05);
        String pattern = dir.resolve("frame-####.png").toString();
        RenderOptions options = new RenderOptions();
        new CommandLine(options).parseArgs("orbit", "-o", pattern);
        RenderPlan plan = RenderPlan.make(scenes, "orbit", options);

        AtomicInteger succeeded = new AtomicInteger(), failed = new AtomicInteger();
        AtomicLong killed = new AtomicLong(-1);
        StringWriter err = new StringWriter();
        try (JavaSparkContext sc = new JavaSparkContext(conf)) {
            sc.setLogLevel("WARN");
            sc.sc().addSparkListener(new SparkListener() {
                @Override
                public void onTaskEnd(SparkListenerTaskEnd end) {
                    if (end.reason() == Success$.MODULE$) {
                        // After the second frame, both executors are busy with the next ones.
                        if (succeeded.incrementAndGet() == 2) {
                            Optional<ProcessHandle> victim = executors().stream().findFirst();
                            victim.ifPresent(p -> {
                                killed.set(p.pid());
                                p.destroyForcibly();
                            });
                        }
                    } else {
                        failed.incrementAndGet();
                    }
                }
            });
            ClusterRender.render(sc, plan, scenes, false, 0, new PrintWriter(err, true), false);
        } finally {
            System.clearProperty("spark.testing");
            System.clearProperty("spark.test.home");
        }
        assertTrue(killed.get() > 0, "an executor was killed");
        assertTrue(failed.get() >= 1, "the killed executor's task failed and ran again: " + failed.get());
        for (int k = 1; k <= 12; k++) {
            Frames.assertSameAsLocal(scenes.scene(new Frame(k, 12)), dir.resolve(String.format("frame-%04d.png", k)));
        }
        assertTrue(err.toString().contains("frame 12"), err.toString());
    }
}
