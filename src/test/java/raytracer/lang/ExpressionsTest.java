package raytracer.lang;

import static org.junit.jupiter.api.Assertions.assertAll;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import raytracer.math.Vec3;
import raytracer.scene.Frame;

/**
 * Expressions against values worked out by hand: precedence and associativity, vectors and
 * colours, the functions (angles in degrees), and every error of an expression at its place.
 */
class ExpressionsTest {

    private static Arguments value(String expression, double expected) {
        return Arguments.of(expression, expected);
    }

    @ParameterizedTest(name = "{0} = {1}")
    @MethodSource
    void precedenceAndAssociativity(String expression, double expected) {
        Evaluate.Result r = Evaluate.of(expression);
        assertEquals(List.of(), r.errors(), expression);
        assertEquals(expected, r.number(), 0.0, expression);
    }

    static Stream<Arguments> precedenceAndAssociativity() {
        return Stream.of(
                // ^ binds tighter than unary minus and groups to the right, as in mathematics
                value("-2 ^ 2", -4),
                value("(-2) ^ 2", 4),
                value("2 ^ 3 ^ 2", 512),
                value("(2 ^ 3) ^ 2", 64),
                value("2 ^ -1", 0.5),
                value("-2 ^ -2", -0.25),
                value("2 ^ 2 ^ -1", Math.sqrt(2)),
                // - and / group to the left
                value("2 - 3 - 4", -5),
                value("2 - (3 - 4)", 3),
                value("8 / 4 / 2", 1),
                value("8 / (4 / 2)", 4),
                value("2 - 3 + 4", 3),
                // * and / before + and -
                value("2 + 3 * 4", 14),
                value("2 * 3 + 4", 10),
                value("(2 + 3) * 4", 20),
                value("1 + 6 / 3 * 2", 5),
                value("2 * 3 ^ 2", 18),
                // unary signs before * and /, after ^
                value("-2 * 3", -6),
                value("-3 ^ 2 * 2", -18),
                value("- -2", 2),
                value("2 - -2", 4),
                value("+3", 3),
                value("-(2 + 3)", -5),
                // the forms of numbers the language always had
                value(".5", 0.5),
                value("5.", 5),
                value("1e-3", 0.001),
                value("2.5E+2", 250),
                value("-2", -2));
    }

    @Test
    void vectorsAddSubtractScaleAndMultiplyComponentWise() {
        assertEquals(new Vec3(5, 7, 9), Evaluate.of("<1, 2, 3> + <4, 5, 6>").vector());
        assertEquals(new Vec3(-3, -3, -3), Evaluate.of("<1, 2, 3> - <4, 5, 6>").vector());
        assertEquals(new Vec3(2, 4, 6), Evaluate.of("<1, 2, 3> * 2").vector());
        assertEquals(new Vec3(2, 4, 6), Evaluate.of("2 * <1, 2, 3>").vector());
        assertEquals(new Vec3(4, 10, 18), Evaluate.of("<1, 2, 3> * <4, 5, 6>").vector());
        assertEquals(new Vec3(0.5, 1, 1.5), Evaluate.of("<1, 2, 3> / 2").vector());
        assertEquals(new Vec3(-1, -2, -3), Evaluate.of("-<1, 2, 3>").vector());
        assertEquals(new Vec3(1, -1 + 0.5, -3), Evaluate.of("<1, -1 + 0.5, -3>").vector());
        // the components of a vector are expressions
        assertEquals(new Vec3(2, 4, 8), Evaluate.of("<2, 2 ^ 2, 2 ^ 3>").vector());
    }

