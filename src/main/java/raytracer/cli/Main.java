package raytracer.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Parameters;
import raytracer.lang.SceneParser;

/**
 * The program: {@code raytracer [SCENE]} opens the window, {@code raytracer render ...} renders
 * headless. Exit codes: 0 success, 1 failure (I/O, internal), 2 bad usage or scene errors.
 */
@Command(name = "raytracer", mixinStandardHelpOptions = true, versionProvider = Main.Version.class,
        description = {"A raytracer of the reference shading model.",
                "Without a subcommand, opens the window on SCENE (or on the bundled default scene)."},
        footer = {"", "Exit codes: 0 success, 1 failure (I/O or internal), 2 bad usage or scene errors."})
public final class Main implements Callable<Integer> {

    public static final int OK = 0;
    public static final int FAILURE = 1;
    public static final int SCENE_ERROR = 2;

    private static final int USAGE_WIDTH = 120;

    @Parameters(index = "0", arity = "0..1", paramLabel = "SCENE", description = "Scene file to open in the window.")
    Path scene;

    /** Set when the window was opened: the program then lives until the window closes. */
    private boolean windowOpened;

    @Override
    public Integer call() {
        raytracer.ui.RaytracerWindow.open(scene);
        windowOpened = true;
        return OK;
    }

    public static void main(String[] args) {
        // The scene language's first use costs a fresh JVM a few hundred milliseconds of class
        // loading and table building: for the window, done on a second core while the window
        // is made, so that the first scene opens sooner. Not for a command: it would parse right
        // after, and in a process that is CPU-bound on two cores the duplicated work and its
        // compilations slowed the render more than they sped the parse (docs/performance.md).
        // -Draytracer.prepare=false turns it off, to measure what it saves.
        if (opensWindow(args) && !"false".equals(System.getProperty("raytracer.prepare"))) {
            Thread language = new Thread(SceneParser::prepare, "scene-language-setup");
            language.setDaemon(true);
            language.setPriority(Thread.NORM_PRIORITY - 1);
            language.start();
        }
        Main main = new Main();
        int code = run(main, args, new PrintWriter(System.out, true), new PrintWriter(System.err, true));
        if (code != OK || !main.windowOpened) {
            System.exit(code);
        }
    }

    /** Runs the program with the given streams and returns its exit code (for tests). */
    public static int run(String[] args, PrintWriter out, PrintWriter err) {
        return run(new Main(), args, out, err);
    }

    private static int run(Main main, String[] args, PrintWriter out, PrintWriter err) {
        CommandLine cl = new CommandLine(main);
        addSubcommands(cl, args);
        // The descriptions are written in lines of up to about 100 characters: print them as written.
        cl.setUsageHelpWidth(USAGE_WIDTH);
        cl.setOut(out);
        cl.setErr(err);
        cl.setExecutionExceptionHandler((e, commandLine, parseResult) -> {
            commandLine.getErr().println("error: " + e);
            return FAILURE;
        });
        return cl.execute(args);
    }

    /**
     * Adds the subcommands to {@code cl} that {@code args} can use: the one the first argument
     * names; none for the window (no argument, or one scene); else all of them (the program's
     * own help lists them, and a misspelt subcommand gets its suggestion). Picocli reads a
     * command's annotations, fields and types when it is added, which in a fresh JVM costs tens
     * of milliseconds a command: a render need not pay for the benchmark's and the study's, nor
     * the window for any.
     */
    private static void addSubcommands(CommandLine cl, String[] args) {
        String first = args.length > 0 ? args[0] : "";
        if (SUBCOMMANDS.contains(first)) {
            cl.addSubcommand(subcommand(first));
        } else if (!opensWindow(args)) {
            // An option, or more words than the window takes (a misspelt subcommand, for which
            // picocli suggests the right one): all of them.
            for (String name : SUBCOMMANDS) {
                cl.addSubcommand(subcommand(name));
            }
        }
    }

    /** The subcommands' names, in the order the program's help lists them. */
    private static final List<String> SUBCOMMANDS = List.of("render", "bench", "accuracy");

    private static Object subcommand(String name) {
        return switch (name) {
            case "render" -> new RenderCommand();
            case "bench" -> new BenchCommand();
            case "accuracy" -> new AccuracyCommand();
            default -> throw new IllegalArgumentException(name);
        };
    }

    /** Whether {@code args} open the window: no argument, or one that is not an option or a subcommand. */
    private static boolean opensWindow(String[] args) {
        return args.length == 0
                || args.length == 1 && !args[0].startsWith("-") && !SUBCOMMANDS.contains(args[0]);
    }

    static final class Version implements CommandLine.IVersionProvider {
        @Override
        public String[] getVersion() {
            String v = Main.class.getPackage().getImplementationVersion();
            return new String[] {"raytracer " + (v == null ? "(development build)" : v)};
        }
    }
}
