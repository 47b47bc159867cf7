package raytracer.accuracy;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.time.LocalDate;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import raytracer.image.ImageFiles;
import raytracer.render.Framebuffer;
import raytracer.render.PreparedScene;
import raytracer.render.RenderJob;
import raytracer.render.Renderer;
import raytracer.render.TileListener;
import raytracer.scene.Scene;

/**
 * Writes the study's results: {@code speed-vs-error.md} (tables, targets, Pareto fronts, the
 * recommended setting), {@code speed-vs-error.csv}, and under {@code images/} for each scene its
 * reference, a map of where adaptive sampling spent its samples, and the plot of error against
 * time. Stateless.
 */
public final class SpeedErrorReport {

    /** The setting with which the uniform targets are compared. */
    public static final String UNIFORM_4X4 = Setting.uniform(4).label();

    private SpeedErrorReport() {
    }

    /** What the study says about the targets and the recommendation. Immutable. */
    public record Verdict(List<String[]> targetRows, Setting recommended, String recommendation) {
    }

    /**
     * Writes the report into {@code dir}.
     *
     * @param seconds how long the whole study took, for the record
     */
    public static Verdict write(Path dir, AccuracyStudy.Config config, List<AccuracyStudy.SceneResult> results,
                                double seconds) throws IOException {
        Path images = dir.resolve("images");
        Files.createDirectories(images);
        Verdict verdict = judge(results);
        Setting mapped = verdict.recommended().family() == Setting.Family.ADAPTIVE ? verdict.recommended()
                : Setting.adaptive(0.05, 4);
        for (AccuracyStudy.SceneResult r : results) {
            String name = r.scene().name();
            ImageFiles.write(enlarged(image(r.reference()), ENLARGEMENT),
                    images.resolve("speed-vs-error-" + name + "-reference.png"));
            ImageFiles.write(enlarged(sampleMap(r.scene(), mapped, r.reference(), config.threads()), ENLARGEMENT),
                    images.resolve("speed-vs-error-" + name + "-samples.png"));
            ImageFiles.write(ErrorTimePlot.draw(r, 900, 600), images.resolve("speed-vs-error-" + name + "-plot.png"));
        }
        writeAtomically(dir.resolve("speed-vs-error.csv"), csv(results));
        writeAtomically(dir.resolve("speed-vs-error.md"), markdown(config, results, verdict, mapped, seconds));
        return verdict;
    }

    // ---------------------------------------------------------------------------------------
    // Targets and recommendation

