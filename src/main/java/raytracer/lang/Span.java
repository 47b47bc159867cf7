package raytracer.lang;

import org.antlr.v4.runtime.ParserRuleContext;
import org.antlr.v4.runtime.Token;
import org.antlr.v4.runtime.misc.Interval;

/**
 * Where a value was written: the tokens of its whole expression, in the file they belong to, and
 * the chain of macro calls and includes it was evaluated in. Immutable.
 */
record Span(Token start, Token stop, Chain chain) {

    static Span of(ParserRuleContext context, Chain chain) {
        return new Span(context.getStart(), context.getStop() != null ? context.getStop() : context.getStart(), chain);
    }

    static Span of(Token token, Chain chain) {
        return new Span(token, token, chain);
    }

    /** The text from the start of the first token to the end of the last, as written. */
    String text() {
        if (stop == null || stop.getStopIndex() < start.getStartIndex() || start.getInputStream() == null) {
            return start.getText();
        }
        return start.getInputStream().getText(Interval.of(start.getStartIndex(), stop.getStopIndex()));
    }
}
