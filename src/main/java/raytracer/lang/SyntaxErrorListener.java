package raytracer.lang;

import org.antlr.v4.runtime.BaseErrorListener;
import org.antlr.v4.runtime.RecognitionException;
import org.antlr.v4.runtime.Recognizer;
import org.antlr.v4.runtime.Token;

/**
 * Records the lexer's and the parser's errors in an {@link ErrorLog}, in place of ANTLR's console
 * listener. The parser's messages are already written by {@link SyntaxErrorStrategy}; the
 * lexer's only error is a character that starts no token, recorded here as "unexpected
 * character", a run of such characters as one error. One per parse; not thread-safe.
 */
final class SyntaxErrorListener extends BaseErrorListener {

    private final ErrorLog log;
    private SceneError lastBadCharacters;

    SyntaxErrorListener(ErrorLog log) {
        this.log = log;
    }

    @Override
    public void syntaxError(Recognizer<?, ?> recognizer, Object offendingSymbol, int line, int charPositionInLine,
                            String msg, RecognitionException e) {
        if (offendingSymbol instanceof Token token) {
            log.at(token, msg);
            return;
        }
        int column = charPositionInLine + 1;
        String text = log.line(line);
        SceneError last = log.last();
        if (last != null && last == lastBadCharacters && last.line() == line
                && last.column() + last.length() == column && column <= text.length()) {
            int length = last.length() + 1;
            lastBadCharacters = new SceneError(last.file(), line, last.column(), length,
                    "unexpected characters " + quote(text.substring(last.column() - 1, last.column() - 1 + length)),
                    last.sourceLine());
            log.replaceLast(lastBadCharacters);
            return;
        }
        String character = column <= text.length() ? text.substring(column - 1, column) : "?";
        log.at(line, column, 1, "unexpected character " + quote(character));
        lastBadCharacters = log.last();
    }

    private static String quote(String s) {
        StringBuilder sb = new StringBuilder("'");
        for (char c : s.toCharArray()) {
            if (Character.isISOControl(c) || Character.isWhitespace(c) && c != ' ') {
                sb.append(String.format("\\u%04x", (int) c));
            } else {
                sb.append(c);
            }
        }
        return sb.append('\'').toString();
    }
}
