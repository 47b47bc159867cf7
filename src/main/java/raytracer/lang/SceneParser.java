package raytracer.lang;

import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.List;
import org.antlr.v4.runtime.CharStream;
import org.antlr.v4.runtime.CharStreams;
import org.antlr.v4.runtime.CommonToken;
import org.antlr.v4.runtime.CommonTokenFactory;
import org.antlr.v4.runtime.CommonTokenStream;
import org.antlr.v4.runtime.Token;
import org.antlr.v4.runtime.NoViableAltException;
import org.antlr.v4.runtime.ParserRuleContext;
import org.antlr.v4.runtime.TokenStream;
import org.antlr.v4.runtime.atn.ATN;
import org.antlr.v4.runtime.atn.ATNConfigSet;
import org.antlr.v4.runtime.atn.ATNState;
import org.antlr.v4.runtime.atn.DecisionState;
import org.antlr.v4.runtime.atn.PrecedencePredicateTransition;
import org.antlr.v4.runtime.atn.StarLoopEntryState;
import org.antlr.v4.runtime.atn.Transition;
import org.antlr.v4.runtime.atn.ParserATNSimulator;
import org.antlr.v4.runtime.atn.PredictionMode;
import raytracer.input.InputException;
import raytracer.input.InputFiles;
import raytracer.scene.Frame;
import raytracer.scene.Scene;

/**
 * Reads scene files: lexes and parses the text with the ANTLR grammar {@code SceneLanguage.g4},
 * then runs it and builds the scene with {@link SceneBuilder}. Every syntax and semantic error of
 * the file and of the files it includes is collected; if there is any, no scene is returned and a
 * {@link SceneException} carries them all, in file order. Stateless; safe to call from any thread.
 *
 * <p>A scene is built for one {@link Frame} of an animation, the value of the language's
 * {@code frame} and {@code clock}; {@link Frame#STILL} (frame 1 of 1, clock 0) unless given.
 *
 * <p>Every file is read through {@link InputFiles} (through the scene's {@link SceneFiles}): the
 * scene file and each file it includes must be a regular file of at most
 * {@link #MAX_FILE_BYTES} bytes, and so must each mesh it names (with the mesh reader's own
 * limits). Blocks may be nested at most {@link #MAX_NESTING} deep. Running the scene is bounded
 * too: see {@link SceneBuilder.Limits}. A thread that is interrupted while it runs a scene stops
 * soon after, with one error that says so.
 */
public final class SceneParser {

    /** The most bytes a scene file may have: 16 MiB (a scene of 200,000 spheres is about 12 MiB). */
    public static final long MAX_FILE_BYTES = 16L << 20;

    /** The most blocks one inside another ({@code sphere { material { ... } }} is two). */
    public static final int MAX_NESTING = 100;

    /**
     * The most expressions one inside another: {@code ((1))} is three, and so is {@code <1, -2, 3>}
     * (the vector, the sign and the number). Beyond, the file is not parsed further: the parser's
     * recursion would follow the nesting down the stack.
     */
    public static final int MAX_EXPRESSION_NESTING = 100;

    static final InputFiles.Limit LIMIT = new InputFiles.Limit(MAX_FILE_BYTES, "a scene file");

    /**
     * A scene and every file read to build it.
     *
     * @param scene    the scene
     * @param files    the scene file first, then each other file it read (included files, meshes),
     *                 as the paths they were read by
     * @param warnings the warnings found while building it, in file order; each
     *                 {@link SceneError#isWarning()}
     */
    public record Parsed(Scene scene, List<Path> files, List<SceneError> warnings) {
        public Parsed {
            files = List.copyOf(files);
            warnings = List.copyOf(warnings);
        }
    }

    /**
     * A scene and the warnings found while building it (names that shadow others, empty loops).
     *
     * @param scene    the scene
     * @param warnings the warnings, in file order; each {@link SceneError#isWarning()}
     */
    public record Result(Scene scene, List<SceneError> warnings) {
        public Result {
            warnings = List.copyOf(warnings);
        }
    }

    /** Reads and parses an included file. */
    interface Loader {
        /**
         * @param name    the file's name among the scene's files ({@link SceneFiles}), relative to
         *                the scene file's folder
         * @param display the name its errors give
         */
        SourceFile load(String name, String display) throws InputException;
    }

    private SceneParser() {
    }

