package raytracer.lang;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.function.DoublePredicate;
import java.util.function.Function;
import java.util.function.Supplier;
import java.util.stream.Collectors;
import org.antlr.v4.runtime.ParserRuleContext;
import org.antlr.v4.runtime.Token;
import raytracer.geometry.GeometryRange;
import raytracer.math.Rgb;
import raytracer.scene.Cutoff;
import raytracer.math.Vec3;
import raytracer.shading.Material;

/**
 * The fields of one statement's block, read by name with the type and range each must have: what
 * a {@link StatementKind} builds from. Unknown and repeated fields are reported when the block is
 * read; each accessor reports what is wrong with its field at the field's value, or a missing
 * required field at the statement's keyword, and then returns {@code null}. After reading,
 * {@link #ok()} says whether every field was good. One per statement; not thread-safe.
 *
 * <p>A kind reads each field once, with its default ({@code null} makes the field required) and
 * its rule, then checks {@link #ok()} before it makes its value:
 * <pre>{@code
 * Vec3 center = f.vector("center", null, false);          // required
 * Double radius = f.number("radius", null, v -> v > 0, "must be positive");
 * Material m = f.material(ObjectKind.MATERIAL, Material.DEFAULT);
 * f.inRange("center", center);
 * if (!f.ok()) {
 *     return null;
 * }
 * }</pre>
 * A value statement ({@code ambient 0.1}) has one field, named by its keyword.
 */
public final class Fields {

    /** Reads a material written as a name or as an inline block; null (reported) if it cannot. */
    interface MaterialSource {
        Material named(Value.NameValue name);

        Material inline(Value.BlockValue block);
    }

    /** One field: its name token and its values ({@code null} for a value with a reported error). */
    private record Field(String name, Token key, List<Value> values) {
    }

    /** The words of the contribution cutoff besides a number. */
    public static final List<String> CUTOFF_WORDS = List.of("auto", "off");

    private static final String OUT_OF_RANGE = " is out of the geometry's range: coordinates and lengths must not "
            + "exceed 1e100 in magnitude";

    private final String statement;
    private final Token keyword;
    private final ErrorLog log;
    private final MaterialSource materials;
    /** The fields of no value of the statement. */
    private final List<String> flags;
    private final Map<String, Field> fields = new LinkedHashMap<>();
    /** Fields suggested for misspelt ones: if absent, they are not reported again as missing. */
    private final Set<String> suggested = new HashSet<>();
    private boolean failed;

    /** Evaluates the values of fields, in the scope of the block. */
    interface FieldValues {
        /** The value written at {@code value}, or null (reported). */
        Value value(SceneLanguageParser.ValueContext value);

        /** The value of the expression {@code e} (a field's value after its first), or null (reported). */
        Value expr(SceneLanguageParser.ExprContext e);

        /** The value of a name after {@code material}: a variable's value, or the name of a material. */
        Value name(Token name);

        /** Whether a word is the name of a value (a variable or a material) where the block is. */
        boolean isValueName(String word);

        /** The value of {@code operand} with the sign {@code sign} before it, written from {@code sign}: {@code -2}. */
        Value signed(Token sign, SceneLanguageParser.ExprContext operand);
    }

    /** A field as written: its name and the values that follow it. */
    private record Written(Token key, List<Value> values) {
    }

