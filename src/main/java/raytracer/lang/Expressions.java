package raytracer.lang;

import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.Locale;
import java.util.Set;
import java.util.regex.Pattern;
import org.antlr.v4.runtime.ParserRuleContext;
import org.antlr.v4.runtime.Token;
import raytracer.math.Rgb;
import raytracer.math.Vec3;

/**
 * Evaluates the expressions of the parse tree into {@link Value}s, each with the span of its
 * whole expression, and conditions into booleans. Every mistake (a malformed or out-of-range
 * literal, a wrong type, a division by zero, a function outside its domain, a result that is not
 * a finite number, an unknown name) is reported at the expression where it happens, and the
 * expression evaluates to {@code null}; an expression with a null operand is null without a
 * second message. One per parse; not thread-safe.
 */
final class Expressions extends SceneLanguageBaseVisitor<Value> {

    /** The number forms of the language; the lexer also makes NUMBER tokens of malformed text. */
    private static final Pattern NUMBER = Pattern.compile("[+-]?\\s*(\\d+(\\.\\d*)?|\\.\\d+)([eE][+-]?\\d+)?");
    private static final Pattern HEX_COLOR = Pattern.compile("#[0-9a-fA-F]{6}");

    /** Words that people write for numbers the language does not have. */
    private static final Set<String> NON_NUMBERS = Set.of("nan", "inf", "infinity");

    private final ErrorLog log;
    private final SceneBuilder names;
    /** The values of the number literals converted so far (null: malformed or out of range). */
    private final Map<Token, Double> literals = new IdentityHashMap<>();

    Expressions(ErrorLog log, SceneBuilder names) {
        this.log = log;
        this.names = names;
    }

    /** The value of an expression, or null (reported). */
    Value eval(SceneLanguageParser.ExprContext e) {
        if (e == null) {
            return null;
        }
        names.evaluated(e.getStart(), e.getStop());
        return visit(e);
    }

    private Span span(ParserRuleContext c) {
        return Span.of(c, log.chain());
    }

    private <T> T error(Span at, String message) {
        log.at(at, message);
        return null;
    }

    // ---------------------------------------------------------------------------- literals

    @Override
    public Value visitNumberExpr(SceneLanguageParser.NumberExprContext ctx) {
        Span s = span(ctx);
        Token t = ctx.NUMBER().getSymbol();
        Double v = literal(t, t.getText(), s);
        return v == null ? null : new Value.NumberValue(v, s, s);
    }

    /**
     * The value of a number literal written {@code text} (a NUMBER token, or a sign and one), or
     * null (reported) when it is malformed or overflows; each literal is converted once, however
     * many times a loop evaluates it ({@code key}: its first token).
     */
    private Double literal(Token key, String text, Span at) {
        Double v = literals.get(key);
        if (v == null && !literals.containsKey(key)) {
            v = number(text, at);
            literals.put(key, v);
        } else if (v == null) {
            number(text, at); // reported again, in this run (once per place: see ErrorLog)
        }
        return v;
    }

    /** The value of a number literal written {@code text} (possibly with its sign), or null (reported). */
    private Double number(String text, Span at) {
        if (!NUMBER.matcher(text).matches()) {
            return error(at, "malformed number '" + text + "'");
        }
        StringBuilder digits = new StringBuilder(text.length());
        for (int i = 0; i < text.length(); i++) {
            if (!Character.isWhitespace(text.charAt(i))) {
                digits.append(text.charAt(i));
            }
        }
        double v = Double.parseDouble(digits.toString());
        if (!Double.isFinite(v)) {
            return error(at, "number out of range: " + text);
        }
        return v;
    }

    @Override
    public Value visitStringExpr(SceneLanguageParser.StringExprContext ctx) {
        Token t = ctx.STRING().getSymbol();
        String text = t.getText();
        if (text.length() < 2 || !text.endsWith("\"")) {
            return null; // unterminated: reported by SceneParser when the file is read
        }
        return new Value.StringValue(text.substring(1, text.length() - 1), span(ctx));
    }

