package raytracer.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import raytracer.accel.Bvh;
import raytracer.geometry.Shape;
import raytracer.geometry.TriangleMesh;
import raytracer.image.ImageFiles;
import raytracer.mesh.ObjException;
import raytracer.render.PreparedScene;
import raytracer.render.RenderJob;
import raytracer.render.RenderStats;
import raytracer.render.Renderer;
import raytracer.render.TileListener;

/**
 * {@code bench}: renders the fixed scenes of {@link BenchScenes} and prints one row of figures
 * per scene. A benchmark, not a test: it asserts nothing, it measures. One instance per run of
 * the command; not thread-safe.
 */
@Command(name = "bench", mixinStandardHelpOptions = true,
        description = {"Renders a fixed set of scenes at one sample per pixel and prints, for each: primitives,",
                "load time (OBJ parse), BVH build time (first build, in the fresh JVM), rebuild time (best",
                "of --runs builds once the code is compiled), render time (best of --runs), rays traced",
                "(primary, shadow, reflected), rays per second per thread, the peak heap in use, the heap",
                "in use after a full collection with the scene and its picture held, and the",
                "bytes per triangle of mesh and BVH together. Scenes: spheres (1000 spheres, reflections",
                "to depth 5), bunny (Stanford bunny, 69,451 triangles), bunny-1m (its subdivision,",
                "1,111,216 triangles, or a procedural stand-in of 998,000 when the file is absent), csg (100",
                "dice of constructive solid geometry, depth 2), instances (1000 instances of the bunny sharing",
                "one mesh and its BVH under a BVH of the instances; --instances sets the number)."},
        footer = {"", "Exit codes: 0 success, 1 failure (I/O or internal), 2 bad usage."})