    @Test
    void vectorFunctionsAndComponents() {
        assertEquals(32, Evaluate.of("dot(<1, 2, 3>, <4, 5, 6>)").number());
        assertEquals(new Vec3(-3, 6, -3), Evaluate.of("cross(<1, 2, 3>, <4, 5, 6>)").vector());
        assertEquals(new Vec3(0, 0, 1), Evaluate.of("cross(<1, 0, 0>, <0, 1, 0>)").vector());
        assertEquals(5, Evaluate.of("length(<3, 4, 0>)").number());
        assertEquals(new Vec3(0, 0.6, 0.8), Evaluate.of("normalize(<0, 3, 4>)").vector());
        assertEquals(2, Evaluate.of("<1, 2, 3>.y").number());
        assertEquals(-3, Evaluate.of("-<1, 2, 3>.z").number());
        assertEquals(9, Evaluate.of("<1, 2, 3>.z ^ 2").number());
        assertEquals(6, Evaluate.of("(<1, 2, 3> * 2).z").number());
    }

    @Test
    void coloursAddScaleAndFilter() {
        Value v = Evaluate.of("rgb(1, 0.8, 0.6) * 0.5").value();
        assertEquals(new raytracer.math.Rgb(0.5, 0.4, 0.3), ((Value.ColorValue) v).value());
        Value w = Evaluate.of("rgb(1, 0.5, 0.25) * rgb(0.5, 0.5, 1) + rgb(0, 0.25, 0)").value();
        assertEquals(new raytracer.math.Rgb(0.5, 0.5, 0.25), ((Value.ColorValue) w).value());
        assertEquals(0.8, Evaluate.of("rgb(1, 0.8, 0.6).g").number());
        assertEquals(1, Evaluate.of("#ff8000.r").number());
    }

    @Test
    void trigonometryIsInDegreesAndExactAtTheUsualAngles() {
        assertAll(
                () -> assertEquals(0.5, Evaluate.of("sin(30)").number(), 0.0),
                () -> assertEquals(1, Evaluate.of("sin(90)").number(), 0.0),
                () -> assertEquals(0, Evaluate.of("sin(180)").number(), 0.0),
                () -> assertEquals(-1, Evaluate.of("sin(270)").number(), 0.0),
                () -> assertEquals(-0.5, Evaluate.of("sin(-30)").number(), 0.0),
                () -> assertEquals(0.5, Evaluate.of("sin(150)").number(), 0.0),
                () -> assertEquals(0.5, Evaluate.of("cos(60)").number(), 0.0),
                () -> assertEquals(0, Evaluate.of("cos(90)").number(), 0.0),
                () -> assertEquals(-1, Evaluate.of("cos(180)").number(), 0.0),
                () -> assertEquals(1, Evaluate.of("cos(720)").number(), 0.0),
                () -> assertEquals(1, Evaluate.of("tan(45)").number(), 0.0),
                () -> assertEquals(-1, Evaluate.of("tan(135)").number(), 0.0),
                () -> assertEquals(Math.sqrt(2) / 2, Evaluate.of("sin(45)").number(), 2.3e-16),
                () -> assertEquals(Math.sqrt(3) / 2, Evaluate.of("cos(30)").number(), 2.3e-16),
                () -> assertEquals(Math.sin(Math.toRadians(10)), Evaluate.of("sin(10)").number(), 1e-16),
                () -> assertEquals(30, Evaluate.of("asin(0.5)").number(), 0.0),
                () -> assertEquals(90, Evaluate.of("acos(0)").number(), 0.0),
                () -> assertEquals(120, Evaluate.of("acos(-0.5)").number(), 0.0),
                () -> assertEquals(45, Evaluate.of("atan(1)").number(), 0.0),
                () -> assertEquals(45, Evaluate.of("atan2(1, 1)").number(), 0.0),
                () -> assertEquals(135, Evaluate.of("atan2(1, -1)").number(), 0.0),
                () -> assertEquals(180, Evaluate.of("atan2(0, -1)").number(), 0.0),
                () -> assertEquals(-90, Evaluate.of("atan2(-2, 0)").number(), 0.0),
                () -> assertEquals(Math.toDegrees(Math.atan2(1, 2)), Evaluate.of("atan2(1, 2)").number(), 0.0),
                // the conversions
                () -> assertEquals(Math.PI, Evaluate.of("radians(180)").number(), 0.0),
                () -> assertEquals(180, Evaluate.of("degrees(pi)").number(), 0.0),
                () -> assertEquals(1, Evaluate.of("sin(degrees(pi / 2))").number(), 0.0));
    }

