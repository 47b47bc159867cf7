package raytracer.lang;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import java.util.Random;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import raytracer.geometry.Sphere;
import raytracer.scene.Scene;

/**
 * Random expressions, printed as a person would write them (with no more parentheses than the
 * precedence rules of the language need, or sometimes more, and spaces here and there), are
 * parsed and evaluated by the scene language and by a reference evaluator written here, on the
 * tree the text was printed from. The two must agree exactly (the same IEEE operations in the
 * same order), and the language must report an error exactly where the reference finds a
 * division by zero, a square root of a negative number, a power that is not real or a result
 * that is not finite.
 *
 * <p>The precedence rules, independently of the grammar: {@code ^} binds tightest and groups to
 * the right, then the unary signs, then {@code * /}, then {@code + -}, both grouping to the left.
 */
class ExpressionProperties {

    /** An expression tree. */
    sealed interface Node {
    }

    record Num(double value) implements Node {
    }

    /** A binary operation: one of + - * / ^. */
    record Bin(char op, Node left, Node right) implements Node {
    }

    /** Unary minus. */
    record Neg(Node operand) implements Node {
    }

    /** A function of the language: abs, floor, ceil, sqrt, min, max. */
    record Call(String name, List<Node> args) implements Node {
    }

    // ----------------------------------------------------------------------- the reference

    /** Thrown where the language must report an error. */
    static final class Undefined extends RuntimeException {
        Undefined() {
            super(null, null, false, false);
        }
    }

    static double eval(Node n) {
        if (n instanceof Num num) {
            return num.value();
        }
        if (n instanceof Neg neg) {
            return -eval(neg.operand());
        }
        if (n instanceof Call c) {
            double[] a = c.args().stream().mapToDouble(ExpressionProperties::eval).toArray();
            double r = switch (c.name()) {
                case "abs" -> Math.abs(a[0]);
                case "floor" -> Math.floor(a[0]);
                case "ceil" -> Math.ceil(a[0]);
                case "sqrt" -> {
                    if (a[0] < 0) {
                        throw new Undefined();
                    }
                    yield Math.sqrt(a[0]);
                }
                case "min" -> Math.min(a[0], a[1]);
                case "max" -> Math.max(a[0], a[1]);
                default -> throw new IllegalStateException(c.name());
            };
            return finite(r);
        }
        Bin b = (Bin) n;
        double x = eval(b.left()), y = eval(b.right());
        switch (b.op()) {
            case '+': return finite(x + y);
            case '-': return finite(x - y);
            case '*': return finite(x * y);
            case '/':
                if (y == 0) {
                    throw new Undefined();
                }
                return finite(x / y);
            default:
                if (x < 0 && y != Math.rint(y) || x == 0 && y < 0) {
                    throw new Undefined();
                }
                return finite(Math.pow(x, y));
        }
    }

    private static double finite(double v) {
        if (!Double.isFinite(v)) {
            throw new Undefined();
        }
        return v;
    }

    // --------------------------------------------------------------------------- printing

    /** How tightly a node binds: 4 for a number or call, 3 for ^, 2 for a sign, 1 for * /, 0 for + -. */
    static int level(Node n) {
        if (n instanceof Bin b) {
            return b.op() == '^' ? 3 : b.op() == '*' || b.op() == '/' ? 1 : 0;
        }
        return n instanceof Neg ? 2 : 4;
    }

    /** The text of a node, with the parentheses the precedence rules need, and more where {@code random} says. */
    static String print(Node n, Random random) {
        String text;
        if (n instanceof Num num) {
            text = number(num.value(), random);
        } else if (n instanceof Neg neg) {
            // the operand of a sign binds at least as tightly as the sign: a power or a sign, not * or +
            text = "-" + wrap(neg.operand(), level(neg.operand()) < 2, random);
        } else if (n instanceof Call c) {
            StringBuilder sb = new StringBuilder(c.name()).append('(');
            for (int i = 0; i < c.args().size(); i++) {
                sb.append(i == 0 ? "" : "," + space(random)).append(print(c.args().get(i), random));
            }
            text = sb.append(')').toString();
        } else {
            Bin b = (Bin) n;
            int l = level(b);
            boolean leftParens, rightParens;
            if (b.op() == '^') {
                // right-associative; its left operand cannot be a sign (-2 ^ 2 is -(2 ^ 2)), its right one may
                leftParens = level(b.left()) <= 3;
                rightParens = level(b.right()) < 2;
            } else {
                // left-associative: the right operand of - and / needs parentheses at the same level
                leftParens = level(b.left()) < l;
                rightParens = level(b.right()) <= l && !(b.right() instanceof Neg);
            }
            text = wrap(b.left(), leftParens, random) + space(random) + b.op() + space(random)
                    + wrap(b.right(), rightParens, random);
        }
        return text;
    }

    private static String wrap(Node n, boolean needed, Random random) {
        String inner = print(n, random);
        return needed || random.nextInt(8) == 0 ? "(" + pad(random) + inner + pad(random) + ")" : inner;
    }

    /** Nothing, or a space, inside parentheses. */
    private static String pad(Random random) {
        return random.nextInt(4) == 0 ? " " : "";
    }

    private static String space(Random random) {
        return switch (random.nextInt(6)) {
            case 0 -> "";
            case 1 -> "  ";
            case 2 -> "\n";
            default -> " ";
        };
    }

