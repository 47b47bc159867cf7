package raytracer.lang;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import org.antlr.v4.runtime.DefaultErrorStrategy;
import org.antlr.v4.runtime.InputMismatchException;
import org.antlr.v4.runtime.NoViableAltException;
import org.antlr.v4.runtime.Parser;
import org.antlr.v4.runtime.RecognitionException;
import org.antlr.v4.runtime.RuleContext;
import org.antlr.v4.runtime.Token;
import org.antlr.v4.runtime.misc.IntervalSet;

/**
 * ANTLR's recovery (skip or insert one token, or resynchronise on what may follow) with messages
 * written for people: "expected '}' but found 'plane'", "expected a value after 'radius' but
 * found '}'", rather than token-set dumps. The messages go to the parser's error listeners.
 * One per parse; not thread-safe.
 */
final class SyntaxErrorStrategy extends DefaultErrorStrategy {

    private static final int[] VALUE_STARTS = {
        SceneLanguageLexer.NUMBER, SceneLanguageLexer.LANGLE, SceneLanguageLexer.RGB,
        SceneLanguageLexer.HEX_COLOR, SceneLanguageLexer.STRING, SceneLanguageLexer.LBRACE,
    };

    /** Words that people write for numbers the language does not have. */
    private static final Set<String> NON_NUMBERS = Set.of("nan", "inf", "infinity");

    private boolean ignoreEndOfFile;
    private RuleContext lastErrorContext;
    private Token lastNonNumber;

    /**
     * Drop errors found at the end of the file: set after an unterminated comment or string,
     * which has already been reported and which swallowed what would have closed the file's blocks.
     */
    void ignoreEndOfFile() {
        this.ignoreEndOfFile = true;
    }

    @Override
    protected void reportNoViableAlternative(Parser parser, NoViableAltException e) {
        report(parser, e.getOffendingToken(), e.getExpectedTokens(), e);
    }

    @Override
    protected void reportInputMismatch(Parser parser, InputMismatchException e) {
        report(parser, e.getOffendingToken(), e.getExpectedTokens(), e);
    }

    @Override
    protected void reportUnwantedToken(Parser parser) {
        if (inErrorRecoveryMode(parser)) {
            return;
        }
        beginErrorCondition(parser);
        report(parser, parser.getCurrentToken(), getExpectedTokens(parser), null);
    }

    @Override
    protected void reportMissingToken(Parser parser) {
        if (inErrorRecoveryMode(parser)) {
            return;
        }
        beginErrorCondition(parser);
        report(parser, parser.getCurrentToken(), getExpectedTokens(parser), null);
    }

    private void report(Parser parser, Token found, IntervalSet expected, RecognitionException e) {
        if (ignoreEndOfFile && found.getType() == Token.EOF) {
            return;
        }
        RuleContext context = parser.getContext();
        if (context == lastErrorContext && context instanceof SceneLanguageParser.ValueContext) {
            return; // one error per vector or rgb(): "<0 0 0>" misses two commas but is one mistake
        }
        lastErrorContext = context;
        Token previous = parser.getInputStream().LT(-1);
        if (previous != null && previous == lastNonNumber) {
            return; // recovery took the word for a field name missing its value: already reported
        }
        if (found.getType() == SceneLanguageLexer.IDENT && expected.contains(SceneLanguageLexer.NUMBER)
                && NON_NUMBERS.contains(found.getText().toLowerCase(Locale.ROOT))) {
            lastNonNumber = found;
            parser.notifyErrorListeners(found, "'" + found.getText() + "' is not a number: the language has no NaN "
                    + "or infinity, write a finite number", e);
            return;
        }
        boolean closing = expected.contains(SceneLanguageLexer.RBRACE);
        if (found.getType() == Token.EOF && closing) {
            Token brace = openBrace(context);
            if (brace != null) {
                parser.notifyErrorListeners(brace, "this '{' is never closed: expected '}' before the end of the file", e);
                return;
            }
        }
        String message;
        if (closing && Keywords.isStatement(found.getType()) && found.getType() != SceneLanguageLexer.MATERIAL) {
            // Most likely the block before this statement is not closed.
            message = "expected '}' but found " + describe(found);
        } else {
            message = "expected " + describe(expected, parser) + " but found " + describe(found) + hint(context);
        }
        parser.notifyErrorListeners(found, message, e);
    }

    /** The '{' of the innermost block being parsed, or null. */
    private static Token openBrace(RuleContext context) {
        for (RuleContext c = context; c != null; c = c.parent) {
            if (c instanceof SceneLanguageParser.BodyContext body && body.getStart() != null
                    && body.getStart().getType() == SceneLanguageLexer.LBRACE) {
                return body.getStart();
            }
        }
        return null;
    }

    private static String hint(RuleContext context) {
        if (context instanceof SceneLanguageParser.VectorValueContext) {
            return " (a vector is written <x, y, z>)";
        }
        if (context instanceof SceneLanguageParser.RgbValueContext) {
            return " (a colour is written rgb(r, g, b))";
        }
        return "";
    }

    private static String describe(Token token) {
        return token.getType() == Token.EOF ? "end of file" : "'" + token.getText() + "'";
    }

    /** The expected tokens in words: "a field name or '}'", "a value after 'radius'", "a statement". */
    private static String describe(IntervalSet expected, Parser parser) {
        IntervalSet rest = new IntervalSet(expected);
        List<String> parts = new ArrayList<>();
        boolean statements = true;
        for (int type : Keywords.STATEMENT_TYPES) {
            statements &= expected.contains(type);
        }
        if (statements) {
            parts.add("a statement");
            for (int type : Keywords.STATEMENT_TYPES) {
                rest.remove(type);
            }
            rest.remove(SceneLanguageLexer.IDENT);
        }
        boolean values = true;
        for (int type : VALUE_STARTS) {
            values &= expected.contains(type);
        }
        if (values) {
            Token previous = parser.getInputStream().LT(-1);
            boolean afterKey = previous != null && !rest.contains(SceneLanguageLexer.IDENT)
                    && (previous.getType() == SceneLanguageLexer.IDENT || Keywords.isStatement(previous.getType()));
            parts.add(afterKey ? "a value after '" + previous.getText() + "'" : "a value");
            for (int type : VALUE_STARTS) {
                rest.remove(type);
            }
        }
        if (rest.contains(SceneLanguageLexer.IDENT)) {
            boolean field = rest.contains(SceneLanguageLexer.MATERIAL) || rest.contains(SceneLanguageLexer.RBRACE);
            parts.add(field ? "a field name" : "a name");
            rest.remove(SceneLanguageLexer.IDENT);
            if (field) {
                rest.remove(SceneLanguageLexer.MATERIAL);
            }
        }
        for (int type : rest.toList()) {
            if (type == Token.EOF) {
                parts.add("end of file");
            } else if (type == SceneLanguageLexer.NUMBER) {
                parts.add("a number");
            } else {
                String literal = parser.getVocabulary().getLiteralName(type);
                parts.add(literal != null ? literal : parser.getVocabulary().getDisplayName(type));
            }
        }
        return Keywords.list(parts, "or");
    }
}
