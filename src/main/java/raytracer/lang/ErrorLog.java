package raytracer.lang;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.PriorityQueue;
import org.antlr.v4.runtime.ParserRuleContext;
import org.antlr.v4.runtime.Token;

/**
 * The errors found in one scene file, each positioned and given the text of its line. One per
 * parse; not thread-safe.
 *
 * <p>Positions follow ANTLR's token positions: lines are counted by {@code '\n'}, columns in code
 * points (a character outside the Basic Multilingual Plane, an emoji, is one column, as it is
 * one character to the lexer), and a tab is one column. Lines and columns are reported 1-based.
 *
 * <p>Memory stays in proportion to the file whatever its errors: every error is counted, but only
 * the first {@link #KEPT} in file order are kept; the lines are cut from the text only for the
 * errors that need them, and the errors of one line share its text.
 */
final class ErrorLog {

    /** The most errors kept (the first ones in file order); the others are only counted. */
    static final int KEPT = 1000;

    /** Errors in file order: by line, then column, then the order they were found in. */
    private static final Comparator<Entry> FILE_ORDER = Comparator.<Entry>comparingInt(e -> e.error.line())
            .thenComparingInt(e -> e.error.column()).thenComparingLong(e -> e.found);

    private record Entry(SceneError error, long found) {
    }

    /** A line of the file: its text without the line terminator, and its length in code points. */
    private record Line(String text, int codePoints) {
    }

    private final String file;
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
    /** The kept errors, the last in file order at the head, so that it is the one a better one replaces. */
    private final PriorityQueue<Entry> kept = new PriorityQueue<>(FILE_ORDER.reversed());
    private long count;

    ErrorLog(String file, String source) {
        this.file = file;
        this.source = source;
        lineStarts[lineCount++] = 0;
        for (int i = source.indexOf('\n'); i >= 0; i = source.indexOf('\n', i + 1)) {
            if (lineCount == lineStarts.length) {
                lineStarts = Arrays.copyOf(lineStarts, 2 * lineCount);
            }
            lineStarts[lineCount++] = i + 1;
        }
    }

    String file() {
        return file;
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

    /** Records an error at 1-based {@code line} and {@code column}, underlining {@code length} code points. */
    void at(int line, int column, int length, String message) {
        Line l = lineAt(line);
        // Keep the caret on the line: at most up to its end (one caret past it for an end of file).
        int max = Math.max(1, l.codePoints - column + 1);
        add(new SceneError(file, line, column, Math.max(1, Math.min(length, max)), message, l.text));
    }

    /** Records an error that is not about a place in the text (the file cannot be read at all): at 1:1, no source line. */
    void atFile(String message) {
        add(new SceneError(file, 1, 1, 1, message, null));
    }

    private void add(SceneError error) {
        Entry e = new Entry(error, count++);
        if (kept.size() < KEPT) {
            kept.add(e);
        } else if (FILE_ORDER.compare(e, kept.peek()) < 0) {
            kept.poll();
            kept.add(e);
        }
    }

    /** Records an error under one token. */
    void at(Token token, String message) {
        at(token, token, message);
    }

    /** Records an error under the text from {@code start} to {@code stop} (cut at the end of the first line). */
    void at(Token start, Token stop, String message) {
        int line = start.getLine();
        int column = start.getCharPositionInLine() + 1;
        int length = width(start);
        if (stop != null && stop != start && stop.getLine() == line && stop.getType() != Token.EOF
                && stop.getCharPositionInLine() >= start.getCharPositionInLine()) {
            length = stop.getCharPositionInLine() + width(stop) - start.getCharPositionInLine();
        }
        at(line, column, length, message);
    }

    /** Records an error under the whole text of a parse-tree node. */
    void at(ParserRuleContext context, String message) {
        at(context.getStart(), context.getStop(), message);
    }

    boolean isEmpty() {
        return count == 0;
    }

    /** How many errors were found, kept or not. */
    long count() {
        return count;
    }

    /** The kept errors (all of them, up to {@link #KEPT}) in file order: by line, then column; errors at one position keep the order found. */
    List<SceneError> sorted() {
        List<Entry> entries = new ArrayList<>(kept);
        entries.sort(FILE_ORDER);
        List<SceneError> errors = new ArrayList<>(entries.size());
        for (Entry e : entries) {
            errors.add(e.error);
        }
        return errors;
    }

    /** The errors as an exception: the kept ones and the count of all. */
    SceneException exception() {
        return new SceneException(sorted(), count);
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
}