    /**
     * The fields of a block.
     *
     * @param statement the statement's name, for messages ("sphere")
     * @param keyword   where a missing field is reported
     * @param allowed   the field names this statement accepts, in the order messages list them
     * @param flags     the fields of no value this statement accepts ({@code open})
     */
    Fields(String statement, Token keyword, SceneLanguageParser.BlockContext block, List<String> allowed,
           List<String> flags, FieldValues values, MaterialSource materials, ErrorLog log) {
        this.statement = statement;
        this.keyword = keyword;
        this.log = log;
        this.materials = materials;
        this.flags = flags;
        List<String> names = allowed;
        if (!allowed.containsAll(flags)) { // a statement lists its flags among its fields, a test may not
            names = new ArrayList<>(allowed);
            for (String flag : flags) {
                if (!names.contains(flag)) {
                    names.add(flag);
                }
            }
        }
        List<Written> written = new ArrayList<>();
        for (SceneLanguageParser.FieldContext v : block.field()) {
            // The values: the first (an expression or a block), then the expressions after it.
            SceneLanguageParser.ValueContext first = v.value();
            int count = (first != null ? 1 : 0) + v.more.size();
            Written current = new Written(v.key, new ArrayList<>(count));
            written.add(current);
            for (int i = 0; i < count; i++) {
                ParserRuleContext item = first == null ? v.more.get(i) : i == 0 ? first : v.more.get(i - 1);
                SceneLanguageParser.ExprContext e = item instanceof SceneLanguageParser.ExprValueContext x
                        ? x.expr() : item instanceof SceneLanguageParser.ExprContext x ? x : null;
                // Values are written side by side: a word among them that names no value is the
                // next field's name (a misspelt one, as `radiu` in `radius 1 radiu 2`).
                if (i > 0 && e instanceof SceneLanguageParser.NameExprContext name
                        && !values.isValueName(name.name.getText())) {
                    current = new Written(name.name, new ArrayList<>());
                    written.add(current);
                    continue;
                }
                if (i > 0 && e instanceof SceneLanguageParser.AddExprContext add
                        && add.left instanceof SceneLanguageParser.NameExprContext name
                        && !values.isValueName(name.name.getText())) {
                    current = new Written(name.name, new ArrayList<>());
                    written.add(current);
                    if (names.contains(name.name.getText())) {
                        current.values().add(values.signed(add.op, add.right));
                    }
                    continue;
                }
                if (names.contains(current.key().getText())) {
                    // After `material`, a word is a material's name (or a value that holds one).
                    boolean namesMaterial = current.key().getType() == SceneLanguageParser.FIELD_KEYWORD;
                    current.values().add(namesMaterial && e instanceof SceneLanguageParser.NameExprContext name
                            ? values.name(name.name)
                            : item instanceof SceneLanguageParser.ValueContext value ? values.value(value)
                            : values.expr(e));
                }
            }
        }
        for (Written w : written) {
            Token key = w.key();
            List<Value> vs = w.values();
            String name = key.getText();
            if (!names.contains(name)) {
                String closest = Suggestions.closest(name, names);
                String hint = closest == null ? "" : " (did you mean '" + closest + "'?)";
                if (closest != null) {
                    suggested.add(closest);
                } else {
                    hint = " (" + (names.size() == 1 ? "its field is " : "its fields are ")
                            + Suggestions.list(names, "and") + ")";
                }
                error(key, "unknown field '" + name + "' in " + statement + hint);
                continue;
            }
            Field first = fields.get(name);
            if (first != null) {
                error(key, "duplicate field '" + name + "' in " + statement + " (the first is at "
                        + log.where(first.key(), key) + ")");
                continue;
            }
            fields.put(name, new Field(name, key, vs));
        }
    }

    /** The one field of a value statement ({@code ambient 0.1}), named by its keyword. */
    Fields(Token keyword, Value value, ErrorLog log) {
        this.statement = keyword.getText();
        this.keyword = keyword;
        this.log = log;
        this.materials = null;
        this.flags = List.of();
        List<Value> vs = new ArrayList<>();
        vs.add(value);
        fields.put(statement, new Field(statement, keyword, vs));
    }

    /** Whether no error was found in the block or in any field read so far. */
    public boolean ok() {
        return !failed;
    }

    /** Whether the block has the field. */
    public boolean has(String name) {
        return fields.containsKey(name);
    }

    /**
     * Whether the block has the flag {@code name}, a field written without a value
     * ({@code cylinder { ... open }}); the statement must list it in {@link StatementKind#flags()}. A
     * value after a flag is a syntax error, reported when the file is parsed.
     */
    public boolean flag(String name) {
        if (!flags.contains(name)) {
            throw new IllegalArgumentException(name + " is not a flag of " + statement);
        }
        return fields.containsKey(name);
    }

    /** The statement keyword. */
    Token keyword() {
        return keyword;
    }

