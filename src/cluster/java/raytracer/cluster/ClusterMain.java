package raytracer.cluster;

import java.io.IOException;
import java.io.PrintWriter;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.apache.spark.SparkConf;
import org.apache.spark.api.java.JavaSparkContext;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import raytracer.cli.Main;
import raytracer.cli.RenderOptions;
import raytracer.cli.RenderPlan;
import raytracer.lang.SceneException;
import raytracer.lang.SceneSource;

/**
 * {@code spark-submit ... raytracer-cluster.jar SCENE -o OUT}: renders a scene, or the frames of
 * an animation, on a Spark cluster, with the options of {@code raytracer render}.
 */
@Command(name = "raytracer-cluster", mixinStandardHelpOptions = true,
        description = {"Renders SCENE on Apache Spark: the frames of an animation, one task per frame, or a still",
                "in bands of tile rows. Run it through spark-submit; the Spark settings come from there.",
                "The images are bit-identical to those of 'raytracer render' on the same Java runtime."},
        footer = {"", "OUT may be a path on the driver's machine, which the driver writes, or for numbered frames a",
                "URI of a file system every executor reaches (file://, hdfs://, s3a://), which the executors write.",
                "", "Exit codes: 0 success, 1 failure (I/O, Spark or internal), 2 bad usage or scene errors."})
public final class ClusterMain implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Mixin
    RenderOptions options;

    @Option(names = "--band-rows", paramLabel = "N",
            description = {"For a still: tile rows (of 32 pixels) per task (default: enough bands for four tasks",
                    "per core of the cluster)."})
    int bandRows;

    private final SparkConf conf;

    ClusterMain(SparkConf conf) {
        this.conf = conf;
    }

    public static void main(String[] args) {
        int code = run(new SparkConf(), args, new PrintWriter(System.out, true), new PrintWriter(System.err, true));
        System.exit(code);
    }

    /** Runs the command with the given Spark settings and streams; returns the exit code (for tests). */
    public static int run(SparkConf conf, String[] args, PrintWriter out, PrintWriter err) {
        CommandLine cl = new CommandLine(new ClusterMain(conf));
        cl.setUsageHelpWidth(120);
        cl.setOut(out);
        cl.setErr(err);
        cl.setExecutionExceptionHandler((e, commandLine, parseResult) -> {
            commandLine.getErr().println("error: " + e);
            return Main.FAILURE;
        });
        return cl.execute(args);
    }

    @Override
    public Integer call() {
        PrintWriter err = spec.commandLine().getErr();
        if (bandRows < 0) {
            err.println("error: --band-rows must be at least 1, got " + bandRows);
            return Main.SCENE_ERROR;
        }
        String insecure = SecureDefaults.apply(conf);
        if (insecure != null) {
            err.println("error: " + insecure);
            return Main.SCENE_ERROR;
        }
        // The scene is read and every frame built here, before Spark starts: a scene error is
        // reported once, by the driver, as the desktop program reports it.
        String name = options.scene.toString();
        SceneSource source;
        RenderPlan plan;
        try {
            try {
                source = SceneSource.read(options.scene);
            } catch (SceneException e) {
                throw RenderPlan.sceneErrors(e, name, null);
            }
            plan = RenderPlan.make(source, name, options);
            plan.check(plan.frames());
        } catch (RenderPlan.PlanException e) {
            e.lines().forEach(err::println);
            return e.exitCode();
        }
        conf.setAppName("raytracer " + options.scene.getFileName());
        ShippedScene shipped = new ShippedScene(source);
        try (JavaSparkContext sc = new JavaSparkContext(conf)) {
            sc.setLogLevel("WARN");
            if (!options.quiet) {
                err.printf(Locale.ROOT, "spark    %s, %d cores; the scene travels as %d bytes with %d file%s%n",
                        sc.master(), sc.defaultParallelism(), shipped.bytes(), shipped.fileCount(),
                        shipped.fileCount() == 1 ? "" : "s");
            }
            ClusterRender.Summary s = ClusterRender.render(sc, plan, shipped, options.resume, bandRows, err,
                    options.quiet);
            if (!options.quiet) {
                double seconds = s.seconds();
                err.printf(Locale.ROOT, "frames   %d in %.2f s (%.1f frames per minute), %d task%s, %.2f s in tasks, "
                                + "%.2f s of it building scenes, %.2f million rays per second%n",
                        s.frames(), seconds, seconds > 0 ? 60 * s.frames() / seconds : 0, s.tasks(),
                        s.tasks() == 1 ? "" : "s", s.taskNanos() / 1e9, s.buildNanos() / 1e9,
                        seconds > 0 ? s.rays() / seconds / 1e6 : 0);
                err.println("wrote    " + plan.output());
            }
            return Main.OK;
        } catch (RenderPlan.PlanException e) {
            e.lines().forEach(err::println);
            return e.exitCode();
        } catch (IOException e) {
            err.println("error: " + e.getMessage());
            return Main.FAILURE;
        }
    }
}
