package raytracer.lang;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * The functions of the scene language ({@code sin(30)}, {@code dot(a, b)}...) and its predefined
 * names ({@code pi}, {@code clock}, {@code frame}). Angles are in degrees, as everywhere in the
 * language: {@code sin(90)} is 1, {@code atan2(1, 1)} is 45; {@code radians} and {@code degrees}
 * convert. The trigonometric functions are exact at the angles people write (multiples of 30 and
 * 45 degrees give 0, 0.5, 1... exactly, not 1.2e-16). Stateless; thread-safe.
 */
public final class Functions {

    /**
     * A function: its name, its parameters as the messages name them, and whether it takes any
     * number (at least two) of them.
     */
    record Function(String name, List<String> params, boolean variadic) {
        String signature() {
            return name + "(" + String.join(", ", params) + (variadic ? ", ..." : "") + ")";
        }
    }

    private static final Map<String, Function> ALL = new LinkedHashMap<>();

    static {
        for (String f : List.of("sin", "cos", "tan")) {
            add(f, false, "degrees");
        }
        for (String f : List.of("asin", "acos", "atan", "sqrt", "exp", "log", "abs", "floor", "ceil", "round",
                "radians", "degrees")) {
            add(f, false, "x");
        }
        add("atan2", false, "y", "x");
        add("pow", false, "x", "y");
        add("min", true, "a", "b");
        add("max", true, "a", "b");
        add("clamp", false, "x", "low", "high");
        add("mod", false, "a", "b");
        add("dot", false, "v", "w");
        add("cross", false, "v", "w");
        add("length", false, "v");
        add("normalize", false, "v");
    }

    /** The predefined names: {@code pi}, and the animation's {@code clock} and {@code frame}. */
    static final List<String> CONSTANTS = List.of("pi", "clock", "frame");

    private static final Set<String> NAMES = Set.copyOf(ALL.keySet());

    private Functions() {
    }

    private static void add(String name, boolean variadic, String... params) {
        ALL.put(name, new Function(name, List.of(params), variadic));
    }

    /** Whether a word is the name of a function. */
    public static boolean isFunction(String word) {
        return NAMES.contains(word);
    }

    /** The names of the functions, in the order the documentation lists them. */
    public static List<String> names() {
        return List.copyOf(ALL.keySet());
    }

    static Function find(String name) {
        return ALL.get(name);
    }

    // ------------------------------------------------------------------- trigonometry in degrees

    /** The sine of an angle in degrees; exact at multiples of 30 and 90 degrees. */
    static double sin(double degrees) {
        if (!Double.isFinite(degrees)) {
            return Double.NaN;
        }
        double r = degrees % 360; // exact
        if (r < 0) {
            r += 360;
        }
        int quadrant = (int) (r / 90);
        double t = r - 90 * quadrant; // exact: within a factor of two of r or smaller than 90
        switch (quadrant) {
            case 0: return sinFirst(t);
            case 1: return cosFirst(t);
            case 2: return -sinFirst(t);
            default: return -cosFirst(t);
        }
    }

    /** The cosine of an angle in degrees; exact at multiples of 60 and 90 degrees. */
    static double cos(double degrees) {
        if (!Double.isFinite(degrees)) {
            return Double.NaN;
        }
        double r = degrees % 360;
        if (r < 0) {
            r += 360;
        }
        int quadrant = (int) (r / 90);
        double t = r - 90 * quadrant;
        switch (quadrant) {
            case 0: return cosFirst(t);
            case 1: return -sinFirst(t);
            case 2: return -cosFirst(t);
            default: return sinFirst(t);
        }
    }

    /** The tangent of an angle in degrees; exact at multiples of 45 degrees, infinite at 90 + 180 k. */
    static double tan(double degrees) {
        if (!Double.isFinite(degrees)) {
            return Double.NaN;
        }
        double r = degrees % 180;
        if (r < 0) {
            r += 180;
        }
        if (r == 0) {
            return 0;
        }
        if (r == 45) {
            return 1;
        }
        if (r == 90) {
            return Double.POSITIVE_INFINITY;
        }
        if (r == 135) {
            return -1;
        }
        return Math.tan(Math.toRadians(r));
    }

    private static double sinFirst(double t) {
        return t == 0 ? 0 : t == 30 ? 0.5 : Math.sin(Math.toRadians(t));
    }

    private static double cosFirst(double t) {
        return t == 0 ? 1 : t == 60 ? 0.5 : Math.cos(Math.toRadians(t));
    }

    /** The arc sine in degrees, for x in [-1, 1]; exact at 0, ±0.5, ±1. */
    static double asin(double x) {
        if (x == 0 || x == 0.5 || x == 1 || x == -0.5 || x == -1) {
            return Math.signum(x) * (Math.abs(x) == 1 ? 90 : Math.abs(x) == 0.5 ? 30 : 0) + 0.0;
        }
        return Math.toDegrees(Math.asin(x));
    }

    /** The arc cosine in degrees, for x in [-1, 1]; exact at 0, ±0.5, ±1. */
    static double acos(double x) {
        if (x == 1) {
            return 0;
        }
        if (x == -1) {
            return 180;
        }
        if (x == 0) {
            return 90;
        }
        if (x == 0.5) {
            return 60;
        }
        if (x == -0.5) {
            return 120;
        }
        return Math.toDegrees(Math.acos(x));
    }

    /** The arc tangent in degrees; exact at 0 and ±1. */
    static double atan(double x) {
        if (x == 0) {
            return 0;
        }
        if (x == 1 || x == -1) {
            return 45 * x;
        }
        return Math.toDegrees(Math.atan(x));
    }

    /** The angle of the point (x, y) in degrees, in (-180, 180]; exact on the axes and diagonals. */
    static double atan2(double y, double x) {
        if (y == 0 && x >= 0) {
            return 0;
        }
        if (y == 0) {
            return 180;
        }
        if (x == 0) {
            return y > 0 ? 90 : -90;
        }
        if (Math.abs(x) == Math.abs(y)) {
            return (x > 0 ? 45 : 135) * Math.signum(y);
        }
        return Math.toDegrees(Math.atan2(y, x));
    }

    /** {@code a - b floor(a / b)}: the remainder with the sign of {@code b} ({@code mod(-1, 3)} is 2). */
    static double mod(double a, double b) {
        double r = a % b; // exact, with the sign of a
        return r != 0 && (r < 0) != (b < 0) ? r + b : r;
    }

    /** Rounds half away from zero: {@code round(2.5)} is 3, {@code round(-2.5)} is -3. */
    static double round(double x) {
        double a = Math.abs(x);
        double r = Math.floor(a);
        if (a - r >= 0.5) { // exact: a and its floor are within a factor of two, or r is 0
            r += 1;
        }
        return Math.copySign(r, x);
    }
}
