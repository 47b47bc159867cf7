package raytracer.lang;

import java.nio.file.Path;
import java.util.List;
import org.antlr.v4.runtime.BailErrorStrategy;
import org.antlr.v4.runtime.CharStream;
import org.antlr.v4.runtime.CharStreams;
import org.antlr.v4.runtime.CommonTokenStream;
import org.antlr.v4.runtime.Token;
import org.antlr.v4.runtime.atn.PredictionMode;
import org.antlr.v4.runtime.misc.ParseCancellationException;
import raytracer.input.InputException;
import raytracer.input.InputFiles;
import raytracer.scene.Frame;
import raytracer.scene.Scene;

/**
 * Reads scene files: lexes and parses the text with the ANTLR grammar {@code SceneLanguage.g4},
 * then builds the scene with {@link SceneBuilder}. Every syntax and semantic error of the file is
 * collected; if there is any, no scene is returned and a {@link SceneException} carries them all,
 * in file order. Stateless; safe to call from any thread.
 *
 * <p>Every file is read through {@link InputFiles}: the scene file must be a regular file of at
 * most {@link #MAX_FILE_BYTES} bytes, and so must each mesh it names (with the mesh reader's own
 * limits). Blocks may be nested at most {@link #MAX_NESTING} deep.
 */
public final class SceneParser {

    /** The most bytes a scene file may have: 16 MiB (a scene of 200,000 spheres is about 12 MiB). */
    public static final long MAX_FILE_BYTES = 16L << 20;

    /** The most blocks one inside another ({@code sphere { material { ... } }} is two). */
    public static final int MAX_NESTING = 100;

    private static final InputFiles.Limit LIMIT = new InputFiles.Limit(MAX_FILE_BYTES, "a scene file");

    /**
     * A scene and every file read to build it.
     *
     * @param scene the scene
     * @param files the scene file first, then each other file it read (meshes), as the paths they
     *              were read by
     */
    public record Parsed(Scene scene, List<Path> files) {
        public Parsed {
            files = List.copyOf(files);
        }
    }

    private SceneParser() {
    }

    /**
     * Reads and builds the scene in {@code file}. Relative paths inside it (meshes) are resolved
     * against the file's folder.
     *
     * @throws SceneException with every error found; an unreadable file is one error at 1:1
     */
    public static Scene parse(Path file) throws SceneException {
        return parseFile(file).scene();
    }

    /**
     * Reads and builds frame {@code frame} of the scene in {@code file}; relative paths inside it
     * are resolved against the file's folder.
     *
     * @throws SceneException with every error found; an unreadable file is one error at 1:1
     */
    public static Scene parse(Path file, Frame frame) throws SceneException {
        InputFiles inputs = new InputFiles();
        String source = read(file, inputs);
        return parse(source, file.toString(), SceneFiles.folder(folderOf(file), inputs), frame);
    }

    /** The folder against which the relative paths of the scene in {@code file} are resolved. */
    public static Path folderOf(Path file) {
        Path absolute = file.toAbsolutePath();
        return absolute.getParent() != null ? absolute.getParent() : absolute;
    }

    /**
     * The text of the scene file {@code file}, read through {@code inputs} as {@link #parseFile}
     * reads it.
     *
     * @throws SceneException if it cannot be read: one error at 1:1 that says why
     */
    public static String read(Path file, InputFiles inputs) throws SceneException {
        try {
            return inputs.readText(file, LIMIT);
        } catch (InputException e) {
            throw unreadable(file.toString(), e.getMessage());
        } catch (OutOfMemoryError e) {
            throw unreadable(file.toString(), "not enough memory to read it: give Java more, e.g. java -Xmx8g -jar ...");
        }
    }

    /**
     * The text of the scene file {@code file}, read as {@link #parseFile} reads it (a regular file
     * of UTF-8 text, at most {@link #MAX_FILE_BYTES}): for an editor that shows it.
     *
     * @throws InputException with the reason it cannot be read
     */
    public static String readText(Path file) throws InputException {
        try {
            return new InputFiles().readText(file, LIMIT);
        } catch (OutOfMemoryError e) {
            throw new InputException(InputException.Kind.FAILED, "not enough memory to read it");
        }
    }

    /**
     * {@link #parse(Path)}, with the list of the files read: the scene file and each mesh, for a
     * caller that must not overwrite any of them.
     */
    public static Parsed parseFile(Path file) throws SceneException {
        String name = file.toString();
        InputFiles inputs = new InputFiles();
        String source;
        try {
            source = inputs.readText(file, LIMIT);
        } catch (InputException e) {
            throw unreadable(name, e.getMessage());
        } catch (OutOfMemoryError e) {
            throw unreadable(name, "not enough memory to read it: give Java more, e.g. java -Xmx8g -jar ...");
        }
        Path absolute = file.toAbsolutePath();
        Path baseDir = absolute.getParent() != null ? absolute.getParent() : absolute;
        Scene scene = parse(source, name, baseDir, inputs);
        return new Parsed(scene, inputs.files());
    }

    /**
     * Builds the scene written in {@code source}.
     *
     * @param fileName the name errors are reported under
     * @param baseDir  folder against which relative paths are resolved
     * @throws SceneException with every error found, in file order
     */
    public static Scene parse(String source, String fileName, Path baseDir) throws SceneException {
        return parse(source, fileName, baseDir, new InputFiles());
    }

    private static Scene parse(String source, String fileName, Path baseDir, InputFiles inputs) throws SceneException {
        return parse(source, fileName, SceneFiles.folder(baseDir, inputs), Frame.STILL);
    }