    /** Reports an error under a field's name; the field must be present. */
    public void errorAtKey(String name, String message) {
        error(fields.get(name).key(), message);
    }

    /** Reports an error under a field's value (its first value); the field must be present. */
    public void errorAtValue(String name, String message) {
        Field f = fields.get(name);
        Value v = f.values().isEmpty() ? null : f.values().get(0);
        if (v == null) {
            error(f.key(), message);
        } else {
            failed = true;
            log.at(v.span(), message);
        }
    }

    /** Reports an error at the statement keyword. */
    public void errorAtKeyword(String message) {
        error(keyword, message);
    }

    /** " is out of the geometry's range: ..." after the name of a field, for the error of a coordinate or length beyond 1e100. */
    public static String outOfRange(String name) {
        return name + OUT_OF_RANGE;
    }

    /** Reports a point beyond {@link GeometryRange#MAX}, under its value; nothing when {@code v} is null. */
    public void inRange(String name, Vec3 v) {
        if (v != null && !GeometryRange.contains(v)) {
            errorAtValue(name, outOfRange(name));
        }
    }

    /** Reports a length or coordinate beyond {@link GeometryRange#MAX}, under its value; nothing when {@code v} is null. */
    public void inRange(String name, Double v) {
        if (v != null && !GeometryRange.contains(v)) {
            errorAtValue(name, outOfRange(name));
        }
    }

    /**
     * Runs a model constructor; its IllegalArgumentException becomes an error at the keyword,
     * "invalid WHAT: its message", and null.
     */
    public <T> T construct(String what, Supplier<T> constructor) {
        try {
            return constructor.get();
        } catch (IllegalArgumentException e) {
            error(keyword, "invalid " + what + ": " + e.getMessage());
            return null;
        }
    }

    /**
     * The value of a single-valued field, converted: {@code orElse} when the field is absent (a
     * null {@code orElse} makes the field required: then a "missing field" error), null when its
     * value is broken (already reported). The one place where the typed readers below look a
     * single-valued field up.
     */
    private <T> T read(String name, T orElse, Function<Value, T> convert) {
        Field f = fields.get(name);
        if (f == null) {
            return orElse != null ? orElse : missing(name);
        }
        Value v = single(f);
        return v == null ? null : convert.apply(v);
    }

    /**
     * A number field.
     *
     * @param orElse the default when the field is absent; null makes the field required
     * @param valid  the range the value must be in
     * @param rule   that range in words, after the field's name: "must be positive"
     */
    public Double number(String name, Double orElse, DoublePredicate valid, String rule) {
        return read(name, orElse, v -> {
            if (!(v instanceof Value.NumberValue n)) {
                return mismatch(name, v, "a number");
            }
            if (!valid.test(n.value())) {
                return invalid(v, name + " " + rule + ", found " + n.text());
            }
            return n.value();
        });
    }

    /**
     * The contribution cutoff: a weight in [0, 1] (0 turns it off), or the string {@code "auto"} or
     * {@code "off"}; {@code orElse} (not null) when absent.
     */
    public Cutoff cutoff(String name, Cutoff orElse) {
        return read(name, orElse, v -> {
            if (v instanceof Value.NumberValue n) {
                if (!(n.value() >= 0 && n.value() <= 1)) {
                    return invalid(v, name + " must lie in [0, 1] (0: off), found " + n.text());
                }
                return Cutoff.weight(n.value());
            }
            if (v instanceof Value.StringValue str && CUTOFF_WORDS.contains(str.value())) {
                return Cutoff.parse(str.value());
            }
            return mismatch(name, v, "a weight in [0, 1], \"auto\" or \"off\"");
        });
    }

    /** A whole-number field in {@code [min, max]}; {@code 640}, {@code 640.} and {@code 6.4e2} are all 640. */
    public Integer integer(String name, int orElse, int min, int max) {
        Field f = fields.get(name);
        if (f == null) {
            return orElse;
        }
        Double d = number(name, null, x -> true, "");
        if (d == null) {
            return null;
        }
        Value v = f.values().get(0);
        String text = ((Value.NumberValue) v).text();
        if (d != Math.rint(d)) {
            return invalid(v, name + " must be a whole number, found " + text);
        }
        if (d < min || d > max) {
            return invalid(v, name + " must lie in [" + min + ", " + max + "], found " + text);
        }
        return (int) (double) d;
    }

