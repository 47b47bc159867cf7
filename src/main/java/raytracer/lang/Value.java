package raytracer.lang;

import java.util.List;
import org.antlr.v4.runtime.Token;
import raytracer.math.Rgb;
import raytracer.math.Vec3;

/**
 * A value written in a scene file, already converted from its text, with the tokens it spans so
 * that an error about it can underline it. Immutable.
 */
sealed interface Value {

    Token start();

    Token stop();

    /** What kind of value this is, for messages: "a number", "a vector"... */
    String description();

    /** A number literal. */
    record NumberValue(double value, Token token) implements Value {
        public Token start() {
            return token;
        }

        public Token stop() {
            return token;
        }

        public String description() {
            return "a number";
        }
    }

    /** {@code <x, y, z>}; {@code components} are the three number tokens. */
    record VectorValue(Vec3 value, List<Token> components, Token start, Token stop) implements Value {
        public String description() {
            return "a vector";
        }
    }

    /** {@code <u, v>}: two numbers, such as the cells of an area light. */
    record PairValue(double u, double v, List<Token> components, Token start, Token stop) implements Value {
        public String description() {
            return "a pair <u, v>";
        }
    }

    /** {@code rgb(r, g, b)} or {@code #rrggbb}; {@code channels} are the three number tokens of rgb(). */
    record ColorValue(Rgb value, List<Token> channels, Token start, Token stop) implements Value {
        public String description() {
            return "a colour";
        }
    }

    /** A string in double quotes, without them. */
    record StringValue(String value, Token token) implements Value {
        public Token start() {
            return token;
        }

        public Token stop() {
            return token;
        }

        public String description() {
            return "a string";
        }
    }

    /** A block of fields in braces (an inline material). */
    record BlockValue(SceneLanguageParser.BlockContext block) implements Value {
        public Token start() {
            return block.getStart();
        }

        public Token stop() {
            return block.getStop();
        }

        public String description() {
            return "a block";
        }
    }

    /** A bare name (a material's name after {@code material}). */
    record NameValue(String name, Token token) implements Value {
        public Token start() {
            return token;
        }

        public Token stop() {
            return token;
        }

        public String description() {
            return "a name";
        }
    }
}
