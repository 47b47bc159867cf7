package raytracer.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import raytracer.accuracy.AccuracyStudy;
import raytracer.accuracy.SpeedErrorReport;
import raytracer.accuracy.StudyScene;
import raytracer.accuracy.StudyScenes;

/** {@code accuracy [--out DIR]}: the speed-versus-error study and its report. */
@Command(name = "accuracy", mixinStandardHelpOptions = true,
        description = {"Measures render time against image error on a fixed set of scenes",
                "(edges, thin features, highlights, reflections, facing mirrors, and the",
                "Stanford bunny when ../shared/models is present): renders a reference",
                "(16 x 16 samples per pixel, full depth, no cutoff), then uniform sampling",
                "1x1 to 4x4, adaptive sampling at several thresholds, depths 1 to 5 with and",
                "without the cutoff, and fixed cutoffs; writes DIR/speed-vs-error.md,",
                "DIR/speed-vs-error.csv and the images and plots under DIR/images/.",
                "Takes about two minutes at the default size on two cores."},
        footer = {"", "Exit codes: 0 success, 1 failure (I/O or internal), 2 bad usage."})
public final class AccuracyCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Option(names = "--out", paramLabel = "DIR", defaultValue = "docs",
            description = "Folder to write the report into (default: ${DEFAULT-VALUE}).")
    Path out;

    @Option(names = "--width", paramLabel = "W", defaultValue = "160", description = "Image width (default: ${DEFAULT-VALUE}).")
    int width;

    @Option(names = "--height", paramLabel = "H", defaultValue = "120", description = "Image height (default: ${DEFAULT-VALUE}).")
    int height;

    @Option(names = "--scenes", paramLabel = "NAME", split = ",",
            description = "Only these scenes, by name (default: all).")
    List<String> scenes;

    @Option(names = "--runs", paramLabel = "N", defaultValue = "3",
            description = "Timed renders of each setting, at least (default: ${DEFAULT-VALUE}).")
    int runs;

    @Option(names = "--seconds-per-setting", paramLabel = "S", defaultValue = "0.4",
            description = {"Keep timing a scene's settings in rounds until S seconds per setting are spent",
                    "(at most 15 rounds; default: ${DEFAULT-VALUE}). 0 makes exactly --runs rounds."})
    double secondsPerSetting;

    @Mixin
    ThreadsOption threads;

    @Option(names = "--quiet", description = "Print nothing but errors.")
    boolean quiet;

    @Override
    public Integer call() {
        PrintWriter err = spec.commandLine().getErr();
        if (width < 1 || height < 1 || runs < 1 || !(secondsPerSetting >= 0)) {
            err.println("error: --width, --height and --runs must be positive, --seconds-per-setting not negative");
            return Main.SCENE_ERROR;
        }
        int workers = threads.resolve();
        AccuracyStudy.Config standard = AccuracyStudy.Config.standard(workers);
        AccuracyStudy.Config config = new AccuracyStudy.Config(width, height, workers, standard.referenceSamples(),
                runs, Math.max(runs, standard.maxRuns()), secondsPerSetting);
        List<StudyScene> all = StudyScenes.all(width, height);
        List<StudyScene> chosen = scenes == null ? all : all.stream().filter(s -> scenes.contains(s.name())).toList();
        if (scenes != null && chosen.size() != scenes.size()) {
            err.println("error: unknown scene in " + scenes + "; the scenes are "
                    + all.stream().map(StudyScene::name).toList());
            return Main.SCENE_ERROR;
        }
        long t0 = System.nanoTime();
        PrintWriter log = quiet ? new PrintWriter(PrintWriter.nullWriter()) : err;
        List<AccuracyStudy.SceneResult> results = AccuracyStudy.run(config, chosen, log);
        double seconds = (System.nanoTime() - t0) / 1e9;
        SpeedErrorReport.Verdict verdict;
        try {
            verdict = SpeedErrorReport.write(out, config, results, seconds);
        } catch (IOException e) {
            err.println("error: cannot write the report into " + out + ": " + e.getMessage());
            return Main.FAILURE;
        }
        if (!quiet) {
            for (String[] row : verdict.targetRows()) {
                err.printf(Locale.ROOT, "%-4s %-12s %s%n", row[3], row[1], row[2]);
            }
            err.println("recommended: " + verdict.recommendation());
            err.printf(Locale.ROOT, "wrote %s (%.0f s)%n", out.resolve("speed-vs-error.md"), seconds);
        }
        return Main.OK;
    }
}