    /**
     * A vector field.
     *
     * @param orElse  the default when absent; null makes the field required
     * @param nonZero whether the zero vector is refused (directions and normals)
     */
    public Vec3 vector(String name, Vec3 orElse, boolean nonZero) {
        return read(name, orElse, v -> {
            if (!(v instanceof Value.VectorValue vec)) {
                return mismatch(name, v, "a vector <x, y, z>");
            }
            if (nonZero && vec.value().isZero()) {
                return invalid(v, name + " must not be the zero vector");
            }
            return vec.value();
        });
    }

    /** A required field of exactly {@code count} vectors. */
    public List<Vec3> vectors(String name, int count) {
        Field f = fields.get(name);
        if (f == null) {
            return missing(name);
        }
        if (f.values().size() != count) {
            error(f.key(), name + " takes " + count + " vectors, found " + f.values().size());
            return null;
        }
        List<Vec3> result = new ArrayList<>();
        for (Value v : f.values()) {
            if (v == null) {
                failed = true;
                return null;
            }
            if (!(v instanceof Value.VectorValue vec)) {
                return mismatch(name, v, "a vector <x, y, z>");
            }
            result.add(vec.value());
        }
        return result;
    }

    /**
     * A count along two axes: one whole number {@code N} for {@code N x N}, or a pair
     * {@code <nu, nv>}; each in {@code [min, max]}; {@code {orElse, orElse}} when absent.
     */
    public int[] counts(String name, int orElse, int min, int max) {
        return read(name, new int[] {orElse, orElse}, v -> {
            double[] c;
            if (v instanceof Value.NumberValue n) {
                c = new double[] {n.value(), n.value()};
            } else if (v instanceof Value.PairValue p) {
                c = new double[] {p.u(), p.v()};
            } else {
                return mismatch(name, v, "a whole number or a pair <nu, nv>");
            }
            for (double d : c) {
                if (d != Math.rint(d) || d < min || d > max) {
                    return invalid(v, name + " must be whole numbers in [" + min + ", " + max + "], found "
                            + text(v));
                }
            }
            return new int[] {(int) c[0], (int) c[1]};
        });
    }

    /** The text of a number or pair as messages quote it: a literal as written, a computed number as its value. */
    private static String text(Value v) {
        if (v instanceof Value.NumberValue n) {
            return n.text();
        }
        return v instanceof Value.PairValue p ? p.show() : v.description();
    }

    /** A string field; {@code orElse} when absent (null makes the field required). */
    public String string(String name, String orElse) {
        return read(name, orElse, v -> {
            if (!(v instanceof Value.StringValue str)) {
                return mismatch(name, v, "a string \"...\"");
            }
            return str.value();
        });
    }

    /**
     * A scale field: one number for a uniform scale, or a vector of one factor per axis; no factor
     * may be zero. {@code <1, 1, 1>} when absent.
     */
    public Vec3 scale(String name) {
        Field f = fields.get(name);
        if (f == null) {
            return new Vec3(1, 1, 1);
        }
        Value v = single(f);
        if (v == null) {
            return null;
        }
        Vec3 s;
        if (v instanceof Value.NumberValue n) {
            s = new Vec3(n.value(), n.value(), n.value());
        } else if (v instanceof Value.VectorValue vec) {
            s = vec.value();
        } else {
            return mismatch(name, v, "a number or a vector <x, y, z>");
        }
        if (s.x() == 0 || s.y() == 0 || s.z() == 0) {
            return invalid(v, name + " must not be zero: it would flatten the shape");
        }
        return s;
    }

    /** A colour field (a number for a grey, rgb(r, g, b) or #rrggbb), every channel in [0, 1]. */
    public Rgb color(String name, Rgb orElse) {
        return read(name, orElse, v -> {
            Rgb c = color(v, name, log);
            if (c == null) {
                failed = true;
            }
            return c;
        });
    }