    @Override
    public Value visitHexColorExpr(SceneLanguageParser.HexColorExprContext ctx) {
        String text = ctx.HEX_COLOR().getText();
        Span s = span(ctx);
        if (!HEX_COLOR.matcher(text).matches()) {
            return error(s, "malformed colour '" + text + "': write #rrggbb with six hexadecimal digits");
        }
        int rgb = Integer.parseInt(text.substring(1), 16);
        Rgb c = new Rgb(((rgb >> 16) & 0xff) / 255.0, ((rgb >> 8) & 0xff) / 255.0, (rgb & 0xff) / 255.0);
        return new Value.ColorValue(c, s, null);
    }

    @Override
    public Value visitVectorExpr(SceneLanguageParser.VectorExprContext ctx) {
        if (ctx.z == null) {
            return pair(ctx);
        }
        Value x = eval(ctx.x), y = eval(ctx.y), z = eval(ctx.z);
        if (x == null || y == null || z == null) {
            return null;
        }
        Double a = component(x, "vector"), b = component(y, "vector"), c = component(z, "vector");
        if (a == null || b == null || c == null) {
            return null;
        }
        return new Value.VectorValue(new Vec3(a, b, c), span(ctx));
    }

    @Override
    public Value visitRgbExpr(SceneLanguageParser.RgbExprContext ctx) {
        Value r = eval(ctx.r), g = eval(ctx.g), b = eval(ctx.b);
        if (r == null || g == null || b == null) {
            return null;
        }
        Double x = component(r, "colour"), y = component(g, "colour"), z = component(b, "colour");
        if (x == null || y == null || z == null) {
            return null;
        }
        List<Value.NumberValue> channels = List.of((Value.NumberValue) r, (Value.NumberValue) g, (Value.NumberValue) b);
        return new Value.ColorValue(new Rgb(x, y, z), span(ctx), channels);
    }

    /** {@code <u, v>}: a pair of numbers. */
    private Value pair(SceneLanguageParser.VectorExprContext ctx) {
        Value u = eval(ctx.x), v = eval(ctx.y);
        if (u == null || v == null) {
            return null;
        }
        Double a = component(u, "pair"), b = component(v, "pair");
        if (a == null || b == null) {
            return null;
        }
        return new Value.PairValue(a, b, span(ctx), List.of((Value.NumberValue) u, (Value.NumberValue) v));
    }

    /** A number inside {@code <x, y, z>}, {@code <u, v>} or {@code rgb(r, g, b)}, or null (reported). */
    private Double component(Value v, String of) {
        if (v instanceof Value.NumberValue n) {
            return n.value();
        }
        return error(v.span(), "a " + of + "'s components are numbers, found " + v.description());
    }

    @Override
    public Value visitParenExpr(SceneLanguageParser.ParenExprContext ctx) {
        Value v = eval(ctx.inner);
        return v == null ? null : withSpan(v, span(ctx), false);
    }

    // ---------------------------------------------------------------------------------- names

    @Override
    public Value visitNameExpr(SceneLanguageParser.NameExprContext ctx) {
        Token name = ctx.name;
        String n = name.getText();
        Span s = span(ctx);
        StatementKind kind = names.kind();
        if (kind != null && StatementKinds.hasField(kind, n)) {
            return error(s, "'" + n + "' is a field of " + kind.displayName() + ": in its block the word starts that "
                    + "field and cannot name a value (rename the variable)");
        }
        Scope.Binding b = names.scope().lookup(n);
        if (b != null) {
            if (b.macro() != null) {
                return error(s, "'" + n + "' is a macro: it makes statements and has no value (call it on its own, "
                        + n + "(...))");
            }
            return b.value() == null ? null : withSpan(b.value(), s, true);
        }
        if (names.isMaterial(n)) {
            return new Value.NameValue(n, s);
        }
        if (NON_NUMBERS.contains(n.toLowerCase(Locale.ROOT))) {
            return error(s, "'" + n + "' is not a number: the language has no NaN or infinity, write a finite number");
        }
        return error(s, names.unknownName(name));
    }

