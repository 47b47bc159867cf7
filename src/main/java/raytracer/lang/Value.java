package raytracer.lang;

import java.math.BigDecimal;
import java.util.List;
import java.util.Locale;
import org.antlr.v4.runtime.Token;
import raytracer.math.Rgb;
import raytracer.math.Vec3;

/**
 * A value of the scene language, computed from its expression, with the span of that expression
 * (and the chain of macro calls and includes it was computed in) so that an error about it can
 * underline it: a number, a vector, a colour, a string, a material's name or a block. Immutable.
 */
sealed interface Value {

    Span span();

    default Token start() {
        return span().start();
    }

    default Token stop() {
        return span().stop();
    }

    /** What kind of value this is, for messages: "a number", "a vector"... */
    String description();

    /** The value as the language writes it: {@code -2}, {@code <1, 0, 0>}, {@code rgb(1, 0.5, 0)}. */
    String show();

    /**
     * A number.
     *
     * @param literal where the number is written when it is a literal ({@code 1e-3}, {@code -2}),
     *                so that messages quote it as written; null for a computed number
     */
    record NumberValue(double value, Span span, Span literal) implements Value {
        public String description() {
            return "a number";
        }

        /** The number as messages quote it: as written when it is a literal, the computed value otherwise. */
        public String text() {
            return literal != null ? literal.text() : format(value);
        }

        public String show() {
            return text();
        }
    }

    /** {@code <x, y, z>} or a vector computed from one. */
    record VectorValue(Vec3 value, Span span) implements Value {
        public String description() {
            return "a vector";
        }

        public String show() {
            return "<" + format(value.x()) + ", " + format(value.y()) + ", " + format(value.z()) + ">";
        }
    }

    /**
     * {@code <u, v>}: two numbers, such as the cells of an area light, or a pair computed from
     * one.
     *
     * @param components the two numbers, each with its own span (so that a bad one can be named)
     */
    record PairValue(double u, double v, Span span, List<NumberValue> components) implements Value {
        public PairValue {
            components = List.copyOf(components);
        }

        public String description() {
            return "a pair <u, v>";
        }

        public String show() {
            return "<" + components.get(0).text() + ", " + components.get(1).text() + ">";
        }
    }

    /**
     * {@code rgb(r, g, b)}, {@code #rrggbb} or a colour computed from them.
     *
     * @param channels for {@code rgb(r, g, b)} written in place, the three channels' values (so
     *                 that a bad channel is underlined alone); null otherwise
     */
    record ColorValue(Rgb value, Span span, List<NumberValue> channels) implements Value {
        public String description() {
            return "a colour";
        }

        public String show() {
            return "rgb(" + format(value.r()) + ", " + format(value.g()) + ", " + format(value.b()) + ")";
        }
    }

    /** A string in double quotes, without them. */
    record StringValue(String value, Span span) implements Value {
        public String description() {
            return "a string";
        }

        public String show() {
            return "\"" + value + "\"";
        }
    }

    /** A block of fields in braces (an inline material), read in the scope it was written in. */
    record BlockValue(SceneLanguageParser.BlockContext block, Span span, Scope scope) implements Value {
        public String description() {
            return "a block";
        }

        public String show() {
            return "{ ... }";
        }
    }

    /** A bare name that is no variable: a material's name ({@code material chrome}, {@code pillar(1, chrome)}). */
    record NameValue(String name, Span span) implements Value {
        public Token token() {
            return span.start();
        }

        public String description() {
            return "a name";
        }

        public String show() {
            return name;
        }
    }

    /**
     * A number as messages show a computed value: {@code 2}, {@code -0.5},
     * {@code 0.30000000000000004}, {@code 1e-7}, {@code 1.5e+300}; the shortest text that reads back
     * as the same double.
     */
    static String format(double v) {
        if (v == 0) {
            return "0";
        }
        double a = Math.abs(v);
        if (a >= 1e-4 && a < 1e15) {
            return BigDecimal.valueOf(v).stripTrailingZeros().toPlainString();
        }
        String s = Double.toString(v).toLowerCase(Locale.ROOT); // 1.0e-7, 1.5e300
        s = s.replace(".0e", "e");
        return s.replace("e", s.contains("e-") ? "e" : "e+").replace("e+-", "e-");
    }
}
