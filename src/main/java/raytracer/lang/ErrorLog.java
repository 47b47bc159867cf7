package raytracer.lang;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import org.antlr.v4.runtime.CharStream;
import org.antlr.v4.runtime.ParserRuleContext;
import org.antlr.v4.runtime.Token;

/**
 * The errors and warnings found in one scene and the files it includes, each positioned in its
 * file, given the text of its line and the chain of macro calls and includes that led there. One
 * per parse; not thread-safe.
 *
 * <p>Positions follow ANTLR's token positions: lines are counted by {@code '\n'} and a tab is one
 * column. Lines and columns are reported 1-based.
 *
 * <p>Code that runs many times (a loop body, a macro called from one place many times) reports an
 * error once per place: an error at a place (file, position and chain of call sites) where an
 * earlier run already reported one is dropped, so that a loop of ten million iterations that errs
 * in each gives the errors of its first erring iteration only. A run is an {@link #instance}, which
 * the builder renews at each iteration and call. Beyond {@link #KEPT} errors the build stops.
 */
final class ErrorLog {

    /** The most errors reported while building; the build stops at the next one. */
    static final int KEPT = 1000;

    /** The most errors dropped as repeats of one already reported; the build stops at the next one. */
    static final int REPEATS = 100_000;

    /** Thrown to stop the build when {@link #KEPT} errors have been reported. */
    static final class TooMany extends RuntimeException {
        TooMany() {
            super(null, null, false, false);
        }
    }

    /** One file's text, for the lines that errors quote. */
    static final class Text {
        final String name;
        private final String[] lines;

        Text(String name, String source) {
            this.name = name;
            this.lines = source.split("\n", -1);
            for (int i = 0; i < lines.length; i++) {
                if (lines[i].endsWith("\r")) {
                    lines[i] = lines[i].substring(0, lines[i].length() - 1);
                }
            }
        }

        /** The text of 1-based line {@code line}, or "" past the end of the file. */
        String line(int line) {
            return line >= 1 && line <= lines.length ? lines[line - 1] : "";
        }
    }

    /** An error or warning with the order it is reported in: its place in the scene file, then the order found. */
    private record Entry(SceneError error, int line, int column, long found) {
    }

    private static final Comparator<Entry> ORDER = Comparator.comparingInt(Entry::line).thenComparingInt(Entry::column)
            .thenComparingLong(Entry::found);

    private final Map<CharStream, Text> texts = new IdentityHashMap<>();
    private final Text top;
    private Text current;
    private Chain chain = Chain.EMPTY;
    private int instance;
    private boolean building;
    /** The place in the scene file of the statement being built (line, column), or 0 for none. */
    private int anchorLine, anchorColumn;
    private final List<Entry> errors = new ArrayList<>();
    private final List<Entry> warnings = new ArrayList<>();
    /** The places reported, with the instance that reported them. */
    private final Map<String, Integer> seen = new HashMap<>();
    private long found;
    private int repeats;

    /** The log of the scene file {@code file}, whose text is {@code source}. */
    ErrorLog(String file, String source) {
        this.top = new Text(file, source);
        this.current = top;
    }

    /** The scene file's name. */
    String file() {
        return top.name;
    }

    /** The scene file's text. */
    Text top() {
        return top;
    }

    /** Records that the tokens of {@code stream} are those of {@code text}. */
    void register(CharStream stream, Text text) {
        texts.put(stream, text);
    }

    /** The file that line-and-column errors (the lexer's) are in from now on; returns the previous one. */
    Text reading(Text text) {
        Text previous = current;
        current = text;
        return previous;
    }

    /** The chain of the code being built: that of the errors reported from now on. */
    Chain chain() {
        return chain;
    }

    /** Sets the chain of the errors reported from now on; returns the previous one. */
    Chain chain(Chain c) {
        Chain previous = chain;
        chain = c;
        return previous;
    }

    /** Starts a new run of code (a loop iteration, a macro call): see the class comment. */
    void newInstance() {
        instance++;
    }

    int instance() {
        return instance;
    }

    void instance(int i) {
        instance = i;
    }

    /** From now on errors stop the build beyond {@link #KEPT}. */
    void building(boolean b) {
        building = b;
    }

    /**
     * The statement of the scene file being built: errors found while building it that are not
     * in the scene file itself (in an included file, in a macro) are listed at its place.
     */
    void anchor(Token at) {
        anchorLine = at == null ? 0 : at.getLine();
        anchorColumn = at == null ? 0 : at.getCharPositionInLine() + 1;
    }

    /** The text of 1-based line {@code line} of the file being read, or "" past its end. */
    String line(int line) {
        return current.line(line);
    }

    /** Records an error at 1-based {@code line} and {@code column} of the file being read, underlining {@code length} characters. */
    void at(int line, int column, int length, String message) {
        add(current, line, column, length, message, chain, SceneError.Severity.ERROR);
    }

    /** Records an error under one token. */
    void at(Token token, String message) {
        at(token, token, message);
    }