    /** The value {@code v} as written at {@code at}: a number keeps its text if {@code keepText} or it is a literal. */
    static Value withSpan(Value v, Span at, boolean keepText) {
        if (v instanceof Value.NumberValue n) {
            return new Value.NumberValue(n.value(), at, n.literal());
        }
        if (v instanceof Value.VectorValue x) {
            return new Value.VectorValue(x.value(), at);
        }
        if (v instanceof Value.ColorValue c) {
            return new Value.ColorValue(c.value(), at, null);
        }
        if (v instanceof Value.StringValue str) {
            return new Value.StringValue(str.value(), at);
        }
        if (v instanceof Value.NameValue nv) {
            return new Value.NameValue(nv.name(), at);
        }
        if (v instanceof Value.PairValue p) {
            return new Value.PairValue(p.u(), p.v(), at, p.components());
        }
        Value.BlockValue b = (Value.BlockValue) v;
        return new Value.BlockValue(b.block(), at, b.scope());
    }

    // ------------------------------------------------------------------------------ arithmetic

    @Override
    public Value visitSignExpr(SceneLanguageParser.SignExprContext ctx) {
        Span s = span(ctx);
        boolean minus = ctx.op.getType() == SceneLanguageLexer.MINUS;
        if (ctx.operand instanceof SceneLanguageParser.NumberExprContext) {
            // A signed literal, -2 or -1e400, is checked and quoted whole, as it is written.
            Double v = literal(ctx.op, s.text(), s);
            return v == null ? null : new Value.NumberValue(v, s, s);
        }
        Value v = eval(ctx.operand);
        if (v == null) {
            return null;
        }
        if (v instanceof Value.NumberValue n) {
            return number(minus ? -n.value() : n.value(), s);
        }
        if (v instanceof Value.VectorValue x) {
            return new Value.VectorValue(minus ? x.value().negate() : x.value(), s);
        }
        if (v instanceof Value.ColorValue c) {
            return new Value.ColorValue(minus ? c.value().times(-1) : c.value(), s, null);
        }
        return error(s, "cannot " + (minus ? "negate " : "take + of ") + v.description()
                + ": a sign goes before a number, a vector or a colour");
    }

    // A chain of operators of one level, 1 + 2 - 3 + ..., or of components, v.x.y, is a tree as
    // deep as it is long, leaning left: it is evaluated down its left side without recursion.

    @Override
    public Value visitAddExpr(SceneLanguageParser.AddExprContext ctx) {
        return chain(ctx);
    }

    @Override
    public Value visitMultiplyExpr(SceneLanguageParser.MultiplyExprContext ctx) {
        return chain(ctx);
    }

    @Override
    public Value visitComponentExpr(SceneLanguageParser.ComponentExprContext ctx) {
        return chain(ctx);
    }

    /** The left operand of a node of a chain, or null for a node that is none. */
    private static SceneLanguageParser.ExprContext left(SceneLanguageParser.ExprContext e) {
        return e instanceof SceneLanguageParser.AddExprContext a ? a.left
                : e instanceof SceneLanguageParser.MultiplyExprContext m ? m.left
                : e instanceof SceneLanguageParser.ComponentExprContext c ? c.operand : null;
    }

    /** How deep evaluation has gone down the left side of chains, by recursion. */
    private int chainDepth;

    /** The most levels of a chain evaluated by recursion; a longer one is evaluated by a loop. */
    private static final int CHAIN_RECURSION = 64;

    /** The value of a chain of additions, multiplications and components, from its innermost left operand up. */
    private Value chain(SceneLanguageParser.ExprContext top) {
        if (chainDepth < CHAIN_RECURSION) {
            // the common case, a short chain: its left operand by recursion, without a list
            chainDepth++;
            Value left;
            try {
                left = eval(left(top));
            } finally {
                chainDepth--;
            }
            return apply(top, left);
        }
        java.util.ArrayDeque<SceneLanguageParser.ExprContext> nodes = new java.util.ArrayDeque<>();
        nodes.push(top);
        SceneLanguageParser.ExprContext bottom = left(top);
        while (left(bottom) != null) {
            names.evaluated(bottom.getStart(), bottom.getStop()); // as eval() counts each part
            nodes.push(bottom);
            bottom = left(bottom);
        }
        Value v = eval(bottom);
        while (!nodes.isEmpty()) {
            v = apply(nodes.pop(), v);
        }
        return v;
    }