    @Test
    void theOtherFunctions() {
        assertAll(
                () -> assertEquals(3, Evaluate.of("sqrt(9)").number(), 0.0),
                () -> assertEquals(8, Evaluate.of("pow(2, 3)").number(), 0.0),
                () -> assertEquals(Math.E, Evaluate.of("exp(1)").number(), 0.0),
                () -> assertEquals(1, Evaluate.of("log(exp(1))").number(), 0.0),
                () -> assertEquals(2.5, Evaluate.of("abs(-2.5)").number(), 0.0),
                () -> assertEquals(-3, Evaluate.of("floor(-2.5)").number(), 0.0),
                () -> assertEquals(-2, Evaluate.of("ceil(-2.5)").number(), 0.0),
                () -> assertEquals(3, Evaluate.of("round(2.5)").number(), 0.0),
                () -> assertEquals(-3, Evaluate.of("round(-2.5)").number(), 0.0),
                () -> assertEquals(0, Evaluate.of("round(0.49999999999999994)").number(), 0.0),
                () -> assertEquals(1, Evaluate.of("min(3, 1, 2)").number(), 0.0),
                () -> assertEquals(3, Evaluate.of("max(3, 1, 2)").number(), 0.0),
                () -> assertEquals(1, Evaluate.of("clamp(5, 0, 1)").number(), 0.0),
                () -> assertEquals(0, Evaluate.of("clamp(-5, 0, 1)").number(), 0.0),
                () -> assertEquals(0.25, Evaluate.of("clamp(0.25, 0, 1)").number(), 0.0),
                () -> assertEquals(2, Evaluate.of("mod(-1, 3)").number(), 0.0),
                () -> assertEquals(1, Evaluate.of("mod(7, 3)").number(), 0.0),
                () -> assertEquals(-2, Evaluate.of("mod(1, -3)").number(), 0.0),
                () -> assertEquals(Math.PI, Evaluate.of("pi").number(), 0.0));
    }

    @Test
    void frameAndClockComeFromTheFrameBeingBuilt() {
        assertEquals(1, Evaluate.of("frame").number());
        assertEquals(0, Evaluate.of("clock").number());
        assertEquals(13, Evaluate.of("frame", new Frame(13, 25)).number());
        assertEquals(0.5, Evaluate.of("clock", new Frame(13, 25)).number());
        assertEquals(1, Evaluate.of("clock", new Frame(25, 25)).number());
        assertEquals(0, Evaluate.of("clock", new Frame(1, 25)).number());
    }

    private static Arguments error(String marked, String message) {
        return Arguments.of(marked, message);
    }

    @ParameterizedTest(name = "{1}")
    @MethodSource
    void eachErrorIsReportedAtItsExpression(String marked, String message) {
        MarkedSource m = MarkedSource.of(marked);
        Evaluate.Result r = Evaluate.of(m.text());
        assertEquals(List.of(m.column() + "+" + m.length() + ": " + message), r.errors(), m.text());
        assertEquals(null, r.value());
    }