    static Verdict judge(List<AccuracyStudy.SceneResult> results) {
        List<String[]> rows = new ArrayList<>();
        for (AccuracyStudy.SceneResult r : results) {
            Measurement u4 = r.find(UNIFORM_4X4);
            if (u4 == null) {
                continue;
            }
            Measurement best = r.measurements().stream()
                    .filter(m -> m.setting().family() == Setting.Family.ADAPTIVE)
                    .filter(m -> m.error().rmse() <= u4.error().rmse())
                    .min(Comparator.comparingDouble(Measurement::seconds)).orElse(null);
            String measured;
            String met;
            if (best == null) {
                measured = String.format(Locale.ROOT, "no adaptive setting reaches RMSE %.3f", u4.error().rmse());
                met = "no";
            } else {
                double ratio = best.seconds() / u4.seconds();
                measured = String.format(Locale.ROOT,
                        "%s: RMSE %.3f against %.3f, in %.1f ms against %.1f ms (%.0f%% of the time, %.0f%% of the camera samples)",
                        best.setting().label(), best.error().rmse(), u4.error().rmse(), best.seconds() * 1e3,
                        u4.seconds() * 1e3, 100 * ratio, 100 * best.samplesPerPixel() / u4.samplesPerPixel());
                met = ratio <= 1.0 / 3 ? "yes" : "no";
            }
            Measurement close = r.measurements().stream()
                    .filter(m -> m.setting().family() == Setting.Family.ADAPTIVE)
                    .filter(m -> m.error().rmse() <= 1.01 * u4.error().rmse())
                    .min(Comparator.comparingDouble(Measurement::seconds)).orElse(null);
            if (close != null && close != best) {
                measured += String.format(Locale.ROOT, "; within 1%% of that RMSE (%.3f): %s in %.0f%% of the time",
                        close.error().rmse(), close.setting().label(), 100 * close.seconds() / u4.seconds());
            }
            rows.add(new String[] {"adaptive reaches the RMSE of uniform 4x4 in at most 1/3 of its time"
                    + (r.scene().edgeHeavy() ? " (edge-heavy scene)" : " (not an edge-heavy scene: for information)"),
                    r.scene().name(), measured, r.scene().edgeHeavy() ? met : "(" + met + ")"});
        }
        for (AccuracyStudy.SceneResult r : results) {
            int full = r.scene().scene().settings().depth();
            Measurement off = r.find(Setting.depth(full, false).label());
            Measurement auto = r.find(Setting.depth(full, true).label());
            if (off == null || auto == null || auto.cutoffChange() == null) {
                continue;
            }
            double timeSaved = 1 - auto.seconds() / off.seconds(), raysSaved = 1 - auto.raysPerPixel() / off.raysPerPixel();
            ImageError change = auto.cutoffChange();
            String measured = String.format(Locale.ROOT,
                    "depth %d: %.1f ms against %.1f ms (%.1f%% of the time and %.1f%% of the rays saved); "
                            + "largest change %d/255, %.2f%% of pixels changed",
                    full, auto.seconds() * 1e3, off.seconds() * 1e3, 100 * timeSaved, 100 * raysSaved, change.max(),
                    100 * change.shareOff0());
            // Saving time means saving a measurable share of the work, not a timing fluctuation.
            boolean met = change.max() <= 1 && raysSaved > 0.01 && timeSaved > 0;
            rows.add(new String[] {"the automatic cutoff saves time with no pixel off by more than 1/255"
                    + (r.scene().reflective() ? " (reflective scene)" : " (for information)"),
                    r.scene().name(), measured, r.scene().reflective() ? (met ? "yes" : "no") : "(" + (met ? "yes" : "no") + ")"});
        }
        return recommend(results, rows);
    }

    /**
     * The cheapest uniform or adaptive setting whose RMSE is at most that of uniform 4x4 on every
     * scene, cost being the mean over scenes of its time relative to uniform 4x4.
     */
    private static Verdict recommend(List<AccuracyStudy.SceneResult> results, List<String[]> targetRows) {
        List<Setting> candidates = results.get(0).measurements().stream().map(Measurement::setting)
                .filter(s -> s.family() == Setting.Family.UNIFORM || s.family() == Setting.Family.ADAPTIVE).toList();
        Setting best = null;
        double bestCost = Double.POSITIVE_INFINITY, bestWorst = Double.POSITIVE_INFINITY;
        Setting fallback = null;
        for (Setting s : candidates) {
            double cost = 0, worst = 0;
            for (AccuracyStudy.SceneResult r : results) {
                Measurement m = r.find(s.label()), u4 = r.find(UNIFORM_4X4);
                cost += m.seconds() / u4.seconds() / results.size();
                worst = Math.max(worst, m.error().rmse() / u4.error().rmse());
            }
            if (worst <= 1 && cost < bestCost) {
                best = s;
                bestCost = cost;
            }
            if (worst < bestWorst) {
                fallback = s;
                bestWorst = worst;
            }
        }
        String text;
        if (best != null) {
            text = String.format(Locale.ROOT, "`%s`: on every scene its RMSE is at most that of uniform 4x4, "
                    + "in %.0f%% of its time on average over the scenes", best.label(), 100 * bestCost);
        } else {
            best = fallback;
            text = String.format(Locale.ROOT, "`%s`: no setting matches uniform 4x4 on every scene; this one comes "
                    + "closest (its RMSE is at most %.2f times that of 4x4)", best.label(), bestWorst);
        }
        return new Verdict(List.copyOf(targetRows), best, text);
    }

    // ---------------------------------------------------------------------------------------
    // Images

    /** Pictures are shown at this many times their size, each pixel a square (the study's images are small). */
    static final int ENLARGEMENT = 2;

    static BufferedImage image(Framebuffer f) {
        BufferedImage out = new BufferedImage(f.width(), f.height(), BufferedImage.TYPE_INT_RGB);
        out.setRGB(0, 0, f.width(), f.height(), f.toRgb8(), 0, f.width());
        return out;
    }