    /** The value of node {@code n} of a chain whose left operand is {@code left}. */
    private Value apply(SceneLanguageParser.ExprContext n, Value left) {
        return n instanceof SceneLanguageParser.AddExprContext a ? add(a, left)
                : n instanceof SceneLanguageParser.MultiplyExprContext m ? multiply(m, left)
                : component((SceneLanguageParser.ComponentExprContext) n, left);
    }

    private Value add(SceneLanguageParser.AddExprContext ctx, Value a) {
        Value b = eval(ctx.right);
        if (a == null || b == null) {
            return null;
        }
        Span s = span(ctx);
        boolean plus = ctx.op.getType() == SceneLanguageLexer.PLUS;
        if (a instanceof Value.NumberValue x && b instanceof Value.NumberValue y) {
            return number(plus ? x.value() + y.value() : x.value() - y.value(), s);
        }
        if (a instanceof Value.VectorValue x && b instanceof Value.VectorValue y) {
            return vector(plus ? x.value().plus(y.value()) : x.value().minus(y.value()), s);
        }
        if (a instanceof Value.ColorValue x && b instanceof Value.ColorValue y) {
            Rgb c = plus ? x.value().plus(y.value()) : x.value().plus(y.value().times(-1));
            return color(c, s);
        }
        if (plus && a instanceof Value.StringValue x && b instanceof Value.StringValue y) {
            return new Value.StringValue(x.value() + y.value(), s);
        }
        return error(s, "cannot " + (plus ? "add " : "subtract ") + b.description() + (plus ? " to " : " from ")
                + a.description() + ": " + ctx.op.getText() + " takes two numbers, two vectors or two colours"
                + (plus ? " (or two strings)" : ""));
    }

    private Value multiply(SceneLanguageParser.MultiplyExprContext ctx, Value a) {
        Value b = eval(ctx.right);
        if (a == null || b == null) {
            return null;
        }
        Span s = span(ctx);
        if (ctx.op.getType() == SceneLanguageLexer.STAR) {
            return multiply(a, b, s);
        }
        return divide(a, b, s);
    }

    private Value multiply(Value a, Value b, Span s) {
        if (a instanceof Value.NumberValue x && b instanceof Value.NumberValue y) {
            return number(x.value() * y.value(), s);
        }
        if (a instanceof Value.VectorValue x && b instanceof Value.NumberValue y) {
            return vector(x.value().times(y.value()), s);
        }
        if (a instanceof Value.NumberValue x && b instanceof Value.VectorValue y) {
            return vector(y.value().times(x.value()), s);
        }
        if (a instanceof Value.VectorValue x && b instanceof Value.VectorValue y) {
            Vec3 v = x.value(), w = y.value();
            return vector(new Vec3(v.x() * w.x(), v.y() * w.y(), v.z() * w.z()), s);
        }
        if (a instanceof Value.ColorValue x && b instanceof Value.NumberValue y) {
            return color(x.value().times(y.value()), s);
        }
        if (a instanceof Value.NumberValue x && b instanceof Value.ColorValue y) {
            return color(y.value().times(x.value()), s);
        }
        if (a instanceof Value.ColorValue x && b instanceof Value.ColorValue y) {
            return color(x.value().times(y.value()), s);
        }
        return error(s, "cannot multiply " + a.description() + " by " + b.description()
                + ": * takes numbers, vectors and colours (a vector or colour by a number, or two of one kind)");
    }

    private Value divide(Value a, Value b, Span s) {
        if (!(b instanceof Value.NumberValue y)
                || !(a instanceof Value.NumberValue || a instanceof Value.VectorValue || a instanceof Value.ColorValue)) {
            return error(s, "cannot divide " + a.description() + " by " + b.description()
                    + ": / takes a number, a vector or a colour on its left and a number on its right");
        }
        if (y.value() == 0) {
            return error(s, "division by zero: " + b.span().text() + " is 0");
        }
        if (a instanceof Value.NumberValue x) {
            return number(x.value() / y.value(), s);
        }
        if (a instanceof Value.VectorValue x) {
            Vec3 v = x.value();
            return vector(new Vec3(v.x() / y.value(), v.y() / y.value(), v.z() / y.value()), s);
        }
        Rgb c = ((Value.ColorValue) a).value();
        return color(new Rgb(c.r() / y.value(), c.g() / y.value(), c.b() / y.value()), s);
    }

