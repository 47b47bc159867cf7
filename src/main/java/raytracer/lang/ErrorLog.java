package raytracer.lang;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import org.antlr.v4.runtime.ParserRuleContext;
import org.antlr.v4.runtime.Token;

/**
 * The errors found in one scene file, each positioned and given the text of its line. One per
 * parse; not thread-safe.
 *
 * <p>Positions follow ANTLR's token positions: lines are counted by {@code '\n'} and a tab is one
 * column. Lines and columns are reported 1-based.
 */
final class ErrorLog {

    private final String file;
    private final String[] lines;
    private final List<SceneError> errors = new ArrayList<>();

    ErrorLog(String file, String source) {
        this.file = file;
        this.lines = source.split("\n", -1);
        for (int i = 0; i < lines.length; i++) {
            if (lines[i].endsWith("\r")) {
                lines[i] = lines[i].substring(0, lines[i].length() - 1);
            }
        }
    }

    String file() {
        return file;
    }

    /** The text of 1-based line {@code line}, or "" past the end of the file. */
    String line(int line) {
        return line >= 1 && line <= lines.length ? lines[line - 1] : "";
    }

    /** Records an error at 1-based {@code line} and {@code column}, underlining {@code length} characters. */
    void at(int line, int column, int length, String message) {
        String text = line(line);
        // Keep the caret on the line: at most up to its end (one caret past it for an end of file).
        int max = Math.max(1, text.length() - column + 1);
        errors.add(new SceneError(file, line, column, Math.max(1, Math.min(length, max)), message, text));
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

    /** Replaces the most recent error (used to merge a run of adjacent bad characters into one error). */
    void replaceLast(SceneError error) {
        errors.set(errors.size() - 1, error);
    }

    SceneError last() {
        return errors.isEmpty() ? null : errors.get(errors.size() - 1);
    }

    boolean isEmpty() {
        return errors.isEmpty();
    }

    int size() {
        return errors.size();
    }

    /** All errors in file order (by line, then column; errors at one position keep the order found). */
    List<SceneError> sorted() {
        List<SceneError> copy = new ArrayList<>(errors);
        copy.sort(Comparator.comparingInt(SceneError::line).thenComparingInt(SceneError::column));
        return copy;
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
}
