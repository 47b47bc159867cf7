package raytracer.cluster;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.InputStream;
import java.io.PrintWriter;
import java.io.Serializable;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.atomic.AtomicReference;
import org.apache.hadoop.conf.Configuration;
import org.apache.spark.api.java.JavaRDD;
import org.apache.spark.api.java.JavaSparkContext;
import org.apache.spark.broadcast.Broadcast;
import raytracer.cli.RenderPlan;
import raytracer.image.AnimatedGif;
import raytracer.image.FrameFiles;
import raytracer.image.ImageFiles;
import raytracer.lang.FrameScenes;
import raytracer.render.TileOrder;
import raytracer.scene.Scene;
import scala.reflect.ClassTag;
import scala.reflect.ClassTag$;
import scala.runtime.AbstractFunction2;
import scala.runtime.BoxedUnit;

/**
 * The driver's side of a render on Spark: cuts the plan into parts (a frame each, or bands of
 * tile rows of a still), runs them as one Spark job, and writes what comes back as it comes, each
 * frame atomically; or lets the executors write the frames to a shared file system.
 */
public final class ClusterRender {

    /** The figures of a render. */
    public record Summary(int frames, int skipped, int tasks, long nanos, long taskNanos, long buildNanos, long rays,
                          Set<String> runtimes) {
        public double seconds() {
            return nanos / 1e9;
        }
    }

    private ClusterRender() {
    }

    /**
     * Renders the frames of {@code plan} on {@code sc}. Every frame to render is built on the
     * driver first, so that a scene error is reported before any task starts.
     *
     * @param scenes   the serializable form of the plan's scenes that travels ({@link ShippedScene})
     * @param bandRows tile rows per band of a still (0: as many bands as four per core of the cluster)
     * @throws RenderPlan.PlanException for a scene error or a command that does not fit
     * @throws IOException              if the output cannot be written
     */
    public static Summary render(JavaSparkContext sc, RenderPlan plan, FrameScenes scenes, boolean resume,
                                 int bandRows, PrintWriter err, boolean quiet)
            throws RenderPlan.PlanException, IOException {
        long start = System.nanoTime();
        String output = plan.output();
        boolean uri = HadoopFiles.isUri(output);
        Configuration hadoop = sc.hadoopConfiguration();
        if (plan.kind() == RenderPlan.Kind.GIF && uri) {
            throw new IOException("an animated GIF is written by the driver: give a path on its machine, not " + output);
        }
        // Frames to render: those not yet written completely, when resuming.
        List<Integer> todo = new ArrayList<>();
        int skipped = 0;
        for (int k : plan.frames()) {
            if (resume && plan.kind() == RenderPlan.Kind.FRAMES) {
                Scene s = plan.scene(k);
                if (isComplete(plan.output(k), uri, s.settings().width(), s.settings().height(), hadoop)) {
                    skipped++;
                    continue;
                }
            }
            todo.add(k);
        }
        // Every frame is built here before the job starts (a scene error is reported before any
        // task), and its height taken for the parts.
        java.util.Map<Integer, Integer> heights = new java.util.HashMap<>();
        for (int k : todo) {
            heights.put(k, plan.scene(k).settings().height());
        }
        if (!quiet && skipped > 0) {
            err.printf(Locale.ROOT, "resume   %d of %d frames already written%n", skipped, plan.frames().size());
        }
        if (todo.isEmpty()) {
            return new Summary(0, skipped, 0, System.nanoTime() - start, 0, 0, 0, Set.of());
        }
        List<Part> parts = new ArrayList<>();
        if (plan.kind() == RenderPlan.Kind.IMAGE) {
            int height = heights.get(1);
            int tileRows = (height + TileOrder.DEFAULT_TILE_SIZE - 1) / TileOrder.DEFAULT_TILE_SIZE;
            int perBand = bandRows > 0 ? bandRows
                    : Math.max(1, (tileRows + 4 * sc.defaultParallelism() - 1) / (4 * sc.defaultParallelism()));
            for (int r = 0; r < tileRows; r += perBand) {
                parts.add(new Part(1, r * TileOrder.DEFAULT_TILE_SIZE,
                        Math.min(height, (r + perBand) * TileOrder.DEFAULT_TILE_SIZE), null));
            }
        } else {
            for (int k : todo) {
                int height = heights.get(k);
                String target = plan.kind() == RenderPlan.Kind.FRAMES && uri ? plan.output(k) : null;
                parts.add(new Part(k, 0, height, target));
            }
        }
        int frameCount = plan.animation().frames();
        Broadcast<Job> job = sc.broadcast(new Job(scenes, frameCount, plan.overrides(), plan.format(),
                HadoopFiles.serialize(hadoop)));
        try {
            return run(sc, job, parts, plan, uri, hadoop, err, quiet, start, skipped);
        } finally {
            job.destroy();
        }
    }

    private static boolean isComplete(String file, boolean uri, int width, int height, Configuration conf)
            throws IOException {
        if (!uri) {
            return FrameFiles.isComplete(Path.of(file), width, height);
        }
        try (InputStream in = HadoopFiles.openIfExists(file, conf)) {
            return in != null && FrameFiles.isComplete(in, width, height);
        }
    }

    /** A result, or the end of the results. */
    private record Arrival(Rendered rendered, boolean end) {
    }