    @Override
    public Value visitPowerExpr(SceneLanguageParser.PowerExprContext ctx) {
        Value a = eval(ctx.base), b = eval(ctx.exponent);
        if (a == null || b == null) {
            return null;
        }
        Span s = span(ctx);
        if (!(a instanceof Value.NumberValue x) || !(b instanceof Value.NumberValue y)) {
            return error(s, "cannot raise " + a.description() + " to the power " + b.description() + ": ^ takes two numbers");
        }
        return power(x.value(), y.value(), s);
    }

    private Value power(double x, double y, Span s) {
        if (x < 0 && y != Math.rint(y)) {
            return error(s, "a negative number to a fractional power is not a real number: " + Value.format(x) + " ^ "
                    + Value.format(y));
        }
        if (x == 0 && y < 0) {
            return error(s, "division by zero: 0 to the negative power " + Value.format(y));
        }
        return number(Math.pow(x, y), s);
    }

    private Value component(SceneLanguageParser.ComponentExprContext ctx, Value v) {
        if (v == null) {
            return null;
        }
        Span s = span(ctx);
        String c = ctx.component.getText();
        if (v instanceof Value.VectorValue x) {
            switch (c) {
                case "x": return number(x.value().x(), s);
                case "y": return number(x.value().y(), s);
                case "z": return number(x.value().z(), s);
                default: return error(s, "a vector has the components .x, .y and .z, not ." + c);
            }
        }
        if (v instanceof Value.ColorValue x) {
            switch (c) {
                case "r": return number(x.value().r(), s);
                case "g": return number(x.value().g(), s);
                case "b": return number(x.value().b(), s);
                default: return error(s, "a colour has the components .r, .g and .b, not ." + c);
            }
        }
        return error(s, v.description() + " has no components: ." + c + " is for vectors (.x .y .z) and colours (.r .g .b)");
    }

    // ------------------------------------------------------------------------------- functions

    @Override
    public Value visitCallExpr(SceneLanguageParser.CallExprContext ctx) {
        String n = ctx.name.getText();
        Span s = span(ctx);
        Functions.Function f = Functions.find(n);
        if (f == null) {
            Scope.Binding b = names.scope().lookup(n);
            if (b != null && b.macro() != null) {
                return error(s, "'" + n + "' is a macro: it makes statements and has no value (call it on its own, "
                        + "not inside a value)");
            }
            return error(Span.of(ctx.name, log.chain()), "unknown function '" + n + "'"
                    + Suggestions.suggestion(n, Functions.names()));
        }
        List<Value> args = new ArrayList<>();
        boolean ok = true;
        for (SceneLanguageParser.ExprContext a : ctx.args) {
            Value v = eval(a);
            ok &= v != null;
            args.add(v);
        }
        if (f.variadic() ? args.size() < f.params().size() : args.size() != f.params().size()) {
            return error(s, n + " takes " + (f.variadic() ? "at least " : "") + count(f.params().size())
                    + " (" + f.signature() + "), found " + args.size());
        }
        if (!ok) {
            return null;
        }
        return call(n, args, s);
    }

    private static String count(int n) {
        return n + (n == 1 ? " value" : " values");
    }

