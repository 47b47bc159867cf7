package raytracer.cluster;

import java.io.PrintWriter;
import java.io.Serializable;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import org.apache.spark.SparkConf;
import org.apache.spark.api.java.JavaSparkContext;
import picocli.CommandLine;
import raytracer.cli.RenderOptions;
import raytracer.cli.RenderPlan;
import raytracer.lang.FrameScenes;
import raytracer.lang.SceneException;
import raytracer.lang.SceneSource;
import raytracer.math.Vec3;
import raytracer.render.PreparedScene;
import raytracer.render.Renderer;
import raytracer.render.TileListener;
import raytracer.scene.Animation;
import raytracer.scene.Camera;
import raytracer.scene.Frame;
import raytracer.scene.Scene;

/**
 * The figures of docs/cluster.md (not a test): frames per minute of a 48-frame animation at
 * 640 x 480 (the showcase scene, its camera turned a quarter round the scene over the frames, in
 * code until the language has a clock) on this machine with 1 and 2 threads and through Spark
 * {@code local[2]}, and Spark's cost per task. Run with
 * {@code mvn -B -Pcluster test-compile} and then
 * {@code java $(spark flags) -cp target/cluster/test-classes:target/cluster/classes:$(cp) raytracer.cluster.AnimationBenchmark [rounds]}.
 */
public final class AnimationBenchmark {

    /** The showcase with the camera orbiting: serializable, built from the shipped text. */
    record Orbit(ShippedScene scene, int frames) implements FrameScenes, Serializable {
        @Override
        public Scene scene(Frame frame) throws SceneException {
            Scene s = scene.scene(Frame.STILL);
            Camera c = s.camera();
            Vec3 d = c.position().minus(c.lookAt());
            double a = Math.toRadians(90 * frame.clock());
            Vec3 p = new Vec3(d.x() * Math.cos(a) + d.z() * Math.sin(a), d.y(), -d.x() * Math.sin(a) + d.z() * Math.cos(a));
            return new Scene(s.settings().withAnimation(new Animation(frames, 24)),
                    new Camera(c.lookAt().plus(p), c.lookAt(), c.up(), c.fovDegrees()), s.ambient(), s.background(),
                    s.lights(), s.objects());
        }
    }

    public static void main(String[] args) throws Exception {
        int rounds = args.length > 0 ? Integer.parseInt(args[0]) : 2;
        int frames = 48;
        SceneSource source = SceneSource.read(Path.of("scenes/showcase.scene"));
        Orbit orbit = new Orbit(new ShippedScene(source), frames);
        Path out = Files.createTempDirectory("bench");
        SparkConf conf = new SparkConf().setMaster("local[2]").setAppName("AnimationBenchmark");
        SecureDefaults.apply(conf);
        try (JavaSparkContext sc = new JavaSparkContext(conf)) {
            sc.setLogLevel("WARN");
            for (int round = 1; round <= rounds; round++) {
                for (int threads = 1; threads <= 2; threads++) {
                    long t0 = System.nanoTime();
                    for (int k = 1; k <= frames; k++) {
                        Scene s = orbit.scene(new Frame(k, frames));
                        raytracer.image.ImageFiles.write(Renderer.start(new PreparedScene(s), threads, TileListener.NONE)
                                .await().framebuffer(), out.resolve(String.format("local-%02d.png", k)));
                    }
                    report("local, " + threads + " thread" + (threads == 1 ? "" : "s") + ", files written", frames, System.nanoTime() - t0);
                }
                RenderOptions o = new RenderOptions();
                new CommandLine(o).parseArgs("showcase", "-o", out.resolve("f-##.png").toString());
                RenderPlan plan = RenderPlan.make(orbit, "orbit", o);
                long t0 = System.nanoTime();
                ClusterRender.Summary s = ClusterRender.render(sc, plan, orbit, false, 0,
                        new PrintWriter(new StringWriter()), true);
                long wall = System.nanoTime() - t0;
                report("Spark local[2], files written", frames, wall);
                System.out.printf(Locale.ROOT, "    tasks %d, %.2f s in tasks (%.3f s building scenes)%n", s.tasks(),
                        s.taskNanos() / 1e9, s.buildNanos() / 1e9);
                overhead(sc, out);
            }
        }
    }

    /** Spark's fixed cost per task: many tasks of almost no work (a 32 x 32 frame of an empty scene). */
    private static void overhead(JavaSparkContext sc, Path out) throws Exception {
        int tasks = 200;
        FrameScenes tiny = (FrameScenes & Serializable) frame -> new Scene(
                raytracer.scene.RenderSettings.DEFAULT.withSize(32, 32).withAnimation(new Animation(tasks, 24)),
                Scene.DEFAULT_CAMERA, raytracer.math.Rgb.BLACK, raytracer.math.Rgb.BLACK, java.util.List.of(),
                java.util.List.of());
        RenderOptions o = new RenderOptions();
        new CommandLine(o).parseArgs("tiny", "-o", out.resolve("t-###.png").toString());
        RenderPlan plan = RenderPlan.make(tiny, "tiny", o);
        long t0 = System.nanoTime();
        ClusterRender.Summary s = ClusterRender.render(sc, plan, tiny, false, 0, new PrintWriter(new StringWriter()), true);
        long wall = System.nanoTime() - t0;
        System.out.printf(Locale.ROOT, "  Spark cost per task: %.1f ms of wall time per task on 2 slots (%d tasks in %.2f s, "
                + "%.3f s of it in the tasks)%n", wall / 1e6 / tasks, s.tasks(), wall / 1e9, s.taskNanos() / 1e9);
    }

    private static void report(String what, int frames, long nanos) {
        double s = nanos / 1e9;
        System.out.printf(Locale.ROOT, "  %-32s %d frames in %6.2f s: %6.1f frames per minute%n", what, frames, s,
                60 * frames / s);
    }
}
