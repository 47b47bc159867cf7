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
import org.antlr.v4.runtime.atn.ATNState;
import org.antlr.v4.runtime.misc.IntervalSet;

/**
 * ANTLR's recovery (skip or insert one token, or resynchronise on what may follow) with messages
 * written for people: "expected '}' but found 'plane'", "expected a value after 'radius' but
 * found '}'", rather than token-set dumps. The messages go to the parser's error listeners.
 * A statement keyword is any word of the registry ({@link StatementKinds}), which the lexer types
 * by the form of its statement. One per parse; not thread-safe.
 */
final class SyntaxErrorStrategy extends DefaultErrorStrategy {

    /** The token types of statement keywords. */
    private static final int[] KEYWORDS = {
        SceneLanguageParser.VALUE_KEYWORD, SceneLanguageParser.NAMED_KEYWORD, SceneLanguageParser.BLOCK_KEYWORD,
        SceneLanguageParser.FIELD_KEYWORD,
    };

    /** The token types of the keywords of statements that may be nested in a block. */
    private static final int[] NESTED_KEYWORDS = {
        SceneLanguageParser.VALUE_KEYWORD, SceneLanguageParser.NAMED_KEYWORD, SceneLanguageParser.BLOCK_KEYWORD,
    };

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

    /**
     * A statement keyword in a block that cannot hold it (see {@code childAllowed} in the grammar)
     * is not part of the block: as at any token that a block does not expect, the block is taken to
     * end before it. Where a '}' follows the keyword, the keyword is a stray word and is dropped (the
     * '}' closes the block); in front of the block's first field too. Otherwise the block ends at
     * the keyword, which then starts the next statement.
     */
    @Override
    public void sync(Parser recognizer) throws RecognitionException {
        ATNState state = recognizer.getInterpreter().atn.states.get(recognizer.getState());
        int type = state.getStateType();
        boolean blockLoop = recognizer.getContext() instanceof SceneLanguageParser.BlockContext
                && (type == ATNState.STAR_LOOP_ENTRY || type == ATNState.STAR_LOOP_BACK);
        boolean valueLoop = recognizer.getContext() instanceof SceneLanguageParser.ValueFieldContext
                && type == ATNState.PLUS_LOOP_BACK;
        if (inErrorRecoveryMode(recognizer) || !(blockLoop || valueLoop)
                || !((SceneLanguageParser) recognizer).refusedKeywordAhead()) {
            super.sync(recognizer);
            return;
        }
        int next = recognizer.getInputStream().LA(2);
        if (type == ATNState.STAR_LOOP_ENTRY) {
            if (next == SceneLanguageLexer.IDENT || next == SceneLanguageParser.FIELD_KEYWORD
                    || next == SceneLanguageLexer.RBRACE) {
                reportUnwantedToken(recognizer);
                recognizer.consume();
                reportMatch(recognizer);
                return;
            }
            throw new InputMismatchException(recognizer);
        }
        reportUnwantedToken(recognizer);
        if (next == SceneLanguageLexer.RBRACE) {
            recognizer.consume();
        }
    }

    /**
     * A block that ends before a keyword it cannot hold leaves the keyword to the statement after
     * it, however many nested blocks end there: the keyword is not skipped (as the default recovery
     * does when a rule fails twice at one token, against endless loops; here each block ends once,
     * and the keyword then starts a statement of the top level).
     */
    @Override
    public void recover(Parser recognizer, RecognitionException e) {
        if (recognizer.getContext() instanceof SceneLanguageParser.BlockContext
                && ((SceneLanguageParser) recognizer).refusedKeywordAhead()) {
            return;
        }
        super.recover(recognizer, e);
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
        if (closing && isKeyword(found.getType()) && found.getType() != SceneLanguageParser.FIELD_KEYWORD) {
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
            if (c instanceof SceneLanguageParser.BlockContext block && block.getStart() != null
                    && block.getStart().getType() == SceneLanguageLexer.LBRACE) {
                return block.getStart();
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
        for (int type : KEYWORDS) {
            statements &= expected.contains(type);
        }
        if (statements && expected.contains(Token.EOF)) {
            parts.add("a statement");
            for (int type : KEYWORDS) {
                rest.remove(type);
            }
            rest.remove(SceneLanguageLexer.IDENT);
        } else {
            // In a block, the keywords of nested statements are left unsaid: "a field name or '}'".
            for (int type : NESTED_KEYWORDS) {
                rest.remove(type);
            }
        }
        boolean values = true;
        for (int type : VALUE_STARTS) {
            values &= expected.contains(type);
        }
        if (values) {
            Token previous = parser.getInputStream().LT(-1);
            boolean afterKey = previous != null && !rest.contains(SceneLanguageLexer.IDENT)
                    && (previous.getType() == SceneLanguageLexer.IDENT || isKeyword(previous.getType()));
            parts.add(afterKey ? "a value after '" + previous.getText() + "'" : "a value");
            for (int type : VALUE_STARTS) {
                rest.remove(type);
            }
        }
        if (rest.contains(SceneLanguageLexer.IDENT)) {
            boolean field = rest.contains(SceneLanguageParser.FIELD_KEYWORD) || rest.contains(SceneLanguageLexer.RBRACE);
            parts.add(field ? "a field name" : "a name");
            rest.remove(SceneLanguageLexer.IDENT);
            if (field) {
                rest.remove(SceneLanguageParser.FIELD_KEYWORD);
                rest.remove(SceneLanguageParser.FLAG);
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
        return Suggestions.list(parts, "or");
    }

    private static boolean isKeyword(int tokenType) {
        for (int type : KEYWORDS) {
            if (type == tokenType) {
                return true;
            }
        }
        return false;
    }
}
