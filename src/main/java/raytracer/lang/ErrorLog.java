package raytracer.lang;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.HashMap;
import java.util.IdentityHashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.PriorityQueue;
import org.antlr.v4.runtime.CharStream;
import org.antlr.v4.runtime.ParserRuleContext;
import org.antlr.v4.runtime.Token;

/**
 * The errors and warnings found in one scene and the files it includes, each positioned in its
 * file, given the text of its line and the chain of macro calls and includes that led there. One
 * per parse; not thread-safe.
 *
 * <p>Positions follow ANTLR's token positions: lines are counted by {@code '\n'}, columns in code
 * points (a character outside the Basic Multilingual Plane, an emoji, is one column, as it is
 * one character to the lexer), and a tab is one column. Lines and columns are reported 1-based.
 *
 * <p>Memory stays in proportion to the files whatever their errors: every error is counted, but
 * only the first {@link #KEPT} in file order are kept (and as many warnings); the lines are cut
 * from the text only for the errors that need them, and the errors of one line share its text.
 *
 * <p>Code that runs many times (a loop body, a macro called from one place many times) reports an
 * error once per place: an error at a place (file, position and chain of call sites) where an
 * earlier run already reported one is dropped, so that a loop of ten million iterations that errs
 * in each gives the errors of its first erring iteration only. A run is an {@link #instance}, which
 * the builder renews at each iteration and call. Beyond {@link #KEPT} errors found while running
 * the scene, or {@link #REPEATS} repeats, the run stops ({@link TooMany}).
 */
final class ErrorLog {

    /** The most errors kept (the first ones in file order); the others are only counted. Also the most warnings kept. */
    static final int KEPT = 1000;

    /** The most errors dropped as repeats of one already reported; the build stops at the next one. */
    static final int REPEATS = 100_000;

    /** The most places remembered for dropping repeats (errors and warnings found while running the scene). */
    private static final int SEEN = 100_000;

    /** Thrown to stop the build when {@link #KEPT} errors have been found while running it, or {@link #REPEATS} repeats. */
    static final class TooMany extends RuntimeException {
        TooMany() {
            super(null, null, false, false);
        }
    }

    /** One file's text, for the lines that errors quote: cut from it only when asked for. */
    static final class Text {
        final String name;
        private final String source;
        /** Offset in {@code source} of the start of each line; {@code lineCount} of them are used. */
        private int[] lineStarts = new int[64];
        private int lineCount;
        /** The lines of the latest errors, so that the errors of one line share its text. */
        private final Map<Integer, Line> recentLines = new LinkedHashMap<>(64, 0.75f, true) {
            @Override
            protected boolean removeEldestEntry(Map.Entry<Integer, Line> eldest) {
                return size() > 64;
            }
        };

        Text(String name, String source) {
            this.name = name;
            this.source = source;
            lineStarts[lineCount++] = 0;
            for (int i = source.indexOf('\n'); i >= 0; i = source.indexOf('\n', i + 1)) {
                if (lineCount == lineStarts.length) {
                    lineStarts = Arrays.copyOf(lineStarts, 2 * lineCount);
                }
                lineStarts[lineCount++] = i + 1;
            }
        }

        /** The text of 1-based line {@code line}, or "" past the end of the file. */
        String line(int line) {
            return lineAt(line).text;
        }

        private Line lineAt(int line) {
            if (line < 1 || line > lineCount) {
                return new Line("", 0);
            }
            return recentLines.computeIfAbsent(line, k -> {
                int start = lineStarts[k - 1];
                int end = k < lineCount ? lineStarts[k] - 1 : source.length();
                if (end > start && source.charAt(end - 1) == '\r') {
                    end--;
                }
                String text = source.substring(start, end);
                return new Line(text, text.codePointCount(0, text.length()));
            });
        }

        /**
         * The {@code length} code points of line {@code line} from 1-based code-point column
         * {@code column} (fewer at the end of the line, "" past it).
         */
        String text(int line, int column, int length) {
            Line l = lineAt(line);
            if (column < 1 || column > l.codePoints) {
                return "";
            }
            String t = l.text;
            if (t.length() == l.codePoints) { // no surrogate pairs: code points are chars
                return t.substring(column - 1, Math.min(t.length(), column - 1 + length));
            }
            int from = t.offsetByCodePoints(0, column - 1);
            int to = t.offsetByCodePoints(from, Math.min(length, l.codePoints - column + 1));
            return t.substring(from, to);
        }
    }

    /** A line of a file: its text without the line terminator, and its length in code points. */
    private record Line(String text, int codePoints) {
    }

    /** Where an error or warning is: its file, position and length, the chain that led there, and which of the two. */
    private record Place(Text text, int line, int column, int length, String chain, boolean error) {
    }

    /** An error or warning with the place it is listed at (in the scene file), and the order it was found in. */
    private record Entry(SceneError error, int line, int column, long found) {
    }

    /**
     * The order errors are listed in: by the place in the scene file (their own, or that of the
     * statement that included or called the code they are in), then the order found.
     */
    private static final Comparator<Entry> FILE_ORDER = Comparator.comparingInt(Entry::line)
            .thenComparingInt(Entry::column).thenComparingLong(Entry::found);