    private Value call(String n, List<Value> args, Span s) {
        switch (n) {
            case "dot": case "cross": {
                Vec3 v = vectorArg(n, args, 0), w = vectorArg(n, args, 1);
                if (v == null || w == null) {
                    return null;
                }
                return n.equals("dot") ? number(v.dot(w), s) : vector(v.cross(w), s);
            }
            case "length": case "normalize": {
                Vec3 v = vectorArg(n, args, 0);
                if (v == null) {
                    return null;
                }
                if (n.equals("length")) {
                    return number(v.length(), s);
                }
                if (v.isZero()) {
                    return error(s, "normalize of the zero vector: it has no direction");
                }
                return vector(v.normalized(), s);
            }
            default:
                break;
        }
        double[] x = new double[args.size()];
        for (int i = 0; i < x.length; i++) {
            Double d = numberArg(n, args, i);
            if (d == null) {
                return null;
            }
            x[i] = d;
        }
        switch (n) {
            case "sin": return number(Functions.sin(x[0]), s);
            case "cos": return number(Functions.cos(x[0]), s);
            case "tan": {
                double t = Functions.tan(x[0]);
                return Double.isInfinite(t) ? error(s, "tan(" + Value.format(x[0]) + ") is infinite: the tangent of "
                        + "90 degrees (plus a multiple of 180) has no value") : number(t, s);
            }
            case "asin": case "acos":
                if (!(x[0] >= -1 && x[0] <= 1)) {
                    return error(args.get(0).span(), n + " takes a number in [-1, 1], found " + text(args.get(0)));
                }
                return number(n.equals("asin") ? Functions.asin(x[0]) : Functions.acos(x[0]), s);
            case "atan": return number(Functions.atan(x[0]), s);
            case "atan2":
                if (x[0] == 0 && x[1] == 0) {
                    return error(s, "atan2(0, 0): the point (0, 0) has no angle");
                }
                return number(Functions.atan2(x[0], x[1]), s);
            case "sqrt":
                if (x[0] < 0) {
                    return error(args.get(0).span(), "sqrt of a negative number, " + text(args.get(0)));
                }
                return number(Math.sqrt(x[0]), s);
            case "pow": return power(x[0], x[1], s);
            case "exp": return number(Math.exp(x[0]), s);
            case "log":
                if (!(x[0] > 0)) {
                    return error(args.get(0).span(), "log takes a positive number, found " + text(args.get(0)));
                }
                return number(Math.log(x[0]), s);
            case "abs": return number(Math.abs(x[0]), s);
            case "floor": return number(Math.floor(x[0]), s);
            case "ceil": return number(Math.ceil(x[0]), s);
            case "round": return number(Functions.round(x[0]), s);
            case "radians": return number(Math.toRadians(x[0]), s);
            case "degrees": return number(Math.toDegrees(x[0]), s);
            case "min": case "max": {
                double m = x[0];
                for (double v : x) {
                    m = n.equals("min") ? Math.min(m, v) : Math.max(m, v);
                }
                return number(m, s);
            }
            case "clamp":
                if (x[1] > x[2]) {
                    return error(s, "clamp(x, low, high) needs low <= high, found " + Value.format(x[1]) + " > "
                            + Value.format(x[2]));
                }
                return number(Math.max(x[1], Math.min(x[2], x[0])), s);
            case "mod":
                if (x[1] == 0) {
                    return error(s, "division by zero: mod(a, b) with b = 0");
                }
                return number(Functions.mod(x[0], x[1]), s);
            default:
                throw new IllegalStateException("function without an implementation: " + n);
        }
    }

    private Double numberArg(String f, List<Value> args, int i) {
        Value v = args.get(i);
        if (v instanceof Value.NumberValue n) {
            return n.value();
        }
        return error(v.span(), f + " takes " + (Functions.find(f).params().size() == 1 ? "a number" : "numbers")
                + ", found " + v.description());
    }

    private Vec3 vectorArg(String f, List<Value> args, int i) {
        Value v = args.get(i);
        if (v instanceof Value.VectorValue x) {
            return x.value();
        }
        return error(v.span(), f + " takes " + (Functions.find(f).params().size() == 1 ? "a vector" : "vectors")
                + ", found " + v.description());
    }

    private static String text(Value v) {
        return v instanceof Value.NumberValue n ? n.text() : v.show();
    }

    // ----------------------------------------------------------------------------- results

    /** A computed number, or null (reported) when it is not finite. */
    private Value number(double v, Span s) {
        if (!finite(v, s)) {
            return null;
        }
        return new Value.NumberValue(v, s, null);
    }

    private Value vector(Vec3 v, Span s) {
        if (v == null || !finite(v.x(), s) || !finite(v.y(), s) || !finite(v.z(), s)) {
            return null;
        }
        return new Value.VectorValue(v, s);
    }

    private Value color(Rgb c, Span s) {
        if (!finite(c.r(), s) || !finite(c.g(), s) || !finite(c.b(), s)) {
            return null;
        }
        return new Value.ColorValue(c, s, null);
    }

