package raytracer.cli;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import raytracer.image.AnimatedGif;
import raytracer.image.AtomicOutput;
import raytracer.image.FrameFiles;
import raytracer.image.ImageFiles;
import raytracer.image.ImageFormat;
import raytracer.image.OutputOptions;
import raytracer.input.Printable;
import raytracer.lang.ErrorReport;
import raytracer.lang.SceneError;
import raytracer.lang.SceneException;
import raytracer.lang.SceneParser;
import raytracer.lang.SceneSource;
import raytracer.render.BandRenderer;
import raytracer.render.PixelRows;
import raytracer.render.PreparedScene;
import raytracer.render.Region;
import raytracer.render.RenderException;
import raytracer.render.RenderMemory;
import raytracer.render.RenderJob;
import raytracer.render.RenderStats;
import raytracer.render.Renderer;
import raytracer.render.TileListener;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;

/** {@code render SCENE -o OUT}: renders a scene file to an image without opening a window. */
@Command(name = "render", mixinStandardHelpOptions = true,
        description = {"Renders SCENE to an image file (PNG, PPM, PFM, TIFF, JPEG, BMP or TGA, from the extension of OUT),",
                "or the frames of an animated SCENE to numbered image files (OUT with # signs) or to an animated GIF.",
                "Prints the image size, the time spent parsing, preparing and rendering, the rays traced",
                "and the rays per second on standard error. Options override the scene's settings."},
        footer = {"", "Exit codes: 0 success, 1 failure (I/O or internal), 2 bad usage or scene errors."})