    /**
     * Reads and builds the scene in {@code file}. Relative paths inside it (includes, meshes) are
     * resolved against the file's folder.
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
        return compile(file, frame).scene();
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
     * {@link #parse(Path)}, with the list of the files read (the scene file, each file it
     * includes and each mesh, for a caller that must not overwrite any of them) and the warnings.
     */
    public static Parsed parseFile(Path file) throws SceneException {
        InputFiles inputs = new InputFiles();
        String source = read(file, inputs);
        Result r = compile(source, file.toString(), SceneFiles.folder(folderOf(file), inputs), Frame.STILL);
        return new Parsed(r.scene(), inputs.files(), r.warnings());
    }

    /**
     * Reads and builds frame {@code frame} of the scene in {@code file}, with the warnings.
     *
     * @throws SceneException with every error found (and the warnings); an unreadable file is one
     *                        error at 1:1
     */
    public static Result compile(Path file, Frame frame) throws SceneException {
        InputFiles inputs = new InputFiles();
        String source = read(file, inputs);
        return compile(source, file.toString(), SceneFiles.folder(folderOf(file), inputs), frame);
    }

    /**
     * A short scene in the statements most scenes use, for {@link #prepare}: the lexer's and the
     * parser's tables, the registry of statements, the builder's code and ANTLR's prediction
     * states it reaches are those a first real scene needs.
     */
    static final String PREPARE_SCENE = """
            image { width 64 height 48 }
            camera { position <0, 1, 5> look_at <0, 0, 0> fov 45 }
            render { depth 3 }
            ambient rgb(0.1, 0.1, 0.1)
            background 0.2
            light directional { direction <-1, 2, 1> intensity rgb(1, 0.9, 0.8) }
            light point { position <2, 4, 3> intensity 0.5 }
            material m { color rgb(0.9, 0.2, 0.1) kd 0.7 ks 0.3 n 40 }
            let k = 2 * 3 + -1 ^ 2
            plane { point <0, -1, 0> normal <0, 1, 0> material m }
            for i in 0 .. 3 {
                if i < 2 and not (i == 1) {
                    sphere { center <i * 1.5 - k, sin(30 * i), -2> radius 0.5 + 0.1 * i material m }
                } else {
                    box { min <-1, -1, -1> max <1, 1, 1> material m }
                }
            }
            triangle { vertices <0, 0, 0> <1, 0, 0> <0, 1, 0> material m }
            """;

    /**
     * Reads a short built-in scene and discards it: in a fresh JVM the first scene read loads and
     * initialises the language's classes (ANTLR's tables among them) and fills ANTLR's shared
     * prediction cache, a few hundred milliseconds that a program can spend on another thread
     * while it does something else (reads its command line, opens its window). Safe to call from
     * any thread, at the same time as real parses; does nothing observable.
     */
    public static void prepare() {
        try {
            parse(PREPARE_SCENE, "prepare.scene", SceneFiles.folder(null, new InputFiles()), Frame.STILL);
        } catch (SceneException | RuntimeException e) {
            // Only a head start: a real scene reports its own errors.
        }
    }

    /**
     * Builds the scene written in {@code source}.
     *
     * @param fileName the name errors are reported under; an include of the file of that name in
     *                 {@code baseDir} is a cycle
     * @param baseDir  folder against which relative paths are resolved
     * @throws SceneException with every error found, in file order
     */
    public static Scene parse(String source, String fileName, Path baseDir) throws SceneException {
        return compile(source, fileName, baseDir, Frame.STILL).scene();
    }

    /** {@link #parse(String, String, Path)} for frame {@code frame} of an animation. */
    public static Scene parse(String source, String fileName, Path baseDir, Frame frame) throws SceneException {
        return compile(source, fileName, baseDir, frame).scene();
    }

    /**
     * Builds frame {@code frame} of the scene written in {@code source}.
     *
     * @param fileName the name errors are reported under
     * @param files    where the files the scene names are read from
     * @throws SceneException with every error found, in file order
     */
    public static Scene parse(String source, String fileName, SceneFiles files, Frame frame) throws SceneException {
        return compile(source, fileName, files, frame).scene();
    }

    /**
     * Builds frame {@code frame} of the scene written in {@code source}, with the warnings.
     *
     * @param fileName the name errors are reported under; an include of the file of that name in
     *                 {@code baseDir} is a cycle
     * @param baseDir  folder against which relative paths are resolved
     * @throws SceneException with every error found, in file order, and the warnings
     */
    public static Result compile(String source, String fileName, Path baseDir, Frame frame) throws SceneException {
        return compile(source, fileName, SceneFiles.folder(baseDir, new InputFiles()), frame);
    }