    /** Records an error under the text from {@code start} to {@code stop} (cut at the end of the first line). */
    void at(Token start, Token stop, String message) {
        at(start, stop, chain, message, SceneError.Severity.ERROR);
    }

    /** Records an error under the whole text of a parse-tree node. */
    void at(ParserRuleContext context, String message) {
        at(context.getStart(), context.getStop(), message);
    }

    /** Records an error under a value, in the chain it was made in. */
    void at(Span span, String message) {
        at(span.start(), span.stop(), span.chain(), message, SceneError.Severity.ERROR);
    }

    /** Records a warning under the text from {@code start} to {@code stop}. */
    void warn(Token start, Token stop, String message) {
        at(start, stop, chain, message, SceneError.Severity.WARNING);
    }

    private void at(Token start, Token stop, Chain c, String message, SceneError.Severity severity) {
        int line = start.getLine();
        int column = start.getCharPositionInLine() + 1;
        int length = width(start);
        if (stop != null && stop != start && stop.getLine() == line && stop.getType() != Token.EOF
                && stop.getCharPositionInLine() >= start.getCharPositionInLine()) {
            length = stop.getCharPositionInLine() + width(stop) - start.getCharPositionInLine();
        }
        add(textOf(start), line, column, length, message, c, severity);
    }

    private void add(Text text, int line, int column, int length, String message, Chain c, SceneError.Severity severity) {
        add(text, line, column, length, message, c, severity, false);
    }

    private void add(Text text, int line, int column, int length, String message, Chain c, SceneError.Severity severity,
                     boolean note) {
        String source = text.line(line);
        // Keep the caret on the line: at most up to its end (one caret past it for an end of file).
        int max = Math.max(1, source.length() - column + 1);
        int len = Math.max(1, Math.min(length, max));
        String place = text.name + ":" + line + ":" + column + ":" + len + c.key() + (severity == SceneError.Severity.WARNING ? "w" : "");
        Integer first = note ? null : seen.putIfAbsent(place, instance);
        if (first != null && first != instance) {
            // an earlier run of this code already reported this place
            if (severity == SceneError.Severity.ERROR && building && ++repeats > REPEATS) {
                add(text, line, column, length, "this error repeats in every run of its code: the scene stopped being "
                        + "run after " + REPEATS + " repeats", c, SceneError.Severity.WARNING, true);
                throw new TooMany();
            }
            return;
        }
        if (severity == SceneError.Severity.ERROR && building && errors.size() >= KEPT) {
            throw new TooMany();
        }
        SceneError e = new SceneError(text.name, line, column, len, message, source, c.toList(), severity);
        boolean direct = text == top && c.isEmpty() || anchorLine == 0;
        Entry entry = new Entry(e, direct ? line : anchorLine, direct ? column : anchorColumn, found++);
        (severity == SceneError.Severity.ERROR ? errors : warnings).add(entry);
    }

    /** Replaces the most recent error (used to merge a run of adjacent bad characters into one error). */
    void replaceLast(SceneError error) {
        Entry last = errors.get(errors.size() - 1);
        errors.set(errors.size() - 1, new Entry(error, last.line(), last.column(), last.found()));
    }

    SceneError last() {
        return errors.isEmpty() ? null : errors.get(errors.size() - 1).error();
    }

    boolean isEmpty() {
        return errors.isEmpty();
    }

    int size() {
        return errors.size();
    }

    /**
     * All errors in file order: by line, then column; an error of an included file or of a macro
     * body at the place of the statement that included or called it; errors at one place in the
     * order found.
     */
    List<SceneError> sorted() {
        return sorted(errors);
    }

    /** All warnings, in the order of {@link #sorted()}. */
    List<SceneError> warnings() {
        return sorted(warnings);
    }

    private static List<SceneError> sorted(List<Entry> entries) {
        List<Entry> copy = new ArrayList<>(entries);
        copy.sort(ORDER);
        List<SceneError> out = new ArrayList<>(copy.size());
        for (Entry e : copy) {
            out.add(e.error());
        }
        return out;
    }

    /** The file of a token: the scene file unless the token was read from an included one. */
    private Text textOf(Token token) {
        Text t = token.getInputStream() == null ? null : texts.get(token.getInputStream());
        return t != null ? t : top;
    }

    /** The name of the file of a token. */
    String fileOf(Token token) {
        return textOf(token).name;
    }

    /** Width of a token on its first line, at least 1 (an end of file is one column wide). */
    private static int width(Token token) {
        if (token.getType() == Token.EOF || token.getText() == null) {
            return 1;
        }
        String text = token.getText();
        int newline = text.indexOf('\n');
        int w = newline < 0 ? text.length() : newline;
        return Math.max(1, w);
    }

    /** "3:14", for messages that refer to another place in the file. */
    static String where(Token token) {
        return token.getLine() + ":" + (token.getCharPositionInLine() + 1);
    }

    /**
     * "3:14" when {@code token} is in the file of {@code from}, "materials.scene:3:14" otherwise:
     * for messages that refer to another place.
     */
    String where(Token token, Token from) {
        String w = where(token);
        return textOf(token) == textOf(from) ? w : fileOf(token) + ":" + w;
    }
}
