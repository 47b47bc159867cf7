package raytracer.lang;

import org.antlr.v4.runtime.BaseErrorListener;
import org.antlr.v4.runtime.RecognitionException;
import org.antlr.v4.runtime.Recognizer;
import org.antlr.v4.runtime.Token;
import raytracer.input.Printable;

/**
 * Records the lexer's and the parser's errors in an {@link ErrorLog}, in place of ANTLR's console
 * listener. The parser's messages are already written by {@link SyntaxErrorStrategy}; the
 * lexer's only error is a character that starts no token, recorded here as "unexpected
 * character", a run of such characters as one error. One per parse; not thread-safe.
 *
 * <p>Such characters come as tokens of their own ({@code UNEXPECTED}, which the parser never
 * sees: see {@link SceneParser}) through {@link #unexpected}. A run is recorded once, when it ends
 * (at the next error, or at {@link #flush()} once the lexer is done), so that a run of a million
 * characters costs time in proportion to its length.
 */
final class SyntaxErrorListener extends BaseErrorListener {

    /** The most characters of a run of unexpected characters that its message quotes. */
    static final int QUOTED = 32;

    private final ErrorLog log;
    /** The run of unexpected characters not recorded yet: its line, first column and length (0: none). */
    private int runLine, runColumn, runLength;

    SyntaxErrorListener(ErrorLog log) {
        this.log = log;
    }

    @Override
    public void syntaxError(Recognizer<?, ?> recognizer, Object offendingSymbol, int line, int charPositionInLine,
                            String msg, RecognitionException e) {
        if (offendingSymbol instanceof Token token) {
            flush();
            log.at(token, msg);
            return;
        }
        unexpected(line, charPositionInLine + 1);
    }

    /**
     * A character at 1-based {@code line} and code-point {@code column} that starts no token:
     * joins the pending run if it is next to it, else starts a new run.
     */
    void unexpected(int line, int column) {
        if (runLength > 0 && line == runLine && column == runColumn + runLength) {
            runLength++;
            return;
        }
        flush();
        runLine = line;
        runColumn = column;
        runLength = 1;
    }

    /** Records the pending run of unexpected characters, if any. */
    void flush() {
        if (runLength == 0) {
            return;
        }
        String chars = log.text(runLine, runColumn, Math.min(runLength, QUOTED + 1));
        String quoted = quote(chars.isEmpty() ? "?" : Printable.cut(chars, QUOTED));
        log.at(runLine, runColumn, runLength, runLength == 1 ? "unexpected character " + quoted
                : "unexpected characters " + quoted + (runLength > QUOTED ? " (" + runLength + " of them)" : ""));
        runLength = 0;
    }

    /** The characters in quotes, control characters and blanks other than a space escaped ({@code \x07}, {@code \u3000}). */
    private static String quote(String s) {
        StringBuilder sb = new StringBuilder("'");
        s.codePoints().forEach(c -> {
            if (Printable.isUnsafe(c) || Character.isWhitespace(c) && c != ' ') {
                Printable.appendEscape(sb, c);
            } else {
                sb.appendCodePoint(c);
            }
        });
        return sb.append('\'').toString();
    }
}