    /**
     * Builds frame {@code frame} of the scene written in {@code source}.
     *
     * @param fileName the name errors are reported under
     * @param files    where the files the scene names are read from
     * @throws SceneException with every error found, in file order
     */
    public static Scene parse(String source, String fileName, SceneFiles files, Frame frame) throws SceneException {
        if (source.startsWith("\uFEFF")) {
            source = source.substring(1); // a byte-order mark is not part of the text
        }
        ErrorLog log = new ErrorLog(fileName, source);
        Scene scene;
        try {
            scene = build(source, fileName, files, frame, log);
        } catch (StackOverflowError e) {
            // MAX_NESTING keeps the parse far from the stack's end; a thread with a tiny stack may still reach it.
            log.at(1, 1, 1, "the scene is nested too deeply to be read");
            scene = null;
        } catch (OutOfMemoryError e) {
            scene = null;
            log.atFile("not enough memory to read the scene: give Java more, e.g. java -Xmx8g -jar ...");
        } catch (RuntimeException e) {
            // A defect of this program, not of the file: still reported as an error, never a trace.
            log.at(1, 1, 1, "internal error while reading the scene: " + e);
            scene = null;
        }
        if (!log.isEmpty() || scene == null) {
            if (log.isEmpty()) {
                log.at(1, 1, 1, "internal error while reading the scene: no scene was built");
            }
            throw log.exception();
        }
        return scene;
    }

    private static Scene build(String source, String fileName, SceneFiles files, Frame frame, ErrorLog log) {
        SyntaxErrorListener listener = new SyntaxErrorListener(log);
        SceneLanguageLexer lexer = new Lexer(CharStreams.fromString(source, fileName), listener);
        lexer.removeErrorListeners();
        lexer.addErrorListener(listener);
        CommonTokenStream tokens = new CommonTokenStream(lexer);
        tokens.fill();
        listener.flush();
        if (reportTooDeep(tokens.getTokens(), log)) {
            return null;
        }
        SyntaxErrorStrategy strategy = new SyntaxErrorStrategy();
        if (reportUnterminated(tokens.getTokens(), log)) {
            strategy.ignoreEndOfFile();
        }
        SceneLanguageParser parser = new SceneLanguageParser(tokens);
        parser.removeErrorListeners();
        SceneLanguageParser.SceneContext tree = log.isEmpty() ? parseFast(parser) : null;
        if (tree == null) {
            // The file has an error (or needs full-context prediction): parsed again from its first
            // token the way every file used to be, so that the messages are the same.
            tokens.seek(0);
            parser.reset();
            parser.getInterpreter().setPredictionMode(PredictionMode.LL);
            parser.addErrorListener(listener);
            parser.setErrorHandler(strategy);
            tree = parser.scene();
        }
        return new SceneBuilder(log, files, frame).build(tree);
    }

    /**
     * The first stage of ANTLR's two-stage parse: SLL prediction (no full-context lookahead), no
     * error recovery. A file without syntax errors gets the parse tree LL would give (ANTLR
     * guarantees it for SLL); null at the first error, which the caller then parses again with LL
     * prediction and the messages' recovery.
     */
    private static SceneLanguageParser.SceneContext parseFast(SceneLanguageParser parser) {
        parser.getInterpreter().setPredictionMode(PredictionMode.SLL);
        parser.setErrorHandler(new BailErrorStrategy());
        try {
            return parser.scene();
        } catch (ParseCancellationException e) {
            return null;
        }
    }

    /**
     * Reports the first '{' nested more than {@link #MAX_NESTING} deep; true if there is one (the
     * text is then not parsed: the parser's recursion would follow the nesting down the stack).
     */
    private static boolean reportTooDeep(List<Token> tokens, ErrorLog log) {
        int depth = 0;
        for (Token t : tokens) {
            if (t.getType() == SceneLanguageLexer.LBRACE && ++depth > MAX_NESTING) {
                log.at(t, "the scene is nested too deeply to be read: blocks may be nested at most " + MAX_NESTING
                        + " deep, and this '{' opens one more");
                return true;
            } else if (t.getType() == SceneLanguageLexer.RBRACE && depth > 0) {
                depth--;
            }
        }
        return false;
    }

    /**
     * The lexer without its {@code UNEXPECTED} tokens (characters that start no token), which go
     * to the listener, joined in runs, instead of to the parser.
     */
    private static final class Lexer extends SceneLanguageLexer {
        private final SyntaxErrorListener listener;

        Lexer(CharStream input, SyntaxErrorListener listener) {
            super(input);
            this.listener = listener;
        }

        @Override
        public Token nextToken() {
            while (true) {
                Token t = super.nextToken();
                if (t.getType() != UNEXPECTED) {
                    return t;
                }
                listener.unexpected(t.getLine(), t.getCharPositionInLine() + 1);
            }
        }
    }

    /** Reports unterminated block comments and strings; true if the end of the file was swallowed. */
    private static boolean reportUnterminated(List<Token> tokens, ErrorLog log) {
        boolean swallowed = false;
        for (Token t : tokens) {
            String text = t.getText();
            if (t.getType() == SceneLanguageLexer.BLOCK_COMMENT && (text.length() < 4 || !text.endsWith("*/"))) {
                log.at(t.getLine(), t.getCharPositionInLine() + 1, 2, "unterminated comment: this /* has no closing */");
                swallowed = true;
            } else if (t.getType() == SceneLanguageLexer.STRING && (text.length() < 2 || !text.endsWith("\""))) {
                log.at(t, "unterminated string: no closing \" on this line");
                swallowed = true;
            }
        }
        return swallowed;
    }

    private static SceneException unreadable(String file, String why) {
        ErrorLog log = new ErrorLog(file, "");
        log.atFile("cannot read the scene file: " + why);
        return log.exception();
    }
}