    /**
     * The material field of an object, which may be left out: null when absent (the object then
     * takes the material of the group it is in, or of the instance that places it, or the default
     * {@link Material#DEFAULT} at the top level); null too when its value is bad (reported).
     */
    public Material optionalMaterial(String name) {
        return has(name) ? material(name, Material.DEFAULT) : null;
    }

    /** Reports an error at a token of the source (the keyword of a nested statement). */
    public void errorAt(Token at, String message) {
        error(at, message);
    }

    /** A material field: the name of a material defined earlier, or an inline block. */
    public Material material(String name, Material orElse) {
        return read(name, orElse, v -> {
            Material m;
            if (v instanceof Value.NameValue n) {
                m = materials.named(n);
            } else if (v instanceof Value.BlockValue b) {
                m = materials.inline(b);
            } else {
                return mismatch(name, v, "a material name or a block { ... }");
            }
            if (m == null) {
                failed = true;
            }
            return m;
        });
    }

    /**
     * A colour from any value, every channel in [0, 1], or null (reported). Used for colour fields
     * and for the statements whose value is a colour ({@code ambient}, {@code background}).
     *
     * @param what the field or statement, for messages
     */
    static Rgb color(Value v, String what, ErrorLog log) {
        if (v instanceof Value.NumberValue n) {
            if (!(n.value() >= 0 && n.value() <= 1)) {
                log.at(n.span(), what + " must lie in [0, 1], found " + n.text());
                return null;
            }
            return Rgb.gray(n.value());
        }
        if (!(v instanceof Value.ColorValue c)) {
            log.at(v.span(), what + " must be a colour (a number, rgb(r, g, b) or #rrggbb), found "
                    + v.description());
            return null;
        }
        boolean ok = true;
        for (int i = 0; i < 3; i++) {
            double x = i == 0 ? c.value().r() : i == 1 ? c.value().g() : c.value().b();
            if (!(x >= 0 && x <= 1)) {
                if (c.channels() != null) {
                    Value.NumberValue channel = c.channels().get(i);
                    log.at(channel.span(), what + " channel must lie in [0, 1], found " + channel.text());
                } else {
                    log.at(c.span(), what + " channel must lie in [0, 1], found " + Value.format(x)
                            + " (" + c.show() + ")");
                    return null; // one error for a computed colour
                }
                ok = false;
            }
        }
        return ok ? c.value() : null;
    }

    // ------------------------------------------------------------------------------ helpers

    /** The one value of a field; null (reported if need be) when it has several or its value is bad. */
    private Value single(Field f) {
        if (f.values().isEmpty()) {
            failed = true;
            log.at(f.key(), "expected a value after '" + f.name() + "'");
            return null;
        }
        if (f.values().size() != 1) {
            failed = true;
            String message = f.name() + " takes one value, found " + f.values().size();
            Value from = null, to = null;
            for (Value extra : f.values().subList(1, f.values().size())) {
                if (extra != null) {
                    from = from == null ? extra : from;
                    to = extra;
                }
            }
            if (from == null) {
                log.at(f.key(), message);
            } else {
                log.at(from.start(), to.stop(), message);
            }
            return null;
        }
        Value v = f.values().get(0);
        if (v == null) {
            failed = true;
        }
        return v;
    }

    private <T> T missing(String name) {
        if (suggested.contains(name)) {
            failed = true; // the misspelt field is already reported with this name as the suggestion
        } else {
            error(keyword, "missing field '" + name + "' in " + statement);
        }
        return null;
    }

    private <T> T mismatch(String name, Value v, String expected) {
        return invalid(v, name + " must be " + expected + ", found " + v.description());
    }

    private <T> T invalid(Value v, String message) {
        failed = true;
        log.at(v.span(), message);
        return null;
    }

    private void error(Token at, String message) {
        failed = true;
        log.at(at, message);
    }

    @Override
    public String toString() {
        return statement + fields.keySet().stream().collect(Collectors.joining(", ", " {", "}"));
    }
}