public final class BenchCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Option(names = "--models", paramLabel = "DIR", defaultValue = "../shared/models",
            description = "Folder of the OBJ models (default: ${DEFAULT-VALUE}).")
    Path models;

    @Option(names = "--scenes", split = ",", paramLabel = "NAME",
            description = "Scenes to run, comma-separated (default: all).")
    List<String> scenes;

    @Option(names = "--size", defaultValue = "800", paramLabel = "N", description = "Image size N x N (default: ${DEFAULT-VALUE}).")
    int size;

    @Mixin
    ThreadsOption threads;

    @Option(names = "--runs", defaultValue = "3", paramLabel = "N",
            description = "Renders per scene; the best is reported (default: ${DEFAULT-VALUE}).")
    int runs;

    @Option(names = "--images", paramLabel = "DIR", description = "Also write each scene's image as DIR/NAME.png.")
    Path images;

    @Option(names = "--instances", defaultValue = "1000", paramLabel = "N",
            description = "Bunnies in the instances scene (default: ${DEFAULT-VALUE}).")
    int instances;

    @Option(names = "--flat", description = "Build the instances scene from transformed copies of the mesh instead of "
            + "instances, for comparison.")
    boolean flat;

    /** One row of the table. */
    record Row(String scene, long primitives, double loadSeconds, double buildSeconds, double rebuildSeconds,
               double renderSeconds, long rays, double raysPerSecondPerThread, int threads, double peakMiB,
               double liveMiB, double bytesPerTriangle, String note) {
    }

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        int workers = threads.resolve();
        if (runs < 1 || size < 1 || instances < 1) {
            err.println("error: --runs, --size and --instances must be at least 1");
            return Main.SCENE_ERROR;
        }
        List<String> names = scenes == null ? BenchScenes.names() : scenes;
        for (String n : names) {
            if (!BenchScenes.names().contains(n)) {
                err.println("error: unknown scene '" + n + "': one of " + BenchScenes.names());
                return Main.SCENE_ERROR;
            }
        }
        List<Row> rows = new ArrayList<>();
        header(out);
        for (String name : names) {
            Row row;
            try {
                row = run(name, workers, err);
            } catch (ObjException e) {
                err.println(e.getMessage());
                return Main.FAILURE;
            } catch (IOException e) {
                err.println("error: " + e.getMessage());
                return Main.FAILURE;
            }
            if (row != null) {
                rows.add(row);
                print(out, row);
            }
        }
        return Main.OK;
    }

    private Row run(String name, int workers, PrintWriter err) throws ObjException, IOException {
        System.gc();
        resetPeaks();
        BenchScenes.Loaded loaded = BenchScenes.load(name, models, size, instances, flat);
        if (loaded == null) {
            err.println("skipped " + name + ": its model is not in " + models);
            return null;
        }
        long b0 = System.nanoTime();
        PreparedScene prepared = new PreparedScene(loaded.scene());
        long build = System.nanoTime() - b0;
        long primitives = loaded.scene().objects().stream().mapToLong(o -> o.shape().primitiveCount()).sum();
        if (prepared.world() instanceof Bvh bvh) {
            build = bvh.buildNanos();
        }
        RenderStats best = null;
        RenderJob.Result last = null;
        for (int i = 0; i < runs; i++) {
            last = Renderer.start(prepared, workers, TileListener.NONE).await();
            if (best == null || last.stats().nanos() < best.nanos()) {
                best = last.stats();
            }
        }
        double peak = peakHeapMiB();
        // What the scene holds: the heap in use after a full collection, the prepared scene and
        // the last picture still referenced.
        System.gc();
        double live = ManagementFactory.getMemoryMXBean().getHeapMemoryUsage().getUsed() / (1024.0 * 1024.0);
        java.lang.ref.Reference.reachabilityFence(prepared);
        java.lang.ref.Reference.reachabilityFence(last);
        if (images != null) {
            ImageFiles.write(last.framebuffer(), images.resolve(name + ".png"));
        }
        // The first build ran in a fresh JVM, partly interpreted; rebuilds show the compiled code.
        long rebuild = Long.MAX_VALUE;
        double bytesPerTriangle = Double.NaN;
        if (prepared.world() instanceof Bvh) {
            List<Shape> shapes = BenchScenes.shapes(loaded.scene());
            for (int i = 0; i < runs; i++) {
                Bvh again = Bvh.build(shapes);
                rebuild = Math.min(rebuild, again.buildNanos());
                if (loaded.triangles() > 0 && shapes.stream().anyMatch(TriangleMesh.class::isInstance)) {
                    long meshBytes = shapes.stream().filter(TriangleMesh.class::isInstance)
                            .mapToLong(sh -> ((TriangleMesh) sh).memoryBytes()).sum();
                    bytesPerTriangle = (double) (meshBytes + again.memoryBytes()) / loaded.triangles();
                }
            }
        }
        return new Row(name, primitives, loaded.loadNanos() / 1e9, build / 1e9,
                rebuild == Long.MAX_VALUE ? Double.NaN : rebuild / 1e9, best.seconds(), best.rays(),
                best.raysPerSecond() / best.threads(), best.threads(), peak, live, bytesPerTriangle, loaded.note());
    }

    private static void header(PrintWriter out) {
        out.printf(Locale.ROOT, "%-9s %10s %7s %8s %9s %8s %11s %13s %7s %8s %8s %6s  %s%n", "scene", "primitives",
                "load s", "build s", "rebuild s", "render s", "rays", "rays/s/thread", "threads", "peak MiB",
                "live MiB", "B/tri", "note");
        out.flush();
    }

    private static void print(PrintWriter out, Row r) {
        out.printf(Locale.ROOT, "%-9s %,10d %7.3f %8.3f %9.3f %8.3f %,11d %,13.0f %7d %8.0f %8.0f %6.1f  %s%n", r.scene(),
                r.primitives(), r.loadSeconds(), r.buildSeconds(), r.rebuildSeconds(), r.renderSeconds(), r.rays(),
                r.raysPerSecondPerThread(), r.threads(), r.peakMiB(), r.liveMiB(), r.bytesPerTriangle(), r.note());
        out.flush();
    }

    private static void resetPeaks() {
        for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans()) {
            if (pool.getType() == MemoryType.HEAP) {
                pool.resetPeakUsage();
            }
        }
    }

    /** Sum over the heap pools of their peak use since the last reset (an upper bound of the true peak). */
    private static double peakHeapMiB() {
        long bytes = 0;
        for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans()) {
            if (pool.getType() == MemoryType.HEAP) {
                bytes += pool.getPeakUsage().getUsed();
            }
        }
        return bytes / (1024.0 * 1024.0);
    }
}