    static Stream<Arguments> eachErrorIsReportedAtItsExpression() {
        return Stream.of(
                error("1 + [[2 / (1 - 1)]]", "division by zero: (1 - 1) is 0"),
                error("[[mod(3, 0)]]", "division by zero: mod(a, b) with b = 0"),
                error("sqrt([[-4]])", "sqrt of a negative number, -4"),
                error("acos([[1 + 0.5]])", "acos takes a number in [-1, 1], found 1.5"),
                error("asin([[-2]])", "asin takes a number in [-1, 1], found -2"),
                error("log([[0]])", "log takes a positive number, found 0"),
                error("[[tan(90)]]", "tan(90) is infinite: the tangent of 90 degrees (plus a multiple of 180) has no value"),
                error("[[(-8) ^ (1 / 3)]]", "a negative number to a fractional power is not a real number: -8 ^ 0.3333333333333333"),
                error("[[0 ^ -1]]", "division by zero: 0 to the negative power -1"),
                error("[[1e300 * 1e300]]", "the result is too large, it overflows to infinity: 1e300 * 1e300"),
                error("[[exp(1000)]]", "the result is too large, it overflows to infinity: exp(1000)"),
                error("[[10 ^ 400]]", "the result is too large, it overflows to infinity: 10 ^ 400"),
                error("[[<1, 2, 3> + 1]]", "cannot add a number to a vector: + takes two numbers, two vectors or two colours (or two strings)"),
                error("[[1 - <1, 2, 3>]]", "cannot subtract a vector from a number: - takes two numbers, two vectors or two colours"),
                error("[[\"two\" * 2]]", "cannot multiply a string by a number: * takes numbers, vectors and colours (a vector or colour by a number, or two of one kind)"),
                error("[[2 / <1, 1, 1>]]", "cannot divide a number by a vector: / takes a number, a vector or a colour on its left and a number on its right"),
                error("[[<1, 2, 3> ^ 2]]", "cannot raise a vector to the power a number: ^ takes two numbers"),
                error("[[rgb(1, 0, 0) + <1, 0, 0>]]", "cannot add a vector to a colour: + takes two numbers, two vectors or two colours (or two strings)"),
                error("<1, [[<0, 0, 0>]], 3>", "a vector's components are numbers, found a vector"),
                error("sin([[<1, 2, 3>]])", "sin takes a number, found a vector"),
                error("dot([[1]], <1, 2, 3>)", "dot takes vectors, found a number"),
                error("[[sin(1, 2)]]", "sin takes 1 value (sin(degrees)), found 2"),
                error("[[min(1)]]", "min takes at least 2 values (min(a, b, ...)), found 1"),
                error("[[sni]](30)", "unknown function 'sni' (did you mean 'sin'?)"),
                error("[[normalize(<0, 0, 0>)]]", "normalize of the zero vector: it has no direction"),
                error("[[<1, 2, 3>.r]]", "a vector has the components .x, .y and .z, not .r"),
                error("[[rgb(1, 0, 0).x]]", "a colour has the components .r, .g and .b, not .x"),
                error("[[2.x]]", "malformed number '2.x'"),
                error("[[(2).x]]", "a number has no components: .x is for vectors (.x .y .z) and colours (.r .g .b)"),
                error("[[radius]] * 2", "unknown name 'radius'"),
                error("2 * [[NaN]]", "'NaN' is not a number: the language has no NaN or infinity, write a finite number"),
                error("[[-1e400]]", "number out of range: -1e400"),
                error("1 + [[10px]]", "malformed number '10px'"),
                error("[[atan2(0, 0)]]", "atan2(0, 0): the point (0, 0) has no angle"),
                error("[[clamp(1, 2, 0)]]", "clamp(x, low, high) needs low <= high, found 2 > 0"));
    }

    @Test
    void anExpressionWithSeveralMistakesReportsEachIndependentOneOnce() {
        // the two square roots are independent; the sum of their (missing) values is not reported again
        Evaluate.Result r = Evaluate.of("sqrt(-1) + sqrt(-2) + <1, 2, 3>");
        assertEquals(List.of("6+2: sqrt of a negative number, -1", "17+2: sqrt of a negative number, -2"), r.errors());
    }

    @Test
    void computedNumbersAreQuotedAsTheShortestTextThatReadsBack() {
        assertEquals("0.30000000000000004", Value.format(0.1 + 0.2));
        assertEquals("2", Value.format(2.0));
        assertEquals("-0.5", Value.format(-0.5));
        assertEquals("1e-7", Value.format(1e-7));
        assertEquals("1.5e+300", Value.format(1.5e300));
        assertEquals("0", Value.format(-0.0));
        for (double d : new double[] {Math.PI, 1 / 3.0, 1e-300, 123456789.125, -7e22}) {
            assertEquals(d, Double.parseDouble(Value.format(d)), 0.0);
            assertTrue(Value.format(d).length() <= 24, Value.format(d));
        }
    }
}
