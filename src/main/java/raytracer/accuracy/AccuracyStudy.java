package raytracer.accuracy;

import java.io.PrintWriter;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import raytracer.render.Framebuffer;
import raytracer.render.PreparedScene;
import raytracer.render.RenderJob;
import raytracer.render.Renderer;
import raytracer.render.TileListener;
import raytracer.scene.Cutoff;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;

/**
 * Renders the reference of each scene of the study and then each setting, timing it and
 * measuring its error. Each timed figure is the fastest of several renders, after a warm-up that
 * lets the JIT compile the render paths: the fastest run is the one least disturbed by other work
 * on the machine. The settings of a scene are rendered in rounds, each setting once a round (or
 * repeatedly for {@link #ROUND_NANOS} if it is faster), for at least {@link Config#minRuns()} rounds and then until {@link Config#minSeconds()} per setting
 * have been spent or {@link Config#maxRuns()} rounds made. Stateless.
 */
public final class AccuracyStudy {

    /**
     * How the study runs. Immutable.
     *
     * @param width            image width
     * @param height           image height
     * @param threads          render threads
     * @param referenceSamples samples per axis of the reference
     * @param minRuns          timed renders per setting, at least
     * @param maxRuns          timed renders per setting, at most
     * @param minSeconds       time spent on one setting's renders before stopping at fewer than {@code maxRuns}
     */
    public record Config(int width, int height, int threads, int referenceSamples, int minRuns, int maxRuns,
                         double minSeconds) {
        public Config {
            if (width < 1 || height < 1 || threads < 1 || referenceSamples < 1 || minRuns < 1 || maxRuns < minRuns) {
                throw new IllegalArgumentException("bad study configuration");
            }
        }

        public static Config standard(int threads) {
            return new Config(160, 120, threads, 16, 3, 15, 0.4);
        }
    }

    /**
     * Everything measured on one scene. Immutable once built.
     *
     * @param scene            the scene
     * @param reference        its reference image
     * @param referenceSeconds time of the reference render
     * @param measurements     one per setting, in the order of {@link #settingsFor}
     */
    public record SceneResult(StudyScene scene, Framebuffer reference, double referenceSeconds,
                              List<Measurement> measurements) {
        public SceneResult {
            measurements = List.copyOf(measurements);
        }

        /** The measurement of the setting labelled {@code label}, or null. */
        public Measurement find(String label) {
            return measurements.stream().filter(m -> m.setting().label().equals(label)).findFirst().orElse(null);
        }
    }

    private AccuracyStudy() {
    }

    /** The adaptive thresholds and refined sample counts the study tries. */
    public static final double[] ADAPTIVE_THRESHOLDS = {0.2, 0.1, 0.05, 0.02};

    /**
     * The settings of the study for a scene of reflection bound {@code fullDepth}: uniform 1 to 4
     * samples per axis, adaptive sampling at several thresholds with 4 x 4 to 8 x 8 samples in
     * refined pixels, depths 1 to 5 (and the full depth when larger) with and without the
     * cutoff, and fixed cutoff weights.
     */
    public static List<Setting> settingsFor(int fullDepth) {
        List<Setting> s = new ArrayList<>();
        for (int n = 1; n <= 4; n++) {
            s.add(Setting.uniform(n));
        }
        for (double t : ADAPTIVE_THRESHOLDS) {
            s.add(Setting.adaptive(t, 4));
        }
        for (int max = 5; max <= 6; max++) {
            s.add(Setting.adaptive(0.1, max));
            s.add(Setting.adaptive(0.05, max));
        }
        s.add(Setting.adaptive(0.05, 8));
        List<Integer> depths = new ArrayList<>();
        for (int d = 1; d <= Math.min(5, fullDepth); d++) {
            depths.add(d);
        }
        if (fullDepth > 5) {
            if (fullDepth > 8) {
                depths.add(8);
            }
            depths.add(fullDepth);
        }
        for (boolean cutoff : new boolean[] {false, true}) {
            for (int d : depths) {
                s.add(Setting.depth(d, cutoff));
            }
        }
        s.add(Setting.fixedCutoff(0.01));
        s.add(Setting.fixedCutoff(0.05));
        return List.copyOf(s);
    }

