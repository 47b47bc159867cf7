package raytracer.cli;

import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Spec;
import raytracer.render.Renderer;

/** The {@code --threads N} option that every rendering command shares. */
final class ThreadsOption {

    @Spec(Spec.Target.MIXEE)
    CommandSpec spec;

    private int threads;

    @Option(names = "--threads", paramLabel = "N", description = "Worker threads (default: one per core).")
    void setThreads(int n) {
        if (n < 1) {
            throw new ParameterException(spec.commandLine(), "--threads must be at least 1, got " + n);
        }
        threads = n;
    }

    /** The threads asked for, or one per core. */
    int resolve() {
        return threads > 0 ? threads : Renderer.defaultThreads();
    }
}