    /** A non-negative number in one of the forms of the language: 3, 0.5, .5, 5., 2e-3, 1.5E+2. */
    private static String number(double v, Random random) {
        String plain = Double.toString(v); // 3.0, 0.125, 1.0E-5: a form the language reads as the same double
        if (v == Math.rint(v) && Math.abs(v) < 1e6) {
            return switch (random.nextInt(3)) {
                case 0 -> String.valueOf((long) v);
                case 1 -> (long) v + ".";
                default -> plain;
            };
        }
        if (v < 1 && !plain.contains("E") && random.nextBoolean()) {
            return plain.substring(1); // .125
        }
        return plain;
    }

    // -------------------------------------------------------------------------- generation

    @Provide
    Arbitrary<Node> expressions() {
        Arbitrary<Node> numbers = Arbitraries.oneOf(
                Arbitraries.integers().between(0, 12).map(i -> (Node) new Num(i)),
                Arbitraries.of(0.5, 0.25, 1.5, 2.5, 0.1, 0.2, 1e-3, 150.0, 3e10).map(Num::new));
        return Arbitraries.recursive(() -> numbers, this::compound, 1, 6);
    }

    private Arbitrary<Node> compound(Arbitrary<Node> inner) {
        return Arbitraries.oneOf(
                net.jqwik.api.Combinators.combine(Arbitraries.of('+', '-', '*', '/', '^'), inner, inner)
                        .as((op, l, r) -> (Node) new Bin(op, l, r)),
                net.jqwik.api.Combinators.combine(Arbitraries.of('+', '-', '*', '/', '^'), inner, inner)
                        .as((op, l, r) -> (Node) new Bin(op, l, r)),
                inner.map(Neg::new),
                net.jqwik.api.Combinators.combine(Arbitraries.of("abs", "floor", "ceil", "sqrt"), inner)
                        .as((f, a) -> (Node) new Call(f, List.of(a))),
                net.jqwik.api.Combinators.combine(Arbitraries.of("min", "max"), inner, inner)
                        .as((f, a, b) -> (Node) new Call(f, List.of(a, b))));
    }

    @Property(tries = 600)
    void theLanguageEvaluatesAsTheReference(@ForAll("expressions") Node tree, @ForAll long seed) throws Exception {
        String text = print(tree, new Random(seed));
        Double expected;
        try {
            expected = eval(tree);
        } catch (Undefined e) {
            expected = null;
        }
        net.jqwik.api.statistics.Statistics.collect(expected == null ? "an error" : Math.abs(expected) > 1e100
                ? "beyond the geometry's range" : "a value");
        // the value as a sphere's x: the path every value of a scene takes
        String scene = "let x =" + space(new Random(seed + 1)) + text + "\nsphere { center <x, 0, 0>  radius 1 }\n";
        Scene s;
        try {
            s = SceneParser.parse(scene, "expr.scene", Path.of("."));
        } catch (SceneException e) {
            List<SceneError> errors = e.errors();
            assertTrue(expected == null || Math.abs(expected) > 1e100,
                    () -> text + "\nreference: " + eval(tree) + "\nlanguage: " + e.getMessage());
            for (SceneError err : errors) {
                assertFalse(err.message().startsWith("internal error"), err::format);
                assertTrue(err.line() >= 1 && err.column() >= 1 && err.length() >= 1, err::format);
            }
            return;
        }
        assertTrue(expected != null, () -> text + " should be an error; the language gives "
                + ((Sphere) s.objects().get(0).shape()).center().x());
        double actual = ((Sphere) s.objects().get(0).shape()).center().x();
        assertEquals(expected, actual, 0.0, text);
    }

    @net.jqwik.api.Example
    void theRulesOfThePrinterAreThoseOfTheExamples() {
        long seed = 1;
        // the printer is the test's statement of the precedence rules: check it on the examples
        Random r = new Random(seed) {
            @Override
            public int nextInt(int bound) {
                return bound == 8 || bound == 4 ? 1 : bound == 6 ? 3 : bound == 3 ? 0 : super.nextInt(bound);
            }

            @Override
            public boolean nextBoolean() {
                return false;
            }
        };
        assertEquals("-2 ^ 2", print(new Neg(new Bin('^', new Num(2), new Num(2))), r));
        assertEquals("(-2) ^ 2", print(new Bin('^', new Neg(new Num(2)), new Num(2)), r));
        assertEquals("2 ^ 3 ^ 2", print(new Bin('^', new Num(2), new Bin('^', new Num(3), new Num(2))), r));
        assertEquals("(2 ^ 3) ^ 2", print(new Bin('^', new Bin('^', new Num(2), new Num(3)), new Num(2)), r));
        assertEquals("2 - 3 - 4", print(new Bin('-', new Bin('-', new Num(2), new Num(3)), new Num(4)), r));
        assertEquals("2 - (3 - 4)", print(new Bin('-', new Num(2), new Bin('-', new Num(3), new Num(4))), r));
        assertEquals(-4.0, eval(new Neg(new Bin('^', new Num(2), new Num(2)))));
        assertEquals(512.0, eval(new Bin('^', new Num(2), new Bin('^', new Num(3), new Num(2)))));
        assertEquals(-5.0, eval(new Bin('-', new Bin('-', new Num(2), new Num(3)), new Num(4))));
    }
}
