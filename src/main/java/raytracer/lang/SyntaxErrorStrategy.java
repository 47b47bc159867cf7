package raytracer.lang;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import org.antlr.v4.runtime.DefaultErrorStrategy;
import org.antlr.v4.runtime.FailedPredicateException;
import org.antlr.v4.runtime.InputMismatchException;
import org.antlr.v4.runtime.NoViableAltException;
import org.antlr.v4.runtime.Parser;
import org.antlr.v4.runtime.RecognitionException;
import org.antlr.v4.runtime.RuleContext;
import org.antlr.v4.runtime.Token;
import org.antlr.v4.runtime.atn.ATN;
import org.antlr.v4.runtime.atn.ATNState;
import org.antlr.v4.runtime.atn.RuleTransition;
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

    /** The token types that start a value: a literal, a name, a function call, a sign, a parenthesis, or a block. */
    private static final int[] VALUE_STARTS = {
        SceneLanguageLexer.NUMBER, SceneLanguageLexer.LANGLE, SceneLanguageLexer.RGB,
        SceneLanguageLexer.HEX_COLOR, SceneLanguageLexer.STRING, SceneLanguageLexer.LBRACE,
    };

    /** The tokens that may start a value besides {@link #VALUE_STARTS}, left unsaid in "a value". */
    private static final int[] EXPRESSION_STARTS = {
        SceneLanguageLexer.MINUS, SceneLanguageLexer.PLUS, SceneLanguageLexer.LPAREN,
    };

    /**
     * Operators that may go on an expression. Where one is expected, something else is too (a comma,
     * the end of the block...), and that is what the messages name: "expected ','".
     */
    private static final int[] OPERATORS = {
        SceneLanguageLexer.PLUS, SceneLanguageLexer.MINUS, SceneLanguageLexer.STAR, SceneLanguageLexer.SLASH,
        SceneLanguageLexer.CARET, SceneLanguageLexer.DOT,
    };

    /** Signs and operators of one character that are dropped, with a message, where no rule takes them. */
    private static final int[] STRAY_SIGNS = {
        SceneLanguageLexer.PLUS, SceneLanguageLexer.MINUS, SceneLanguageLexer.STAR, SceneLanguageLexer.SLASH,
        SceneLanguageLexer.CARET, SceneLanguageLexer.DOT,
    };

    /** The keywords of names, includes, loops, conditions and macros. */
    private static final int[] CONTROL_KEYWORDS = {
        SceneLanguageLexer.LET, SceneLanguageLexer.INCLUDE, SceneLanguageLexer.FOR, SceneLanguageLexer.IF,
        SceneLanguageLexer.MACRO,
    };

    /** Words that people write for numbers the language does not have. */
    private static final Set<String> NON_NUMBERS = Set.of("nan", "inf", "infinity");

    private static final IntervalSet EMPTY = readOnly(new IntervalSet());

    private static IntervalSet readOnly(IntervalSet s) {
        s.setReadonly(true);
        return s;
    }

    /** The recovery sets computed so far, by context (see {@link #getErrorRecoverySet}). */
    private final java.util.Map<RuleContext, IntervalSet> recoverySets = new java.util.IdentityHashMap<>();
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
        boolean loop = type == ATNState.STAR_LOOP_ENTRY || type == ATNState.STAR_LOOP_BACK;
        boolean blockLoop = recognizer.getContext() instanceof SceneLanguageParser.BlockContext && loop;
        boolean valueLoop = recognizer.getContext() instanceof SceneLanguageParser.FieldContext
                && (loop || type == ATNState.PLUS_LOOP_BACK);
        if (inErrorRecoveryMode(recognizer) || !(blockLoop || valueLoop)
                || !((SceneLanguageParser) recognizer).refusedKeywordAhead()) {
            super.sync(recognizer);
            return;
        }
        int next = recognizer.getInputStream().LA(2);
        if (blockLoop && type == ATNState.STAR_LOOP_ENTRY) {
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

    /**
     * ANTLR's recovery set (the tokens that may follow each rule being parsed, up the stack),
     * kept for each context: the set of a context is its own follow and its parent's set, so that
     * the errors of a deeply nested block do not each walk the whole stack again.
     */
    @Override
    protected IntervalSet getErrorRecoverySet(Parser recognizer) {
        ATN atn = recognizer.getInterpreter().atn;
        java.util.ArrayDeque<RuleContext> missing = new java.util.ArrayDeque<>();
        RuleContext c = recognizer.getContext();
        while (c != null && c.invokingState >= 0 && !recoverySets.containsKey(c)) {
            missing.push(c);
            c = c.parent;
        }
        IntervalSet set = c != null && c.invokingState >= 0 ? recoverySets.get(c) : EMPTY;
        while (!missing.isEmpty()) {
            RuleContext m = missing.pop();
            RuleTransition rt = (RuleTransition) atn.states.get(m.invokingState).transition(0);
            IntervalSet s = new IntervalSet(set);
            s.addAll(atn.nextTokens(rt.followState));
            s.remove(Token.EPSILON);
            s.setReadonly(true);
            recoverySets.put(m, s);
            set = s;
        }
        return set;
    }

    @Override
    protected void reportNoViableAlternative(Parser parser, NoViableAltException e) {
        if (afterFlag(parser)) {
            reportValueAfterFlag(parser, e.getOffendingToken(), e);
            return;
        }
        report(parser, e.getOffendingToken(), e.getExpectedTokens(), e);
    }

    /** Whether the parser has just read the name of a field that is a flag of its statement. */
    private static boolean afterFlag(Parser parser) {
        return parser.getContext() instanceof SceneLanguageParser.FieldContext f
                && parser.getInputStream().LT(-1) == f.key && ((SceneLanguageParser) parser).flagKey();
    }

    /** A value after a flag, which takes none: the block goes on with a field or ends there. */
    private void reportValueAfterFlag(Parser parser, Token found, RecognitionException e) {
        if (!(ignoreEndOfFile && found.getType() == Token.EOF)) {
            parser.notifyErrorListeners(found, "expected a field name or '}' but found " + describe(found), e);
        }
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
        Token t = parser.getCurrentToken();
        if (contains(STRAY_SIGNS, t.getType())) {
            // A sign, an operator or a parenthesis where none can be, dropped: as the characters the
            // language does not use.
            parser.notifyErrorListeners(t, "unexpected character '" + t.getText() + "'", null);
            return;
        }
        report(parser, t, getExpectedTokens(parser), null);
    }

    @Override
    protected void reportFailedPredicate(Parser parser, FailedPredicateException e) {
        if ("!flagKey()".equals(e.getPredicate())) {
            reportValueAfterFlag(parser, e.getOffendingToken(), e);
            return;
        }
        // A value or a field where the rules of the block (a flag, the next field) do not allow one.
        report(parser, e.getOffendingToken(), e.getExpectedTokens(), e);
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
        RuleContext expression = expression(context);
        if (expression == lastErrorContext && expression instanceof SceneLanguageParser.ExprContext) {
            return; // one error per vector or rgb(): "<0 0 0>" misses two commas but is one mistake
        }
        lastErrorContext = expression;
        Token previous = parser.getInputStream().LT(-1);
        if (previous != null && previous == lastNonNumber) {
            return; // recovery took the word for a field name missing its value: already reported
        }
        if (found.getType() == SceneLanguageLexer.IDENT && expected.contains(SceneLanguageLexer.NUMBER)
                && !expected.contains(SceneLanguageLexer.IDENT)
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
        if (closing && (isKeyword(found.getType()) && found.getType() != SceneLanguageParser.FIELD_KEYWORD
                || isControlKeyword(found.getType()))) {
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

    /**
     * The expression a context is part of: itself, or for an operand not yet begun (an
     * {@code ExprContext} before its alternative is chosen) the expression it is an operand of.
     */
    private static RuleContext expression(RuleContext context) {
        RuleContext c = context;
        while (c != null && c.getClass() == SceneLanguageParser.ExprContext.class && c.parent != null) {
            c = c.parent;
        }
        return c;
    }

    private static String hint(RuleContext rule) {
        RuleContext context = expression(rule);
        if (context instanceof SceneLanguageParser.VectorExprContext) {
            return " (a vector is written <x, y, z>)";
        }
        if (context instanceof SceneLanguageParser.RgbExprContext) {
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
        // An operator could always go on the expression before: the other tokens say what is missing.
        boolean others = false;
        for (int type : expected.toList()) {
            others |= !contains(OPERATORS, type);
        }
        if (others) {
            for (int type : OPERATORS) {
                rest.remove(type);
            }
        }
        for (int type : CONTROL_KEYWORDS) {
            rest.remove(type); // left unsaid, as the keywords of nested statements: "a statement", "a field name"
        }
        if (expression(parser.getContext()) instanceof SceneLanguageParser.VectorExprContext
                && rest.contains(SceneLanguageLexer.COMMA)) {
            // After <x, y the '>' of a pair <u, v> could come too; a vector, the common case, wants its ','.
            rest.remove(SceneLanguageLexer.RANGLE);
        }
        boolean statements = true;
        for (int type : KEYWORDS) {
            statements &= expected.contains(type);
        }
        if (statements && expected.contains(Token.EOF) && expected.contains(SceneLanguageLexer.RANGLE)) {
            return "a statement or end of file"; // after a misspelt statement, which takes any word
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
        boolean expression = expected.contains(SceneLanguageLexer.NUMBER) && expected.contains(SceneLanguageLexer.LANGLE)
                && expected.contains(SceneLanguageLexer.LPAREN) && expected.contains(SceneLanguageLexer.IDENT);
        if (!values && expression) {
            // An operand: inside a vector or an rgb(), a number (as the language always said), else a value.
            RuleContext c = expression(parser.getContext());
            boolean component = c instanceof SceneLanguageParser.VectorExprContext
                    || c instanceof SceneLanguageParser.RgbExprContext;
            parts.add(component ? "a number" : "a value");
            for (int type : new int[] {SceneLanguageLexer.NUMBER, SceneLanguageLexer.LANGLE, SceneLanguageLexer.RGB,
                SceneLanguageLexer.HEX_COLOR, SceneLanguageLexer.STRING, SceneLanguageLexer.IDENT}) {
                rest.remove(type);
            }
            for (int type : EXPRESSION_STARTS) {
                rest.remove(type);
            }
        }
        if (values && parser.getContext() instanceof SceneLanguageParser.FieldContext
                && parser.getInputStream().LT(-1) == ((SceneLanguageParser.FieldContext) parser.getContext()).key) {
            // Right after a field's name: its value is missing (the field is no flag).
            return "a value after '" + parser.getInputStream().LT(-1).getText() + "'";
        }
        if (values) {
            for (int type : EXPRESSION_STARTS) {
                rest.remove(type);
            }
            // Outside a block's list of fields, a word is a value (a name): not a field name.
            boolean inBlock = parser.getContext() instanceof SceneLanguageParser.BlockContext;
            if (!inBlock) {
                rest.remove(SceneLanguageLexer.IDENT);
            }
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
            }
        }
        if (rest.contains(SceneLanguageParser.FIELD_KEYWORD)) {
            if (!parts.contains("a field name")) {
                parts.add("a field name");
            }
            rest.remove(SceneLanguageParser.FIELD_KEYWORD);
        }
        for (int type : rest.toList()) {
            if (type == Token.EOF) {
                parts.add("end of file");
            } else if (type == SceneLanguageLexer.NUMBER) {
                parts.add("a number");
            } else if (type == SceneLanguageLexer.STRING) {
                parts.add("a string");
            } else if (type == SceneLanguageLexer.HEX_COLOR) {
                parts.add("a colour");
            } else {
                String literal = parser.getVocabulary().getLiteralName(type);
                parts.add(literal != null ? literal : parser.getVocabulary().getDisplayName(type));
            }
        }
        return Suggestions.list(parts, "or");
    }

    private static boolean contains(int[] types, int type) {
        for (int t : types) {
            if (t == type) {
                return true;
            }
        }
        return false;
    }

    private static boolean isControlKeyword(int type) {
        return contains(CONTROL_KEYWORDS, type) || type == SceneLanguageLexer.ELSE;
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