public final class RenderCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "SCENE", description = "The scene file.")
    Path scene;

    @Option(names = {"-o", "--output"}, required = true, paramLabel = "OUT",
            description = {"The image to write: *.png, *.ppm (binary P6), *.pfm (32-bit float, unclamped), *.tif or",
                    "*.tiff, *.jpg or *.jpeg, *.bmp, *.tga."})
    Path output;

    @Option(names = "--region", paramLabel = "x0,y0,x1,y1",
            description = {"Render only the pixels x0 <= x < x1, y0 <= y < y1 (0,0 the top-left corner) and write",
                    "them as an image of (x1 - x0) x (y1 - y0); each pixel is the one a whole render gives."})
    String region;

    @Option(names = "--bits", paramLabel = "8|16|32",
            description = {"Bits per channel: 8 (default), 16 (PNG, PPM, TIFF), 32 float (TIFF; PFM always)."})
    Integer bits;

    @Option(names = "--gamma", paramLabel = "linear|srgb",
            description = {"Transfer of 8- and 16-bit values: 'linear' writes the model's values (default), 'srgb'",
                    "the sRGB curve for viewers that expect it."})
    String gamma;

    @Option(names = "--alpha",
            description = {"Write an alpha channel (PNG, TIFF, TGA): the share of each pixel's camera rays that met",
                    "an object, 0 where they met nothing; the colour is then the objects' alone."})
    boolean alpha;

    @Option(names = "--quality", paramLabel = "Q", description = "JPEG quality, 1 to 100 (default 90).")
    Integer quality;

    @Option(names = "--width", paramLabel = "W", description = "Image width in pixels (default: the scene's).")
    Integer width;

    @Option(names = "--height", paramLabel = "H", description = "Image height in pixels (default: the scene's).")
    Integer height;

    @Option(names = "--depth", paramLabel = "N", description = "Reflection bound: mirror bounces per path, 0 for none (default: the scene's).")
    Integer depth;

    @Option(names = "--samples", paramLabel = "N", description = "N x N stratified samples per pixel (default: the scene's).")
    Integer samples;

    @Option(names = "--adaptive", paramLabel = "T",
            description = {"Adaptive sampling: refine a pixel to --max-samples where its colour differs from a",
                    "neighbour's by more than T (0 to 1 of full scale, e.g. 0.05) or where it sees other",
                    "objects or shadows; 0 turns it off (default: the scene's)."})
    Double adaptive;

    @Option(names = "--max-samples", paramLabel = "N",
            description = "N x N samples in a pixel that adaptive sampling refines (default: the scene's, else 4).")
    Integer maxSamples;

    @Option(names = "--cutoff", paramLabel = "auto|off|W",
            description = {"Stop following reflections whose weight (the product of ks C along the path) falls",
                    "below W; 'auto' derives W from the scene so that no channel loses half an 8-bit",
                    "step; 'off' follows every path to the depth bound (default: the scene's, else auto)."})
    String cutoff;

    @Mixin
    ThreadsOption threads;

    @Option(names = "--quiet", description = "Print nothing but errors.")
    boolean quiet;

    @Option(names = "--frames", paramLabel = "A-B|N",
            description = {"The frames of an animation to render, from 1 (default: all of them), to OUT with # signs",
                    "for the zero-padded frame number (out/frame-####.png), or to OUT.gif (one looping GIF)."})
    String frames;

    @Option(names = "--resume", description = "Skip the frames whose files are already written completely.")
    boolean resume;

    @Override
    public Integer call() {
        PrintWriter err = spec.commandLine().getErr();
        if (frames != null || resume || FrameFiles.isPattern(output.toString()) || AnimatedGif.isGif(output)) {
            return renderAnimation(err);
        }
        if (ImageFormat.of(output).isEmpty()) {
            err.println("error: cannot tell the image format of '" + output + "': use one of the extensions "
                    + ImageFormat.supported());
            return Main.SCENE_ERROR;
        }
        ImageFormat format = ImageFormat.of(output).get();
        OutputOptions imageOptions;
        try {
            imageOptions = imageOptions(format);
        } catch (IllegalArgumentException e) {
            err.println("error: " + e.getMessage());
            return Main.SCENE_ERROR;
        }
        try {
            AtomicOutput.checkWritable(output);
        } catch (IOException e) {
            err.println("error: cannot write " + output + ": " + e.getMessage());
            return Main.FAILURE;
        }
        int workers = threads.resolve(err);

        long t0 = System.nanoTime();
        prepareWriter(format, imageOptions);
        Warmup warmup = Warmup.start();
        Scene parsed;
        try {
            SceneParser.Parsed read = SceneParser.parseFile(scene);
            parsed = read.scene();
            printWarnings(read.warnings(), read.warnings().size(), err);
            String clash = outputClash(read.files());
            if (clash != null) {
                warmup.stop();
                err.println("error: " + clash);
                return Main.SCENE_ERROR;
            }
        } catch (SceneException e) {
            warmup.stop();
            printErrors(e, err);
            return Main.SCENE_ERROR;
        }
        if (!parsed.settings().animation().isStill()) {
            warmup.stop();
            err.println("error: '" + output + "' names one image, and " + scene + " is an animation of "
                    + parsed.settings().animation().frames() + " frames: put # signs in the name for the frame number"
                    + " (for example out/frame-####.png), or write a .gif");
            return Main.SCENE_ERROR;
        }
        Scene s;
        try {
            s = parsed.withSettings(override(parsed.settings()));
        } catch (IllegalArgumentException e) {
            err.println("error: " + e.getMessage());
            return Main.SCENE_ERROR;
        }
        warmup.stop();
        Region pixels;
        try {
            pixels = region(s.settings());
        } catch (IllegalArgumentException e) {
            err.println("error: " + e.getMessage());
            return Main.SCENE_ERROR;
        }
        imageOptions = imageOptions.withBackground(s.background().r(), s.background().g(), s.background().b());
        long t1 = System.nanoTime();
        PreparedScene prepared = new PreparedScene(s);
        long t2 = System.nanoTime();

        Output out;
        try {
            out = renderAndWrite(err, prepared, workers, pixels, format, imageOptions);
        } catch (OutOfMemoryError e) {
            err.println("error: out of memory while rendering " + s.settings().width() + " x " + s.settings().height()
                    + ": " + RenderMemory.check(RenderMemory.framebuffer(pixels.pixelCount(), alpha))
                    .message("the render"));
            return Main.FAILURE;
        }
        if (out.error() != null) {
            err.println("error: " + out.error());
            return Main.FAILURE;
        }
        RenderStats stats = out.stats();
        long t3 = t2 + out.renderNanos(), t4 = t3 + out.writeNanos();
        if (!quiet) {
            RenderSettings rs = s.settings();
            err.printf(Locale.ROOT, "image    %d x %d, depth %d, %d sample%s per pixel, %d thread%s%n",
                    rs.width(), rs.height(), rs.depth(), rs.samples() * rs.samples(),
                    rs.samples() == 1 ? "" : "s", stats.threads(), stats.threads() == 1 ? "" : "s");
            if (rs.adaptive()) {
                err.printf(Locale.ROOT, "adaptive threshold %s, up to %d samples: %.2f camera samples per pixel%n",
                        rs.adaptiveThreshold(), rs.maxSamples() * rs.maxSamples(),
                        (double) out.cameraSamples() / pixels.pixelCount());
            }
            err.printf(Locale.ROOT, "cutoff   %s%n", rs.cutoff());
            err.printf(Locale.ROOT, "parse    %8.3f s%n", (t1 - t0) / 1e9);
            err.printf(Locale.ROOT, "prepare  %8.3f s%n", (t2 - t1) / 1e9);
            if (!pixels.isWhole(rs.width(), rs.height())) {
                err.printf(Locale.ROOT, "region   %s: %d x %d pixels%n", pixels, pixels.width(), pixels.height());
            }
            if (out.banded()) {
                err.printf(Locale.ROOT, "render and write, band by band %8.3f s  %s%n", (t4 - t2) / 1e9, output);
            } else {
                err.printf(Locale.ROOT, "render   %8.3f s%n", (t3 - t2) / 1e9);
                err.printf(Locale.ROOT, "write    %8.3f s  %s%n", (t4 - t3) / 1e9, output);
            }
            err.printf(Locale.ROOT, "rays     %d (%.2f million per second, %.2f per thread)%n", stats.rays(),
                    stats.raysPerSecond() / 1e6, stats.raysPerSecond() / 1e6 / stats.threads());
        }
        if (stats.unsettled() > 0) {
            // printed even when quiet: the image is not the model's in these pixels
            err.printf(Locale.ROOT, "note     %d pixels may differ from the model by an 8-bit step or more: the rays the"
                    + " automatic cutoff skipped carry too much light to settle them cheaply (deep glass);"
                    + " --cutoff off renders the model exactly%n", stats.unsettled());
        }
        return Main.OK;
    }

    /**
     * Loads the image writer of {@code format} on a thread of its own while the scene is read
     * ({@link ImageFiles#prepare}): in a fresh JVM, ImageIO's and AWT's classes take longer to
     * load and initialise than the encoding of an 800 x 800 PNG.
     */
    private static void prepareWriter(ImageFormat format, OutputOptions options) {
        Thread t = new Thread(() -> ImageFiles.prepare(format, options), "image-writer-setup");
        t.setDaemon(true);
        t.start();
    }

    /** The options shared with the cluster command, from this command's. */
    private RenderOptions sharedOptions() {
        RenderOptions o = new RenderOptions();
        o.scene = scene;
        o.output = output.toString();
        o.frames = frames;
        o.resume = resume;
        o.width = width;
        o.height = height;
        o.depth = depth;
        o.samples = samples;
        o.adaptive = adaptive;
        o.maxSamples = maxSamples;
        o.cutoff = cutoff;
        o.quiet = quiet;
        return o;
    }

    /** An animation, numbered frames or a GIF ({@link RenderPlan}); the image options are a still's. */
    private int renderAnimation(PrintWriter err) {
        if (region != null || bits != null || gamma != null || alpha || quality != null) {
            err.println("error: --region, --bits, --gamma, --alpha and --quality are options of a single image,"
                    + " not of numbered frames or a GIF");
            return Main.SCENE_ERROR;
        }
        int workers = threads.resolve(err);
        RenderPlan plan;
        try {
            SceneSource source;
            try {
                source = SceneSource.read(scene);
            } catch (SceneException e) {
                throw RenderPlan.sceneErrors(e, scene.toString(), null);
            }
            plan = RenderPlan.make(source, scene.toString(), sharedOptions());
        } catch (RenderPlan.PlanException e) {
            e.lines().forEach(err::println);
            return e.exitCode();
        }
        return renderFrames(plan, workers, resume, quiet, err);
    }

    /**
     * Renders the frames of {@code plan} one after the other, each on {@code workers} threads: to
     * numbered files, each written atomically as soon as it is done (with {@code --resume}, those
     * already complete are skipped), or to one GIF at the end.
     */
    static int renderFrames(RenderPlan plan, int workers, boolean resume, boolean quiet, PrintWriter err) {
        List<Integer> todo = new ArrayList<>();
        int skipped = 0;
        for (int k : plan.frames()) {
            if (resume && plan.kind() == RenderPlan.Kind.FRAMES) {
                Scene s;
                try {
                    s = plan.scene(k);
                } catch (RenderPlan.PlanException e) {
                    e.lines().forEach(err::println);
                    return e.exitCode();
                }
                if (FrameFiles.isComplete(Path.of(plan.output(k)), s.settings().width(), s.settings().height())) {
                    skipped++;
                    continue;
                }
            }
            todo.add(k);
        }
        try {
            plan.check(todo);
        } catch (RenderPlan.PlanException e) {
            e.lines().forEach(err::println);
            return e.exitCode();
        }
        if (!quiet && skipped > 0) {
            err.printf(Locale.ROOT, "resume   %d of %d frames already written%n", skipped, plan.frames().size());
        }
        List<BufferedImage> gif = new ArrayList<>();
        long start = System.nanoTime();
        long rays = 0;
        int n = 0;
        for (int k : todo) {
            Scene s;
            try {
                s = plan.scene(k);
            } catch (RenderPlan.PlanException e) {
                e.lines().forEach(err::println);
                return e.exitCode();
            }
            long f0 = System.nanoTime();
            RenderJob.Result result = Renderer.start(new PreparedScene(s), workers, TileListener.NONE).await();
            rays += result.stats().rays();
            BufferedImage image = ImageFiles.toImage(result.framebuffer());
            String out = plan.output(k);
            if (plan.kind() == RenderPlan.Kind.GIF) {
                gif.add(image);
            } else {
                try {
                    ImageFiles.write(image, Path.of(out), plan.format());
                } catch (IOException e) {
                    err.println("error: cannot write " + out + ": " + e.getMessage());
                    return Main.FAILURE;
                }
            }
            n++;
            if (!quiet) {
                err.printf(Locale.ROOT, "frame %d (%d of %d)  %d x %d  %.3f s%s%n", k, n, todo.size(),
                        s.settings().width(), s.settings().height(), (System.nanoTime() - f0) / 1e9,
                        plan.kind() == RenderPlan.Kind.GIF ? "" : "  " + out);
            }
        }
        if (plan.kind() == RenderPlan.Kind.GIF) {
            try {
                AnimatedGif.write(gif, plan.animation().fps(), Path.of(plan.output()));
            } catch (IOException e) {
                err.println("error: cannot write " + plan.output() + ": " + e.getMessage());
                return Main.FAILURE;
            }
        }
        double seconds = (System.nanoTime() - start) / 1e9;
        if (!quiet) {
            err.printf(Locale.ROOT, "frames   %d in %.2f s: %.1f frames per minute, %d thread%s, %.2f million rays per second%n",
                    n, seconds, seconds > 0 ? 60 * n / seconds : 0, workers, workers == 1 ? "" : "s",
                    seconds > 0 ? rays / seconds / 1e6 : 0);
            if (plan.kind() == RenderPlan.Kind.GIF) {
                err.printf(Locale.ROOT, "wrote    %s (%d frames at %s fps)%n", plan.output(), n, plan.animation().fps());
            }
        }
        return Main.OK;
    }

    /** The image options asked for, checked against the format. */
    private OutputOptions imageOptions(ImageFormat format) {
        OutputOptions o = OutputOptions.DEFAULT;
        if (bits != null) {
            o = o.withBits(bits);
        }
        if (gamma != null) {
            o = o.withGamma(OutputOptions.Gamma.parse(gamma));
        }
        if (quality != null) {
            if (quality < 1 || quality > 100) {
                throw new IllegalArgumentException("--quality lies in [1, 100], got " + quality);
            }
            o = o.withQuality(quality / 100.0);
        }
        o = o.withAlpha(alpha);
        String problem = o.problemWith(format);
        if (problem != null) {
            throw new IllegalArgumentException(problem);
        }
        return o;
    }

    /** The pixels to render: --region, checked against the image size, or the whole image. */
    private Region region(RenderSettings rs) {
        if (region == null) {
            return Region.whole(rs.width(), rs.height());
        }
        Region r = Region.parse(region);
        if (!r.fits(rs.width(), rs.height())) {
            throw new IllegalArgumentException("--region " + r + " lies outside the " + rs.width() + " x " + rs.height()
                    + " image (x1 at most " + rs.width() + ", y1 at most " + rs.height() + ")");
        }
        return r;
    }

    /** What the render and the write gave: figures, or an error for the user. */
    private record Output(RenderStats stats, long cameraSamples, long renderNanos, long writeNanos, boolean banded,
                          String error) {
        static Output failed(String error) {
            return new Output(null, 0, 0, 0, false, error);
        }
    }

    /**
     * Renders and writes the image. The memory it needs is checked first: the whole framebuffer
     * when it fits; else, for an image larger than memory, one band of tile rows at a time as the
     * writer reads them; else nothing is rendered and the message says how much memory is needed.
     */
    private Output renderAndWrite(PrintWriter err, PreparedScene prepared, int workers, Region pixels,
                                  ImageFormat format, OutputOptions options) {
        long writer = ImageFiles.writerBytes(format, options, pixels.width(), pixels.height());
        String what = String.format(Locale.ROOT, "a %d x %d %s render", pixels.width(), pixels.height(), format.name());
        RenderMemory.Estimate whole = RenderMemory.checkCollecting(RenderMemory.framebuffer(pixels.pixelCount(), alpha) + writer);
        Progress progress = new Progress(err, !quiet && System.console() != null);
        if (whole.fits()) {
            long t0 = System.nanoTime();
            RenderJob job = Renderer.start(prepared, workers, TileListener.NONE,
                    Renderer.Options.WHOLE.withRegion(pixels).withCoverage(alpha));
            progress.follow(job);
            RenderJob.Result result;
            try {
                result = job.await();
            } catch (RenderException e) {
                return Output.failed(failure(e, whole, what));
            }
            long t1 = System.nanoTime();
            try {
                ImageFiles.write(PixelRows.of(result.framebuffer(), pixels), output, format, options);
            } catch (IOException e) {
                return Output.failed("cannot write " + output + ": " + e.getMessage());
            }
            return new Output(result.stats(), job.cameraSamplesSoFar(), t1 - t0, System.nanoTime() - t1, false, null);
        }
        RenderMemory.Estimate banded = RenderMemory.checkCollecting(BandRenderer.bandBytes(pixels.width(), alpha) + writer);
        if (!banded.fits()) {
            return Output.failed(banded.message(what));
        }
        if (!quiet) {
            err.println("note: " + whole.message(what).replaceFirst(": give Java.*|: this computer.*", "")
                    + ": rendering it band by band as it is written");
        }
        BandRenderer bands = new BandRenderer(prepared, workers, pixels, alpha);
        Thread shower = new Thread(() -> progress.follow(bands), "progress");
        shower.setDaemon(true);
        shower.start();
        long t0 = System.nanoTime();
        try {
            ImageFiles.write(bands, output, format, options);
        } catch (IOException e) {
            return Output.failed("cannot write " + output + ": " + e.getMessage());
        } catch (RenderException e) {
            return Output.failed(failure(e, banded, what));
        } finally {
            bands.finish();
            try {
                shower.join();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
        long nanos = System.nanoTime() - t0;
        RenderStats stats = new RenderStats(pixels.width(), pixels.height(), Math.min(workers, bands.tilesTotal()),
                bands.tilesDone(), bands.tilesTotal(), bands.rays(), nanos, RenderStats.Outcome.COMPLETED);
        return new Output(stats, bands.cameraSamples(), nanos, 0, true, null);
    }

    private static String failure(RenderException e, RenderMemory.Estimate estimate, String what) {
        if (e.getCause() instanceof OutOfMemoryError) {
            return "out of memory: " + estimate.message(what);
        }
        return e.getMessage();
    }

    /** The report of the scene's errors, written line by line as it is made, and their count. */
    private void printErrors(SceneException e, PrintWriter err) {
        try {
            ErrorReport.write(e, err);
            ErrorReport.writeWarnings(e.warnings(), e.warnings().size(), err);
        } catch (IOException impossible) {
            throw new UncheckedIOException(impossible); // a PrintWriter does not throw
        }
        long n = e.count();
        err.println(n + (n == 1 ? " error" : " errors") + " in " + Printable.escape(scene.toString()));
        err.flush();
    }

    /** The report of a scene's warnings (bounded as the errors are), written line by line. */
    static void printWarnings(List<SceneError> warnings, long count, PrintWriter err) {
        try {
            ErrorReport.writeWarnings(warnings, count, err);
        } catch (IOException impossible) {
            throw new UncheckedIOException(impossible); // a PrintWriter does not throw
        }
        err.flush();
    }

    /**
     * Why the output must not be written, or null: it is the scene file or a file the scene read
     * (the same file by {@link Files#isSameFile}, whatever path or link names it), which the
     * image would destroy.
     */
    private String outputClash(List<Path> inputs) {
        if (!Files.exists(output)) {
            return null;
        }
        for (int i = 0; i < inputs.size(); i++) {
            Path input = inputs.get(i);
            boolean same;
            try {
                same = Files.isSameFile(output, input);
            } catch (IOException e) {
                same = false; // an input that is gone cannot be overwritten
            }
            if (same) {
                return "the output " + Printable.escape(output.toString()) + " is "
                        + (i == 0 ? "the scene file itself" : "a file the scene reads (" + Printable.escape(input.toString()) + ")")
                        + ": writing the image would destroy it; choose another output file";
            }
        }
        return null;
    }

    private RenderSettings override(RenderSettings r) {
        return sharedOptions().overrides().apply(r);
    }
}