    private static Summary run(JavaSparkContext sc, Broadcast<Job> job, List<Part> parts, RenderPlan plan, boolean uri,
                               Configuration hadoop, PrintWriter err, boolean quiet, long start, int skipped)
            throws IOException {
        JavaRDD<Part> rdd = sc.parallelize(parts, parts.size());
        BlockingQueue<Arrival> arrivals = new LinkedBlockingQueue<>();
        AtomicReference<Throwable> failure = new AtomicReference<>();
        // The job runs on its own thread; its results are handed over as each task ends, and this
        // thread writes them, so that each frame is on disk as soon as it is done.
        Thread spark = new Thread(() -> {
            try {
                sc.sc().runJob(rdd.rdd(), new RenderTask(job), new Handler(arrivals), CLASS_TAG);
            } catch (Throwable e) {
                failure.set(e);
            } finally {
                arrivals.add(new Arrival(null, true));
            }
        }, "spark-job");
        spark.setDaemon(true);
        spark.start();

        TreeMap<Integer, BufferedImage> gif = new TreeMap<>();
        BufferedImage still = null;
        long taskNanos = 0, buildNanos = 0, rays = 0;
        int frames = 0, tasks = 0;
        Set<String> runtimes = new TreeSet<>();
        IOException writeFailure = null;
        while (true) {
            Arrival a;
            try {
                a = arrivals.take();
            } catch (InterruptedException e) {
                sc.cancelAllJobs();
                Thread.currentThread().interrupt();
                throw new IOException("interrupted");
            }
            if (a.end()) {
                break;
            }
            Rendered r = a.rendered();
            Part p = r.part();
            tasks++;
            taskNanos += r.nanos();
            buildNanos += r.buildNanos();
            rays += r.rays();
            runtimes.add(r.runtime());
            if (writeFailure != null) {
                continue;
            }
            int rows = p.endRow() - p.firstRow();
            try {
                switch (plan.kind()) {
                    case IMAGE -> {
                        if (still == null) {
                            still = new BufferedImage(r.width(), plan.scene(1).settings().height(),
                                    BufferedImage.TYPE_INT_RGB);
                        }
                        still.setRGB(0, p.firstRow(), r.width(), rows, Pixels.unpack(r.pixels(), r.width() * rows), 0,
                                r.width());
                    }
                    case GIF -> {
                        gif.put(p.frame(), image(r));
                        frames++;
                    }
                    case FRAMES -> {
                        if (p.target() == null) {
                            ImageFiles.write(image(r), Path.of(plan.output(p.frame())), plan.format());
                        }
                        frames++;
                        if (!quiet) {
                            err.printf(Locale.ROOT, "frame %d (%d of %d)  %d x %d  %.3f s in the task  %s%n", p.frame(),
                                    frames, parts.size(), r.width(), rows, r.nanos() / 1e9, plan.output(p.frame()));
                        }
                    }
                }
            } catch (IOException | RenderPlan.PlanException e) {
                writeFailure = e instanceof IOException io ? io : new IOException(e.getMessage(), e);
                sc.cancelAllJobs();
            }
        }
        try {
            spark.join();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        if (writeFailure != null) {
            throw writeFailure;
        }
        if (failure.get() != null) {
            throw new IOException("the Spark job failed: " + failure.get().getMessage(), failure.get());
        }
        if (plan.kind() == RenderPlan.Kind.IMAGE) {
            frames = 1;
            if (uri) {
                HadoopFiles.write(plan.output(), HadoopFiles.encode(still, plan.format()), hadoop);
            } else {
                ImageFiles.write(still, Path.of(plan.output()), plan.format());
            }
        } else if (plan.kind() == RenderPlan.Kind.GIF) {
            AnimatedGif.write(new ArrayList<>(gif.values()), plan.animation().fps(), Path.of(plan.output()));
        }
        if (runtimes.size() > 1 && !quiet) {
            err.println("warning: the executors run different Java runtimes, whose Math.sin, cos, tan and pow may"
                    + " differ in the last bit: " + runtimes);
        }
        return new Summary(frames, skipped, tasks, System.nanoTime() - start, taskNanos, buildNanos, rays, runtimes);
    }

    private static BufferedImage image(Rendered r) {
        int rows = r.part().endRow() - r.part().firstRow();
        BufferedImage image = new BufferedImage(r.width(), rows, BufferedImage.TYPE_INT_RGB);
        image.setRGB(0, 0, r.width(), rows, Pixels.unpack(r.pixels(), r.width() * rows), 0, r.width());
        return image;
    }

    @SuppressWarnings({"unchecked", "rawtypes"})
    private static final ClassTag<ArrayList<Rendered>> CLASS_TAG = (ClassTag) ClassTag$.MODULE$.apply(ArrayList.class);

    /** Hears each task's results on the driver (on Spark's scheduler thread: it only hands them over). */
    private static final class Handler extends AbstractFunction2<Object, ArrayList<Rendered>, BoxedUnit>
            implements Serializable {
        private static final long serialVersionUID = 1L;
        private final transient BlockingQueue<Arrival> arrivals;

        Handler(BlockingQueue<Arrival> arrivals) {
            this.arrivals = arrivals;
        }

        @Override
        public BoxedUnit apply(Object partition, ArrayList<Rendered> results) {
            for (Rendered r : results) {
                arrivals.add(new Arrival(r, false));
            }
            return BoxedUnit.UNIT;
        }
    }
}