    static BufferedImage enlarged(BufferedImage in, int k) {
        BufferedImage out = new BufferedImage(in.getWidth() * k, in.getHeight() * k, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < out.getHeight(); y++) {
            for (int x = 0; x < out.getWidth(); x++) {
                out.setRGB(x, y, in.getRGB(x / k, y / k));
            }
        }
        return out;
    }

    /** The reference, dimmed, with the pixels that adaptive sampling refined in green. */
    static BufferedImage sampleMap(StudyScene study, Setting setting, Framebuffer reference, int threads) {
        Scene scene = study.scene();
        PreparedScene prepared = new PreparedScene(scene.withSettings(setting.apply(scene.settings())));
        RenderJob job = Renderer.startMappingSamples(prepared, threads, TileListener.NONE);
        job.await();
        int[] map = job.samplesPerPixel();
        int w = reference.width(), h = reference.height();
        BufferedImage out = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int rgb = reference.rgb8(x, y);
                int grey = ((rgb >> 16 & 255) + (rgb >> 8 & 255) + (rgb & 255)) / 9;
                boolean refined = map[y * w + x] > setting.samples() * setting.samples();
                out.setRGB(x, y, refined ? (grey << 16 | Math.min(255, 110 + grey) << 8 | grey) : grey * 0x010101);
            }
        }
        return out;
    }

    // ---------------------------------------------------------------------------------------
    // Text

    static String csv(List<AccuracyStudy.SceneResult> results) {
        StringBuilder b = new StringBuilder("scene,family,setting,depth,seconds,runs,camera_samples_per_pixel,"
                + "rays_per_pixel,rmse,max,psnr,share_off_2,share_off_0,depth_only_rmse,depth_only_max,"
                + "cutoff_change_max,cutoff_changed_share\n");
        for (AccuracyStudy.SceneResult r : results) {
            for (Measurement m : r.measurements()) {
                ImageError e = m.error(), d = m.errorVsFullDepth(), c = m.cutoffChange();
                b.append(String.format(Locale.ROOT, "%s,%s,%s,%d,%.6f,%d,%.4f,%.4f,%.4f,%d,%.3f,%.5f,%.5f,%s,%s,%s,%s%n",
                        m.scene(), m.setting().family().name().toLowerCase(Locale.ROOT), m.setting().label(), m.depth(),
                        m.seconds(), m.runs(), m.samplesPerPixel(), m.raysPerPixel(), e.rmse(), e.max(), e.psnr(),
                        e.shareOff2(), e.shareOff0(),
                        d == null ? "" : String.format(Locale.ROOT, "%.4f", d.rmse()), d == null ? "" : d.max(),
                        c == null ? "" : c.max(), c == null ? "" : String.format(Locale.ROOT, "%.5f", c.shareOff0())));
            }
        }
        return b.toString();
    }

    static String markdown(AccuracyStudy.Config config, List<AccuracyStudy.SceneResult> results, Verdict verdict,
                           Setting mapped, double seconds) {
        StringBuilder b = new StringBuilder();
        b.append("# Speed against error\n\n");
        b.append("""
                A raytracer trades time for accuracy in three places: how many rays it sends through each
                pixel (antialiasing), how deep it follows mirror reflections, and when it stops following a
                reflection that can no longer change the picture. This page measures that trade on a fixed set
                of scenes: for each setting, how long the render takes and how far its image is from a reference.

                """);
        b.append(String.format(Locale.ROOT, """
                Every figure on this page was written by the `accuracy` command, not by hand:

                ```
                java -jar target/raytracer.jar accuracy --out docs
                ```

                It ran on %s with %d processors reported by the JVM (Java %s), rendering with %d threads, at
                **%d x %d pixels**: small images, so that the whole study (%d scenes, %d settings each, every
                setting rendered several times) takes a few minutes; this run took %.0f s. The raw figures are in
                [speed-vs-error.csv](speed-vs-error.csv).

                """, LocalDate.now(), Runtime.getRuntime().availableProcessors(), System.getProperty("java.version"),
                config.threads(), config.width(), config.height(), results.size(),
                results.get(0).measurements().size(), seconds));
        b.append(String.format(Locale.ROOT, """
                ## How it is measured

                - **Reference**: %d x %d stratified samples per pixel, the scene's full reflection depth, no
                  cutoff.
                - **Error**, against the reference, on the 8-bit values the output holds (each channel clamped to
                  [0, 1], then `round(255 v)`): the RMSE over all channels, the maximum channel error, the PSNR
                  (`20 log10(255 / RMSE)`, in dB) and the share of pixels with a channel off by more than 2/255.
                - **Time**: the render proper (not parsing or preparing the scene), the fastest of several
                  renders (%d rounds at least, %d at most, a setting faster than 30 ms being rendered
                  repeatedly within a round), after a warm-up that lets the JIT compile the code. The
                  settings of a scene are rendered in rounds, each once per round, so that other work on the
                  machine slows all settings alike; the fastest run is the least disturbed one. Times of a few
                  milliseconds remain noisy; the camera samples and rays per pixel are exact counts and
                  show the same costs without noise.
                - **Camera samples per pixel** count the primary rays; for adaptive sampling they include the
                  one-pixel ring of base samples that each 32 x 32 tile computes around itself (about 13%% of
                  one sample per pixel). **Rays per pixel** count all rays: camera, shadow and reflected.

                ## The settings

                - `NxN` (uniform): N x N stratified samples in every pixel, each jittered in its cell with a
                  fixed seed per pixel; `1x1` is the pixel-centre image of the reference model.
                - `adaptive T max MxM`: one sample at the pixel centre, then M x M samples (the same as uniform
                  MxM) in every pixel that differs from one of its 8 neighbours by more than T (on the [0, 1]
                  scale, in any channel), or whose path met other objects or shadows than a neighbour's; and
                  then, from each refined pixel, in each neighbour that its outer samples show to differ from
                  what that neighbour's centre saw (this follows an edge or a thin line past the places where the
                  centres missed it, within a tile).
                - `depth d`: one sample, reflections followed d bounces; `cutoff auto` adds the automatic
                  contribution cutoff, whose threshold is derived from the scene so that a cut path loses less
                  than half an 8-bit step, and which then traces the cut paths of the pixels whose 8-bit value
                  they could move (see [the scene language](scene-language.md#image-quality-and-speed)).
                - `cutoff W`: one sample, full depth, paths stopped when their weight falls below the fixed W.
                - The uniform and adaptive settings use the automatic cutoff (the default).

                """, config.referenceSamples(), config.referenceSamples(), config.minRuns(), config.maxRuns()));

        b.append("## Targets\n\n| target | scene | measured | met |\n|---|---|---|---|\n");
        for (String[] row : verdict.targetRows()) {
            b.append("| ").append(String.join(" | ", row)).append(" |\n");
        }
        b.append("\nA \"(yes)\" or \"(no)\" in brackets is for information: the target does not apply to that scene.\n"
                + "For the cutoff, \"saves time\" means that it saves more than 1% of the rays and that the measured\n"
                + "time is lower.\n\n");

        b.append("## Recommended default\n\n");
        b.append("For final images: ").append(verdict.recommendation()).append(". Its figures:\n\n");
        b.append("| scene | time (ms) | RMSE | uniform 4x4 time (ms) | uniform 4x4 RMSE |\n|---|---|---|---|---|\n");
        for (AccuracyStudy.SceneResult r : results) {
            Measurement m = r.find(verdict.recommended().label()), u4 = r.find(UNIFORM_4X4);
            b.append(String.format(Locale.ROOT, "| %s | %.1f | %.3f | %.1f | %.3f |%n", r.scene().name(),
                    m.seconds() * 1e3, m.error().rmse(), u4.seconds() * 1e3, u4.error().rmse()));
        }
        int worstChange = 0;
        double changedShare = 0;
        for (AccuracyStudy.SceneResult r : results) {
            for (Measurement m : r.measurements()) {
                if (m.setting().family() == Setting.Family.DEPTH_CUTOFF && m.cutoffChange() != null) {
                    worstChange = Math.max(worstChange, m.cutoffChange().max());
                    changedShare = Math.max(changedShare, m.cutoffChange().shareOff0());
                }
            }
        }
        b.append(String.format(Locale.ROOT, """

                For previews and for checking a scene against the reference model, one sample per pixel
                (`samples 1`, the default) is the fastest setting and the model's own image. The automatic
                cutoff stays on by default: it settles every pixel whose 8-bit value the rays it skipped could
                move, so that its 8-bit image is the model's (docs/model.md), and on these scenes, at every
                depth, it changed pixels by at most %d/255 (at most %.2f%% of the pixels of a render changed at
                all: the "cutoff alone" column below). Depth 5, the default,
                is the model's bound; the depth rows show what each bounce adds on each scene.

                """, worstChange, 100 * changedShare));

        b.append("## Results by scene\n\n");
        for (AccuracyStudy.SceneResult r : results) {
            String name = r.scene().name();
            b.append("### ").append(name).append("\n\n").append(capitalised(r.scene().description()));
            b.append(String.format(Locale.ROOT, ". Reference rendered in %.1f s. Left: the reference; right: where `%s` "
                    + "refines (green); both at twice their size.%n%n", r.referenceSeconds(), mapped.label()));
            b.append(String.format("![%s: reference](images/speed-vs-error-%s-reference.png) "
                    + "![%s: refined pixels](images/speed-vs-error-%s-samples.png)%n%n", name, name, name, name));
            b.append(String.format("![%s: error against time](images/speed-vs-error-%s-plot.png)%n%n", name, name));
            List<Measurement> front = ParetoFront.of(r.measurements());
            b.append("Pareto front (no other setting is both faster and more accurate): ");
            List<String> parts = new ArrayList<>();
            for (Measurement m : front) {
                parts.add(String.format(Locale.ROOT, "`%s` (%.1f ms, RMSE %.3f)", m.setting().label(),
                        m.seconds() * 1e3, m.error().rmse()));
            }
            b.append(String.join(", ", parts)).append(".\n\n");
            b.append("| setting | time (ms) | camera samples/px | rays/px | RMSE | max | PSNR (dB) | off > 2/255 "
                    + "| depth alone: RMSE, max | cutoff alone: max, pixels changed | front |\n");
            b.append("|---|---:|---:|---:|---:|---:|---:|---:|---|---|---|\n");
            for (Measurement m : r.measurements()) {
                ImageError e = m.error(), d = m.errorVsFullDepth(), c = m.cutoffChange();
                b.append(String.format(Locale.ROOT, "| %s | %.2f | %.2f | %.2f | %.3f | %d | %.1f | %.2f%% | %s | %s | %s |%n",
                        m.setting().label(), m.seconds() * 1e3, m.samplesPerPixel(), m.raysPerPixel(), e.rmse(), e.max(),
                        e.psnr(), 100 * e.shareOff2(),
                        d == null ? "" : String.format(Locale.ROOT, "%.3f, %d", d.rmse(), d.max()),
                        c == null ? "" : String.format(Locale.ROOT, "%d, %.2f%%", c.max(), 100 * c.shareOff0()),
                        front.contains(m) ? "yes" : ""));
            }
            b.append("\n");
        }
        b.append("""
                ## Reading the tables

                - "depth alone" compares a one-sample render with the one-sample render at full depth without
                  cutoff: it isolates what the missing bounces (and the cutoff) change, without the aliasing that
                  dominates the error against the reference.
                - "cutoff alone" compares a render with the cutoff against the same render without it.
                - Adaptive sampling has a limit: a feature that no pixel centre of a tile touches (a line much
                  thinner than a pixel, nearly parallel to a row) is not found in that tile, because the search
                  along an edge stops at the tile's border. The `thin` scene shows it.
                """);
        return b.toString();
    }

    private static String capitalised(String s) {
        return s.isEmpty() ? s : Character.toUpperCase(s.charAt(0)) + s.substring(1);
    }

    private static void writeAtomically(Path file, String text) throws IOException {
        Path parent = file.toAbsolutePath().getParent();
        Path tmp = Files.createTempFile(parent, "." + file.getFileName(), ".tmp");
        try {
            Files.writeString(tmp, text, StandardCharsets.UTF_8);
            Files.move(tmp, file, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
        } finally {
            Files.deleteIfExists(tmp);
        }
    }
}
