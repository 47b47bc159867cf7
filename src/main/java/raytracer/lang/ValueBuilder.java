package raytracer.lang;

import java.util.List;
import java.util.regex.Pattern;
import org.antlr.v4.runtime.Token;
import raytracer.math.Rgb;
import raytracer.math.Vec3;

/**
 * Turns the value nodes of the parse tree into {@link Value}s, reporting malformed or
 * out-of-range literals; a value with such an error builds to {@code null}. One per parse; not
 * thread-safe.
 */
final class ValueBuilder extends SceneLanguageBaseVisitor<Value> {

    /** The number forms of the language; the lexer also makes NUMBER tokens of malformed text. */
    private static final Pattern NUMBER = Pattern.compile("[+-]?(\\d+(\\.\\d*)?|\\.\\d+)([eE][+-]?\\d+)?");
    private static final Pattern HEX_COLOR = Pattern.compile("#[0-9a-fA-F]{6}");

    private final ErrorLog log;

    ValueBuilder(ErrorLog log) {
        this.log = log;
    }

    @Override
    public Value visitNumberValue(SceneLanguageParser.NumberValueContext ctx) {
        Token t = ctx.NUMBER().getSymbol();
        Double v = number(t);
        return v == null ? null : new Value.NumberValue(v, t);
    }

    @Override
    public Value visitVectorValue(SceneLanguageParser.VectorValueContext ctx) {
        if (ctx.z == null) {
            Double u = number(ctx.x), v = number(ctx.y);
            return u == null || v == null ? null
                    : new Value.PairValue(u, v, List.of(ctx.x, ctx.y), ctx.getStart(), ctx.getStop());
        }
        Double x = number(ctx.x), y = number(ctx.y), z = number(ctx.z);
        if (x == null || y == null || z == null) {
            return null;
        }
        return new Value.VectorValue(new Vec3(x, y, z), List.of(ctx.x, ctx.y, ctx.z), ctx.getStart(), ctx.getStop());
    }

    @Override
    public Value visitRgbValue(SceneLanguageParser.RgbValueContext ctx) {
        Double r = number(ctx.r), g = number(ctx.g), b = number(ctx.b);
        if (r == null || g == null || b == null) {
            return null;
        }
        return new Value.ColorValue(new Rgb(r, g, b), List.of(ctx.r, ctx.g, ctx.b), ctx.getStart(), ctx.getStop());
    }

    @Override
    public Value visitHexColorValue(SceneLanguageParser.HexColorValueContext ctx) {
        Token t = ctx.HEX_COLOR().getSymbol();
        String text = t.getText();
        if (!HEX_COLOR.matcher(text).matches()) {
            log.at(t, "malformed colour '" + text + "': write #rrggbb with six hexadecimal digits");
            return null;
        }
        int rgb = Integer.parseInt(text.substring(1), 16);
        Rgb c = new Rgb(((rgb >> 16) & 0xff) / 255.0, ((rgb >> 8) & 0xff) / 255.0, (rgb & 0xff) / 255.0);
        return new Value.ColorValue(c, List.of(), t, t);
    }

    @Override
    public Value visitStringValue(SceneLanguageParser.StringValueContext ctx) {
        Token t = ctx.STRING().getSymbol();
        String text = t.getText();
        if (text.length() < 2 || !text.endsWith("\"")) {
            return null; // unterminated: reported by SceneParser when the file is read
        }
        return new Value.StringValue(text.substring(1, text.length() - 1), t);
    }

    @Override
    public Value visitBlockValue(SceneLanguageParser.BlockValueContext ctx) {
        return new Value.BlockValue(ctx.block());
    }

    /** The value of a NUMBER token, or null (reported) when it is malformed or overflows. */
    Double number(Token t) {
        String text = t.getText();
        if (!NUMBER.matcher(text).matches()) {
            log.at(t, "malformed number '" + text + "'");
            return null;
        }
        double v = Double.parseDouble(text);
        if (!Double.isFinite(v)) {
            log.at(t, "number out of range: " + text);
            return null;
        }
        return v;
    }
}