    private boolean finite(double v, Span s) {
        if (Double.isNaN(v)) {
            log.at(s, "the result is not a number (NaN): " + s.text());
            return false;
        }
        if (Double.isInfinite(v)) {
            log.at(s, "the result is too large, it overflows to infinity: " + s.text());
            return false;
        }
        return true;
    }

    // ------------------------------------------------------------------------------ conditions

    /** The truth of a condition, or null (reported). */
    Boolean condition(SceneLanguageParser.ConditionContext c) {
        if (c instanceof SceneLanguageParser.NotConditionContext n) {
            Boolean v = condition(n.operand);
            return v == null ? null : !v;
        }
        if (c instanceof SceneLanguageParser.AndConditionContext || c instanceof SceneLanguageParser.OrConditionContext) {
            // a chain of and and or, evaluated down its left side without recursion (see chain)
            java.util.ArrayDeque<SceneLanguageParser.ConditionContext> nodes = new java.util.ArrayDeque<>();
            SceneLanguageParser.ConditionContext bottom = c;
            while (bottom instanceof SceneLanguageParser.AndConditionContext
                    || bottom instanceof SceneLanguageParser.OrConditionContext) {
                nodes.push(bottom);
                bottom = bottom instanceof SceneLanguageParser.AndConditionContext a ? a.left
                        : ((SceneLanguageParser.OrConditionContext) bottom).left;
            }
            Boolean v = condition(bottom);
            while (!nodes.isEmpty()) {
                SceneLanguageParser.ConditionContext n = nodes.pop();
                boolean and = n instanceof SceneLanguageParser.AndConditionContext;
                Boolean r = condition(and ? ((SceneLanguageParser.AndConditionContext) n).right
                        : ((SceneLanguageParser.OrConditionContext) n).right);
                v = v == null || r == null ? null : and ? v && r : v || r;
            }
            return v;
        }
        if (c instanceof SceneLanguageParser.ParenConditionContext p) {
            return condition(p.inner);
        }
        SceneLanguageParser.CompareConditionContext cmp = (SceneLanguageParser.CompareConditionContext) c;
        Value a = eval(cmp.left), b = eval(cmp.right);
        if (a == null || b == null) {
            return null;
        }
        int op = cmp.op.getType();
        if (op == SceneLanguageLexer.EQ || op == SceneLanguageLexer.NE) {
            Boolean same = same(a, b);
            if (same == null) {
                return error(span(cmp), "cannot compare " + a.description() + " with " + b.description()
                        + ": == and != compare two values of one kind");
            }
            return op == SceneLanguageLexer.EQ ? same : !same;
        }
        if (!(a instanceof Value.NumberValue x) || !(b instanceof Value.NumberValue y)) {
            return error(span(cmp), "cannot compare " + a.description() + " with " + b.description() + ": "
                    + cmp.op.getText() + " compares two numbers");
        }
        double l = x.value(), r = y.value();
        switch (op) {
            case SceneLanguageLexer.LANGLE: return l < r;
            case SceneLanguageLexer.LE: return l <= r;
            case SceneLanguageLexer.RANGLE: return l > r;
            default: return l >= r;
        }
    }

    /** Whether two values are equal, or null when they are not of one kind. */
    private static Boolean same(Value a, Value b) {
        if (a instanceof Value.NumberValue x && b instanceof Value.NumberValue y) {
            return x.value() == y.value();
        }
        if (a instanceof Value.VectorValue x && b instanceof Value.VectorValue y) {
            return x.value().x() == y.value().x() && x.value().y() == y.value().y() && x.value().z() == y.value().z();
        }
        if (a instanceof Value.ColorValue x && b instanceof Value.ColorValue y) {
            return x.value().r() == y.value().r() && x.value().g() == y.value().g() && x.value().b() == y.value().b();
        }
        if (a instanceof Value.PairValue x && b instanceof Value.PairValue y) {
            return x.u() == y.u() && x.v() == y.v();
        }
        if (a instanceof Value.StringValue x && b instanceof Value.StringValue y) {
            return x.value().equals(y.value());
        }
        if (a instanceof Value.NameValue x && b instanceof Value.NameValue y) {
            return x.name().equals(y.name());
        }
        return null;
    }
}