    /**
     * Builds frame {@code frame} of the scene written in {@code source}, with the warnings.
     *
     * @param fileName the name errors are reported under; an include of the file of that name
     *                 among {@code files} is a cycle
     * @param files    where the files the scene names (includes, meshes) are read from
     * @throws SceneException with every error found, in file order, and the warnings
     */
    public static Result compile(String source, String fileName, SceneFiles files, Frame frame) throws SceneException {
        return compile(source, fileName, files, frame, SceneBuilder.Limits.standard());
    }

    /** {@link #compile(String, String, SceneFiles, Frame)} within other limits of running the scene. */
    static Result compile(String source, String fileName, SceneFiles files, Frame frame, SceneBuilder.Limits limits)
            throws SceneException {
        if (source.startsWith("\uFEFF")) {
            source = source.substring(1); // a byte-order mark is not part of the text
        }
        ErrorLog log = new ErrorLog(fileName, source);
        Scene scene;
        try {
            SourceFile top = parse(source, fileName, topName(fileName), files, log, log.top());
            Loader loader = (name, display) -> {
                String text = decode(files.read(name, LIMIT));
                return parse(text, display, name, files, log, new ErrorLog.Text(display, text));
            };
            scene = new SceneBuilder(log, frame, loader, limits).build(top);
        } catch (SceneBuilder.Interrupted e) {
            log.atFile("the scene stopped being read: its thread was interrupted");
            scene = null;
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
        return new Result(scene, log.warnings());
    }

    /** The name of the scene file among its own files: its file name (an include of it is a cycle). */
    private static String topName(String fileName) {
        try {
            Path name = Path.of(fileName).getFileName();
            return name == null ? fileName : name.toString();
        } catch (InvalidPathException e) {
            return fileName;
        }
    }

    /**
     * The text of an included file's data, which must be UTF-8, without its byte-order mark.
     *
     * @throws InputException if it is not UTF-8
     */
    private static String decode(byte[] bytes) throws InputException {
        String text;
        try {
            text = StandardCharsets.UTF_8.newDecoder().onMalformedInput(CodingErrorAction.REPORT)
                    .onUnmappableCharacter(CodingErrorAction.REPORT).decode(ByteBuffer.wrap(bytes)).toString();
        } catch (CharacterCodingException e) {
            throw new InputException(InputException.Kind.MALFORMED, "not a text file in UTF-8");
        }
        return text.startsWith("\uFEFF") ? text.substring(1) : text;
    }

    /**
     * Lexes and parses one file; its syntax errors go to {@code log}, with the log's current chain.
     *
     * @param name  its name among the scene's files
     * @param files the scene's files
     */
    private static SourceFile parse(String source, String fileName, String name, SceneFiles files, ErrorLog log,
                                    ErrorLog.Text text) {
        ErrorLog.Text previous = log.reading(text);
        try {
            SyntaxErrorListener listener = new SyntaxErrorListener(log);
            CharStream chars = CharStreams.fromString(source, fileName);
            log.register(chars, text);
            SceneLanguageLexer lexer = new Lexer(chars, listener);
            lexer.setTokenFactory(new CommonTokenFactory(true)); // each token's text made once: loops read it often
            lexer.removeErrorListeners();
            lexer.addErrorListener(listener);
            CommonTokenStream tokens = new CommonTokenStream(lexer);
            tokens.fill();
            listener.flush();
            if (reportTooDeep(tokens.getTokens(), log)) {
                return new SourceFile(fileName, name, files, null);
            }
            SyntaxErrorStrategy strategy = new SyntaxErrorStrategy();
            if (reportUnterminated(tokens.getTokens(), log)) {
                strategy.ignoreEndOfFile();
            }
            Parser parser = new Parser(tokens);
            parser.setInterpreter(new Prediction(parser));
            parser.getInterpreter().setPredictionMode(PredictionMode.SLL);
            parser.removeErrorListeners();
            parser.addErrorListener(listener);
            parser.setErrorHandler(strategy);
            SceneLanguageParser.SceneContext tree;
            try {
                tree = parser.scene();
            } catch (Parser.TooDeep e) {
                log.at(e.at, "the expression is nested too deeply to be read: expressions may be nested at most "
                        + MAX_EXPRESSION_NESTING + " deep (parentheses, vectors, signs, ^ and calls inside one another)");
                return new SourceFile(fileName, name, files, null);
            }
            return new SourceFile(fileName, name, files, tree);
        } finally {
            log.reading(previous);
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
     * The lexer, with '=' only where it belongs, after {@code let NAME}: anywhere else it is a
     * character the language does not use, reported as such and dropped (so that
     * {@code width = 640} is one error and the field is still read). Its {@code UNEXPECTED} tokens
     * (characters that start no token) go to the listener, joined in runs, instead of to the
     * parser.
     */
    private static final class Lexer extends SceneLanguageLexer {
        private final SyntaxErrorListener listener;
        private int previous = Token.INVALID_TYPE, beforePrevious = Token.INVALID_TYPE;

        Lexer(CharStream input, SyntaxErrorListener listener) {
            super(input);
            this.listener = listener;
        }

        @Override
        public Token nextToken() {
            while (true) {
                Token t = super.nextToken();
                if (t.getType() == UNEXPECTED) {
                    listener.unexpected(t.getLine(), t.getCharPositionInLine() + 1);
                    continue;
                }
                if (t.getChannel() != Token.DEFAULT_CHANNEL) {
                    return t;
                }
                if (t.getType() == NUMBER && t.getText().endsWith(".") && _input.LA(1) == '.') {
                    // "0..9": the number is 0, and its point begins the '..' that follows.
                    _input.seek(_input.index() - 1);
                    getInterpreter().setCharPositionInLine(getInterpreter().getCharPositionInLine() - 1);
                    CommonToken number = (CommonToken) t;
                    number.setStopIndex(number.getStopIndex() - 1);
                    number.setText(number.getText().substring(0, number.getText().length() - 1));
                }
                if (t.getType() == ASSIGN && !(previous == IDENT && beforePrevious == LET)) {
                    listener.unexpected(t.getLine(), t.getCharPositionInLine() + 1);
                    continue;
                }
                beforePrevious = previous;
                previous = t.getType();
                return t;
            }
        }
    }

    /**
     * The grammar's parser, which stops at an expression nested more than
     * {@link #MAX_EXPRESSION_NESTING} deep (blocks are bounded before the parse:
     * {@link #reportTooDeep}).
     */
    private static final class Parser extends SceneLanguageParser {

        /** Thrown to stop the parse at an expression nested too deeply. */
        static final class TooDeep extends RuntimeException {
            final Token at;

            TooDeep(Token at) {
                super(null, null, false, false);
                this.at = at;
            }
        }

        private int expressions;

        Parser(TokenStream input) {
            super(input);
        }

        @Override
        public void enterRecursionRule(ParserRuleContext localctx, int state, int ruleIndex, int precedence) {
            if (++expressions > MAX_EXPRESSION_NESTING) {
                throw new TooDeep(getCurrentToken());
            }
            super.enterRecursionRule(localctx, state, ruleIndex, precedence);
        }

        @Override
        public void unrollRecursionContexts(ParserRuleContext parent) {
            expressions--;
            super.unrollRecursionContexts(parent);
        }
    }

    /**
     * The parser's prediction of the alternative to take, made in time independent of what comes
     * after the decision:
     *
     * <ul>
     *   <li>Whether an expression goes on with an operator (the loop of the left-recursive
     *       {@code expr} rule) is precedence climbing itself: it does when the next token is an
     *       operator that binds at least as tightly as the expression being read. ANTLR's own
     *       prediction reaches the same decision, but only after following both ways through the
     *       rest of the expression (a sign after a value could also begin the next value of a
     *       field), which made a chain {@code 1 + 1 + ... + 1} of n operators cost n^2.</li>
     *   <li>Whether a misspelt statement ({@code unknownStatement}) goes on with a block or one more
     *       word is the grammar's predicate {@code unknownGoesOn()} on the next token: a word can
     *       both go on the statement and begin the next one, and ANTLR's prediction would follow
     *       both ways to where they meet again before asking it.</li>
     *   <li>Other decisions are predicted with the local context only (ANTLR's SLL mode): they are
     *       made on the next token or two and the predicates of the registry (the parser's
     *       members), and a prediction with the full context of the stack would cost time in
     *       proportion to the nesting of blocks.</li>
     *   <li>A token that no alternative takes is reported with an exception that has no stack
     *       trace: the parser's stack is as deep as the blocks are nested.</li>
     * </ul>
     */
    private static final class Prediction extends ParserATNSimulator {

        /** The decision of the operator loop of {@code expr}, and the precedence of each operator token in it. */
        private static final int OPERATOR_LOOP;
        /** The decision of the loop of {@code unknownStatement}, and the tokens its {@code unknownWord} takes. */
        private static final int UNKNOWN_LOOP;
        private static final Transition UNKNOWN_WORD;
        private static final java.util.Map<Integer, Integer> OPERATOR_PRECEDENCE = new java.util.HashMap<>();

        static {
            ATN atn = SceneLanguageParser._ATN;
            int loop = -1;
            for (int d = 0; d < atn.getNumberOfDecisions(); d++) {
                DecisionState state = atn.getDecisionState(d);
                if (state instanceof StarLoopEntryState entry && entry.isPrecedenceDecision
                        && state.ruleIndex == SceneLanguageParser.RULE_expr) {
                    loop = d;
                    // the loop's body: one alternative per operator, each a precedence predicate then the operator
                    ATNState body = entry.transition(0).target;
                    for (int i = 0; i < body.getNumberOfTransitions(); i++) {
                        operators(body.transition(i).target, -1, OPERATOR_PRECEDENCE, 0);
                    }
                }
            }
            if (loop < 0 || OPERATOR_PRECEDENCE.isEmpty()) {
                throw new IllegalStateException("the grammar's expr rule has no operator loop");
            }
            OPERATOR_LOOP = loop;
            int unknown = -1;
            for (int d = 0; d < atn.getNumberOfDecisions(); d++) {
                DecisionState state = atn.getDecisionState(d);
                if (state instanceof StarLoopEntryState && state.ruleIndex == SceneLanguageParser.RULE_unknownStatement) {
                    unknown = d;
                }
            }
            Transition word = null;
            for (ATNState s = atn.ruleToStartState[SceneLanguageParser.RULE_unknownWord]; word == null; ) {
                Transition t = s.transition(0);
                if (t.isEpsilon()) {
                    s = t.target;
                } else {
                    word = t;
                }
            }
            if (unknown < 0) {
                throw new IllegalStateException("the grammar's unknownStatement rule has no loop");
            }
            UNKNOWN_LOOP = unknown;
            UNKNOWN_WORD = word;
        }

        /** Records the operator tokens that follow a precedence predicate from {@code s}, with its precedence. */
        private static void operators(ATNState s, int precedence, java.util.Map<Integer, Integer> out, int depth) {
            if (depth > 8) {
                return;
            }
            for (int i = 0; i < s.getNumberOfTransitions(); i++) {
                Transition t = s.transition(i);
                if (t instanceof PrecedencePredicateTransition p) {
                    operators(t.target, p.precedence, out, depth + 1);
                } else if (t.isEpsilon()) {
                    operators(t.target, precedence, out, depth + 1);
                } else if (precedence >= 0 && t.label() != null) {
                    for (int type : t.label().toList()) {
                        out.put(type, precedence);
                    }
                }
            }
        }

        Prediction(SceneLanguageParser parser) {
            super(parser, parser.getATN(), SceneLanguageParser._decisionToDFA, SceneLanguageParser._sharedContextCache);
        }

        @Override
        public int adaptivePredict(TokenStream input, int decision, ParserRuleContext outerContext) {
            if (decision == OPERATOR_LOOP) {
                Integer precedence = OPERATOR_PRECEDENCE.get(input.LA(1));
                return precedence != null && parser.precpred(outerContext, precedence) ? 1 : 2;
            }
            if (decision == UNKNOWN_LOOP) {
                int t = input.LA(1);
                boolean word = t != Token.EOF && UNKNOWN_WORD.matches(t, Token.MIN_USER_TOKEN_TYPE, atn.maxTokenType);
                return t == SceneLanguageLexer.LBRACE || word && ((SceneLanguageParser) parser).unknownGoesOn() ? 1 : 2;
            }
            return super.adaptivePredict(input, decision, outerContext);
        }

        @Override
        protected NoViableAltException noViableAlt(TokenStream input, ParserRuleContext outerContext,
                                                   ATNConfigSet configs, int startIndex) {
            return new NoViableAltException(parser, input, input.get(startIndex), input.LT(1), configs, outerContext) {
                @Override
                public synchronized Throwable fillInStackTrace() {
                    return this;
                }
            };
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
