package raytracer.lang;

import java.util.List;
import org.antlr.v4.runtime.CharStreams;
import org.antlr.v4.runtime.CommonTokenStream;
import raytracer.scene.Frame;

/** Evaluates one expression of the language, as a value is, outside any scene: for tests of expressions. */
final class Evaluate {

    /** The value of an expression, or its errors ("COLUMN: message", on its one line). */
    record Result(Value value, List<String> errors) {
        double number() {
            if (!(value instanceof Value.NumberValue n)) {
                throw new AssertionError("not a number: " + value + " " + errors);
            }
            return n.value();
        }

        raytracer.math.Vec3 vector() {
            if (!(value instanceof Value.VectorValue v)) {
                throw new AssertionError("not a vector: " + value + " " + errors);
            }
            return v.value();
        }
    }

    private Evaluate() {
    }

    static Result of(String expression) {
        return of(expression, Frame.STILL);
    }

    static Result of(String expression, Frame frame) {
        ErrorLog log = new ErrorLog("test.scene", expression);
        SyntaxErrorListener listener = new SyntaxErrorListener(log);
        SceneLanguageLexer lexer = new SceneLanguageLexer(CharStreams.fromString(expression));
        lexer.removeErrorListeners();
        lexer.addErrorListener(listener);
        SceneLanguageParser parser = new SceneLanguageParser(new CommonTokenStream(lexer));
        parser.removeErrorListeners();
        parser.addErrorListener(listener);
        parser.setErrorHandler(new SyntaxErrorStrategy());
        SceneLanguageParser.ExprContext e = parser.expr();
        if (!log.isEmpty()) {
            return new Result(null, errors(log));
        }
        if (parser.getCurrentToken().getType() != org.antlr.v4.runtime.Token.EOF) {
            throw new AssertionError("not one expression: " + expression + " (stops at '" + parser.getCurrentToken().getText() + "')");
        }
        SceneBuilder names = new SceneBuilder(log, frame, null, SceneBuilder.Limits.standard());
        Value v = new Expressions(log, names).eval(e);
        return new Result(v, errors(log));
    }

    private static List<String> errors(ErrorLog log) {
        return log.sorted().stream().map(x -> x.column() + "+" + x.length() + ": " + x.message()).toList();
    }
}