    /** Runs the study on {@code scenes}, writing one line per render to {@code log}. */
    public static List<SceneResult> run(Config config, List<StudyScene> scenes, PrintWriter log) {
        warmUp(config, scenes);
        List<SceneResult> results = new ArrayList<>();
        for (StudyScene study : scenes) {
            Scene scene = study.scene();
            RenderSettings full = scene.settings();
            RenderJob.Result ref = render(scene.withSettings(full.withSamples(config.referenceSamples())
                    .withCutoff(Cutoff.OFF)), config.threads());
            Framebuffer reference = ref.framebuffer();
            log.printf(Locale.ROOT, "%-12s reference %dx%d samples, depth %d: %.2f s%n", study.name(),
                    config.referenceSamples(), config.referenceSamples(), full.depth(), ref.stats().seconds());
            log.flush();
            Framebuffer fullDepth = render(scene.withSettings(full.withSamples(1).withCutoff(Cutoff.OFF)),
                    config.threads()).framebuffer();
            List<Setting> settings = settingsFor(full.depth());
            List<Timed> timed = new ArrayList<>();
            for (Setting setting : settings) {
                timed.add(new Timed(study, setting));
            }
            // Round robin: every setting once per round, so that a burst of other work on the
            // machine slows one round of all settings rather than all runs of one.
            long spent = 0;
            for (int round = 0; round < config.maxRuns(); round++) {
                if (round >= config.minRuns() && spent >= config.minSeconds() * 1e9 * settings.size()) {
                    break;
                }
                for (Timed t : timed) {
                    spent += t.run(config.threads());
                }
            }
            Map<Integer, Framebuffer> uncut = new HashMap<>();
            for (Timed t : timed) {
                if (t.setting.family() == Setting.Family.DEPTH) {
                    uncut.put(t.settings.depth(), t.last.framebuffer());
                }
            }
            uncut.putIfAbsent(full.depth(), fullDepth);
            List<Measurement> rows = new ArrayList<>();
            for (Timed t : timed) {
                Measurement m = t.measurement(reference, fullDepth, uncut);
                rows.add(m);
                log.printf(Locale.ROOT, "%-12s %-28s %8.1f ms (best of %2d)  %6.2f samples/px  RMSE %6.3f  max %3d%n",
                        study.name(), m.setting().label(), m.seconds() * 1e3, m.runs(), m.samplesPerPixel(),
                        m.error().rmse(), m.error().max());
                log.flush();
            }
            results.add(new SceneResult(study, reference, ref.stats().seconds(), rows));
        }
        return List.copyOf(results);
    }

    /** Time each setting spends rendering in a round, at least (one render, if it is longer). */
    static final long ROUND_NANOS = 30_000_000L;

    /** The timed renders of one setting on one scene. */
    private static final class Timed {
        private final StudyScene study;
        private final Setting setting;
        private final RenderSettings settings;
        private final PreparedScene prepared;
        private long best = Long.MAX_VALUE;
        private int runs;
        private long cameraSamples;
        private RenderJob.Result last;

        Timed(StudyScene study, Setting setting) {
            this.study = study;
            this.setting = setting;
            this.settings = setting.apply(study.scene().settings());
            this.prepared = new PreparedScene(study.scene().withSettings(settings));
        }

        /**
         * Renders once, and again until {@link #ROUND_NANOS} have passed, so that a render of a few
         * milliseconds is timed many times; returns the time spent in nanoseconds.
         */
        long run(int threads) {
            long spent = 0;
            do {
                RenderJob job = Renderer.start(prepared, threads, TileListener.NONE);
                last = job.await();
                cameraSamples = job.cameraSamplesSoFar();
                long nanos = last.stats().nanos();
                best = Math.min(best, nanos);
                runs++;
                spent += nanos;
            } while (spent < ROUND_NANOS);
            return spent;
        }

        /** @param uncut the one-sample images without cutoff, by depth */
        Measurement measurement(Framebuffer reference, Framebuffer fullDepth, Map<Integer, Framebuffer> uncut) {
            double pixels = (double) settings.width() * settings.height();
            ImageError error = ImageError.between(last.framebuffer(), reference);
            ImageError vsFull = setting.isDepthStudy() ? ImageError.between(last.framebuffer(), fullDepth) : null;
            boolean cut = setting.family() == Setting.Family.DEPTH_CUTOFF || setting.family() == Setting.Family.FIXED_CUTOFF;
            ImageError change = cut && uncut.containsKey(settings.depth())
                    ? ImageError.between(last.framebuffer(), uncut.get(settings.depth())) : null;
            return new Measurement(study.name(), setting, settings.depth(), best / 1e9, runs, cameraSamples / pixels,
                    last.stats().rays() / pixels, error, vsFull, change);
        }
    }

    /** Renders every scene a few times with uniform and adaptive sampling, so that timed runs see compiled code. */
    private static void warmUp(Config config, List<StudyScene> scenes) {
        for (int round = 0; round < 3; round++) {
            for (StudyScene s : scenes) {
                RenderSettings r = s.scene().settings();
                render(s.scene().withSettings(r.withSamples(1)), config.threads());
                render(s.scene().withSettings(r.withSampling(1, 0.05, 4)), config.threads());
                render(s.scene().withSettings(r.withSamples(2).withCutoff(Cutoff.AUTO)), config.threads());
            }
        }
    }

    static RenderJob.Result render(Scene scene, int threads) {
        return Renderer.start(scene, threads, TileListener.NONE).await();
    }
}