    private final Map<CharStream, Text> texts = new IdentityHashMap<>();
    private final Text top;
    private Text current;
    private Chain chain = Chain.EMPTY;
    private int instance;
    private boolean building;
    /** The place in the scene file of the statement being built (line, column), or 0 for none. */
    private int anchorLine, anchorColumn;
    /** The kept errors and warnings, the last in file order at the head, so that it is the one a better one replaces. */
    private final PriorityQueue<Entry> errors = new PriorityQueue<>(FILE_ORDER.reversed());
    private final PriorityQueue<Entry> warnings = new PriorityQueue<>(FILE_ORDER.reversed());
    /** The places reported while building, with the instance that reported them. */
    private final Map<Place, Integer> seen = new HashMap<>();
    private long found;
    private long count;
    private long warningCount;
    private long buildErrors;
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

    /**
     * The {@code length} code points of line {@code line} of the file being read from 1-based
     * code-point column {@code column} (fewer at the end of the line, "" past it).
     */
    String text(int line, int column, int length) {
        return current.text(line, column, length);
    }

    /** Records an error at 1-based {@code line} and code-point {@code column} of the file being read, underlining {@code length} code points. */
    void at(int line, int column, int length, String message) {
        add(current, line, column, length, message, chain, SceneError.Severity.ERROR, false);
    }

    /** Records an error that is not about a place in the text (the file cannot be read at all): at 1:1, no source line. */
    void atFile(String message) {
        SceneError e = new SceneError(top.name, 1, 1, 1, message, null);
        keep(errors, new Entry(e, 1, 1, found++), KEPT);
        count++;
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
        add(textOf(start), line, column, length, message, c, severity, false);
    }

    private void add(Text text, int line, int column, int length, String message, Chain c, SceneError.Severity severity,
                     boolean note) {
        boolean error = severity == SceneError.Severity.ERROR;
        if (building && !note) {
            // Code run many times reports each place once (see the class comment).
            Place place = new Place(text, line, column, length, c.key(), error);
            Integer first = seen.get(place);
            if (first != null && first != instance) {
                if (error && ++repeats > REPEATS) {
                    add(text, line, column, length, "this error repeats in every run of its code: the scene stopped "
                            + "being run after " + REPEATS + " repeats", c, SceneError.Severity.WARNING, true);
                    throw new TooMany();
                }
                return;
            }
            if (error && buildErrors >= KEPT) {
                throw new TooMany();
            }
            if (first == null && seen.size() < SEEN) {
                seen.put(place, instance);
            }
            if (error) {
                buildErrors++;
            }
        }
        Line l = text.lineAt(line);
        // A place past the line's end is its end (the end of a file whose last line ends in a bare
        // '\r', which the line's text leaves out); the caret stays on the line, at most up to its
        // end (one caret past it for an end of file).
        column = Math.max(1, Math.min(column, l.codePoints + 1));
        int max = Math.max(1, l.codePoints - column + 1);
        int len = Math.max(1, Math.min(length, max));
        SceneError e = new SceneError(text.name, line, column, len, message, l.text, c.toList(), severity);
        boolean direct = text == top && c.isEmpty() || anchorLine == 0;
        Entry entry = new Entry(e, direct ? line : anchorLine, direct ? column : anchorColumn, found++);
        if (error) {
            count++;
            keep(errors, entry, KEPT);
        } else {
            warningCount++;
            keep(warnings, entry, KEPT);
        }
    }

    /** Adds {@code e} to {@code kept} if it is among the first {@code max} in file order. */
    private static void keep(PriorityQueue<Entry> kept, Entry e, int max) {
        if (kept.size() < max) {
            kept.add(e);
        } else if (FILE_ORDER.compare(e, kept.peek()) < 0) {
            kept.poll();
            kept.add(e);
        }
    }

    boolean isEmpty() {
        return count == 0;
    }

    /** How many errors were found, kept or not. */
    long count() {
        return count;
    }

    /**
     * The kept errors (all of them, up to {@link #KEPT}) in file order: by line, then column; an
     * error of an included file or of a macro body at the place of the statement that included or
     * called it; errors at one place in the order found.
     */
    List<SceneError> sorted() {
        return sorted(errors);
    }

    /** The kept warnings, in the order of {@link #sorted()}. */
    List<SceneError> warnings() {
        return sorted(warnings);
    }

    /** How many warnings were found, kept or not. */
    long warningCount() {
        return warningCount;
    }

    private static List<SceneError> sorted(PriorityQueue<Entry> entries) {
        List<Entry> copy = new ArrayList<>(entries);
        copy.sort(FILE_ORDER);
        List<SceneError> out = new ArrayList<>(copy.size());
        for (Entry e : copy) {
            out.add(e.error());
        }
        return out;
    }

    /** The errors as an exception: the kept ones and the count of all, and the warnings. */
    SceneException exception() {
        return new SceneException(sorted(), count, warnings());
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

    /** Width of a token on its first line in code points, at least 1 (an end of file is one column wide). */
    private static int width(Token token) {
        if (token.getType() == Token.EOF || token.getText() == null) {
            return 1;
        }
        String text = token.getText();
        int newline = text.indexOf('\n');
        int w = newline < 0 ? text.length() : newline;
        return Math.max(1, text.codePointCount(0, w));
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
