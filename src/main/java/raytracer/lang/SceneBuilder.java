package raytracer.lang;

import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.antlr.v4.runtime.ParserRuleContext;
import org.antlr.v4.runtime.Token;
import org.antlr.v4.runtime.tree.ParseTree;
import raytracer.input.InputException;
import raytracer.input.Printable;
import raytracer.scene.Frame;
import raytracer.scene.Scene;
import raytracer.geometry.TriangleMesh;
import raytracer.scene.SceneObject;
import raytracer.shading.Light;
import raytracer.shading.Material;

/**
 * Runs a scene's program and builds its {@link Scene}, collecting every error on the way: the
 * statements in order, names ({@code let}) in lexical scopes, {@code include}d files, loops,
 * conditions and macro calls. Each statement is looked up in {@link StatementKinds} by its
 * keyword (and sub-kind), its block's values are evaluated ({@link Expressions}) into
 * {@link Fields}, and its kind builds the value: an object or a light is added to the scene (or to
 * the group whose block holds it), a material is kept under its name, a setting is applied. The
 * model's constructors validate too; the kinds check first so as to point at the offending token,
 * and turn any {@link IllegalArgumentException} the constructors still throw into an error at the
 * statement. A statement that has a syntax error is not built (its semantic errors would only
 * repeat the syntax error). The scene is made only when there is no error: never a half-built
 * scene. One per parse; not thread-safe.
 *
 * <p>Nothing here names a statement: a new statement is a new {@link StatementKind}.
 */
final class SceneBuilder implements Fields.MaterialSource, Fields.FieldValues, ObjectKind.Definitions {

    /** The most iterations of one loop. */
    static final long MAX_ITERATIONS = 10_000_000;
    /** The most loop iterations and macro calls of a whole scene. */
    static final long MAX_STEPS = 10_000_000;
    /** The most macro calls inside one another. */
    static final int MAX_CALL_DEPTH = 100;
    /** The most files included one inside another (beside the scene file). */
    static final int MAX_INCLUDE_DEPTH = 100;
    /** How the name of a file that may be included ends. */
    static final String SCENE_SUFFIX = ".scene";
    /** Decimal steps ({@code 0 .. 1 step 0.1}) reach their end within this share of a step. */
    private static final double STEP_TOLERANCE = 1e-9;

    /** The most evaluations of a whole scene: statements run and parts of values computed. */
    static final long MAX_EVALUATIONS = 1_000_000_000;
    /** The most objects of a whole scene, whatever the memory (a mesh counts its triangles). */
    static final long MAX_OBJECTS = 100_000_000;
    /**
     * The memory an object takes, for the estimate of how many fit: about what a sphere takes in
     * the scene and in the prepared render (its bounding-volume hierarchy), with a margin. A mesh
     * counts one for each triangle, which takes less.
     */
    static final long BYTES_PER_OBJECT = 512;

    /**
     * The bounds of running a scene, which keep its time and memory bounded whatever its text:
     * loop iterations and macro calls in all ({@link #MAX_STEPS}), evaluations in all
     * ({@link #MAX_EVALUATIONS}), and objects (primitives: a mesh counts its triangles) made.
     * Passing one is an error at the statement that passes it, and the scene stops being run.
     *
     * @param steps       the most loop iterations and macro calls
     * @param evaluations the most statements run and parts of values computed
     * @param objects     the most objects
     */
    record Limits(long steps, long evaluations, long objects) {

        /**
         * The limits of the program: the constants above, and as many objects as fit in the Java
         * heap at {@link #BYTES_PER_OBJECT} each (at most {@link #MAX_OBJECTS}).
         */
        static Limits standard() {
            return new Limits(MAX_STEPS, MAX_EVALUATIONS, objectsFor(Runtime.getRuntime().maxMemory()));
        }

        /** How many objects a heap of {@code maxMemory} bytes holds, a quarter of it kept for the rest. */
        static long objectsFor(long maxMemory) {
            return Math.min(MAX_OBJECTS, Math.max(1, maxMemory / 4 * 3 / BYTES_PER_OBJECT));
        }
    }

    /** Thrown to stop the build after an error that makes going on pointless (too many steps). */
    private static final class Stop extends RuntimeException {
        Stop() {
            super(null, null, false, false);
        }
    }

    /** A macro: its parameters and body, and the scope, chain and file it was defined in. */
    record Macro(String name, List<Token> params, SceneLanguageParser.BodyContext body, Scope scope, int limit,
                 Chain chain, SourceFile file) {
    }

    private final ErrorLog log;
    private final Expressions expressions;
    private final Frame frame;
    private final SceneParser.Loader loader;
    private final Limits limits;

    private final SceneSettings settings = new SceneSettings();
    private final List<Light> lights = new ArrayList<>();
    private final List<SceneObject> objects = new ArrayList<>();

    /** Setting statements, by keyword: where the first one is. */
    private final Map<String, Token> singletons = new HashMap<>();
    /** Materials defined so far; a null value is a material whose definition had errors. */
    private final Map<String, Material> materials = new LinkedHashMap<>();
    private final Map<String, Token> materialNames = new HashMap<>();
    private final Map<String, Chain> materialChains = new HashMap<>();
    /** Groups defined so far ({@link DefinitionKind}); a null value is a definition that had errors. */
    private final Map<String, SceneObject> groups = new LinkedHashMap<>();
    private final Map<String, Token> groupNames = new HashMap<>();
    private final Map<String, Chain> groupChains = new HashMap<>();
    private final Map<StatementKind, List<String>> fieldLists = new java.util.IdentityHashMap<>();
    /** The kinds of the statements run so far, by their keyword's token. */
    private final Map<Token, StatementKind> kinds = new java.util.IdentityHashMap<>();
    /** Files read by includes, by their names among the scene's files: each parsed once. */
    private final Map<String, SourceFile> included = new HashMap<>();
    /** The files being included, innermost first, by their names among the scene's files, for the cycles. */
    private final Deque<String> including = new ArrayDeque<>();
    private final Deque<String> includingNames = new ArrayDeque<>();

    // ------------------------------------------------------------------ the state of the run
    private SourceFile top;
    /** The file of the code being run: its includes and meshes resolve against its folder. */
    private SourceFile file;
    private Scope scope;
    /** The statement whose fields are being read, or null. */
    private StatementKind kind;
    /** The group whose block is being run, its objects and their keywords; null at the top level. */
    private StatementKind owner;
    private List<SceneObject> children;
    private List<Token> childKeywords;
    /** The statements run in the block of {@link #owner}, those with errors included. */
    private int nested;
    private int depth;
    private long steps;
    private long evaluations;
    private long made;

    SceneBuilder(ErrorLog log, Frame frame, SceneParser.Loader loader, Limits limits) {
        this.log = log;
        this.frame = frame;
        this.loader = loader;
        this.limits = limits;
        this.expressions = new Expressions(log, this);
        Scope root = Scope.root();
        root.define("pi", new Value.NumberValue(Math.PI, null, null), null, null);
        root.define("clock", new Value.NumberValue(frame.clock(), null, null), null, null);
        root.define("frame", new Value.NumberValue(frame.number(), null, null), null, null);
        scope = root.child();
    }

    /** The scene, or null when any error (syntax or semantic) has been found in the file. */
    Scene build(SourceFile topFile) {
        top = topFile;
        file = topFile;
        including.push(topFile.key);
        includingNames.push(topFile.name);
        log.building(true);
        try {
            for (ParseTree child : children(topFile.tree)) {
                if (child instanceof ParserRuleContext item) {
                    log.anchor(item.getStart());
                    item(item);
                }
            }
        } catch (Stop | ErrorLog.TooMany e) {
            // reported; the rest of the scene is not run
        } finally {
            log.anchor(null);
            log.building(false);
        }
        if (!log.isEmpty()) {
            return null;
        }
        return new Scene(settings.renderSettings(), settings.camera(), settings.ambient(), settings.background(),
                lights, objects);
    }

    // ------------------------------------------------------------------- what the names see

    /** The scope of the code being run. */
    Scope scope() {
        return scope;
    }

    /** The statement whose block's fields are being read, or null. */
    StatementKind kind() {
        return kind;
    }

    /** Whether a material of that name is defined (so far). */
    boolean isMaterial(String name) {
        return materials.containsKey(name);
    }

    /** The message for a name that is neither a variable nor a material. */
    String unknownName(Token name) {
        String n = name.getText();
        Token definition = file == null ? null : file.nameDefinition(n);
        if (definition != null && definition.getTokenIndex() > name.getTokenIndex()) {
            return "'" + n + "' is used before its let (at " + ErrorLog.where(definition) + "): a name is defined "
                    + "before it is used";
        }
        if (definition != null) {
            return "'" + n + "' is not defined here: its definition at " + ErrorLog.where(definition)
                    + " is local to the loop, branch or macro it is written in";
        }
        Token material = top == null ? null : top.materialDefinition(n);
        if (material == null && file != null) {
            material = file.materialDefinition(n);
        }
        if (material != null) {
            return "unknown name '" + n + "': the material " + n + " is defined later, at " + log.where(material, name)
                    + "; a material must be defined before it is used";
        }
        Set<String> known = new LinkedHashSet<>(scope.visibleNames());
        known.addAll(materials.keySet());
        return "unknown name '" + n + "'" + Suggestions.suggestion(n, known);
    }

    // ------------------------------------------------------------------------------- items

    /** The children of a node of the tree; none for a missing one, or one the parser left empty at an error. */
    private static List<ParseTree> children(ParserRuleContext node) {
        return node == null || node.children == null ? List.of() : node.children;
    }

    /** Runs one item of a file or a body: a statement, a definition, a control or an unknown statement. */
    private void item(ParserRuleContext item) {
        evaluated(item.getStart(), item.getStart());
        if (item instanceof SceneLanguageParser.ControlContext c) {
            control(c);
            return;
        }
        if (owner != null) {
            nested++;
        }
        if (file.intact(item)) {
            statement(item);
        } else if (materialName(item) != null) {
            // Its syntax error is reported; uses of the name should not add "unknown material".
            materials.putIfAbsent(materialName(item).getText(), null);
        } else if (groupName(item) != null) {
            groups.putIfAbsent(groupName(item).getText(), null); // nor "unknown object"
        }
    }

    /** Runs the items of a body in {@code inner}, a scope of its own. */
    private void body(SceneLanguageParser.BodyContext body, Scope inner) {
        Scope outer = scope;
        scope = inner;
        try {
            for (ParseTree child : children(body)) {
                if (child instanceof ParserRuleContext item) {
                    item(item);
                }
            }
        } finally {
            scope = outer;
        }
    }

    private void control(SceneLanguageParser.ControlContext c) {
        if (c instanceof SceneLanguageParser.LetControlContext let) {
            let(let);
        } else if (c instanceof SceneLanguageParser.IncludeControlContext inc) {
            if (file.intact(inc)) {
                include(inc);
            }
        } else if (c instanceof SceneLanguageParser.ForControlContext f) {
            loop(f);
        } else if (c instanceof SceneLanguageParser.IfControlContext i) {
            branch(i.ifThen());
        } else if (c instanceof SceneLanguageParser.MacroControlContext m) {
            macro(m);
        } else if (c instanceof SceneLanguageParser.CallControlContext call) {
            if (file.intact(call)) {
                call(call);
            }
        }
    }

    /** {@code let NAME = VALUE}. */
    private void let(SceneLanguageParser.LetControlContext let) {
        Token name = let.name;
        if (name == null || name.getTokenIndex() < 0) {
            return;
        }
        if (!file.intact(let)) {
            if (scope.own(name.getText()) == null) {
                scope.define(name.getText(), null, null, name); // broken: its uses say nothing more
            }
            return;
        }
        Value v = expressions.eval(let.expr());
        define(name, v, null);
    }

    /** Defines a name in the current scope, or reports why it cannot be. */
    private void define(Token name, Value value, Macro macro) {
        String n = name.getText();
        Scope.Binding same = scope.own(n);
        if (same != null) {
            log.at(name, "'" + n + "' is already defined in this scope, at " + where(same.where(), name)
                    + ": a name has one value (write another name, or define it in a loop or macro body)");
            return;
        }
        if (Functions.isFunction(n)) {
            log.at(name, "'" + n + "' is the name of a function: choose another name");
            return;
        }
        if (materials.containsKey(n)) {
            log.at(name, "'" + n + "' is the name of a material (defined at " + log.where(materialNames.get(n), name)
                    + "): choose another name");
            return;
        }
        Scope.Binding outer = scope.lookup(n);
        if (outer != null) {
            log.warn(name, name, "'" + n + "' shadows " + (outer.where() == null ? "the predefined '" + n + "'"
                    : "the '" + n + "' defined at " + where(outer.where(), name)) + ": here and in what follows, '"
                    + n + "' is this one");
        }
        scope.define(n, value, macro, name);
    }

    /** "3:5", or "materials.scene:3:5" in another file. */
    private String where(Token definition, Token from) {
        return definition == null ? "the start" : log.where(definition, from);
    }

    /** {@code for NAME in FROM .. TO [step STEP] { ... }}: inclusive, STEP 1 unless given. */
    private void loop(SceneLanguageParser.ForControlContext f) {
        if (f.exception != null || f.variable == null || f.body() == null || !file.intact(f.from) || !file.intact(f.to)
                || f.step != null && !file.intact(f.step)) {
            return;
        }
        Double from = loopNumber(f.from, "from"), to = loopNumber(f.to, "to");
        Double step = f.step == null ? Double.valueOf(1) : loopNumber(f.step, "step");
        if (from == null || to == null || step == null) {
            return;
        }
        if (step == 0) {
            log.at(f.step, "step must not be 0: the loop would never end");
            return;
        }
        double span = (to - from) / step;
        long count = span < -STEP_TOLERANCE ? 0 : span + STEP_TOLERANCE >= MAX_ITERATIONS ? MAX_ITERATIONS + 1
                : (long) Math.floor(span + STEP_TOLERANCE) + 1;
        Token end = f.step != null ? f.step.getStop() : f.to.getStop();
        if (count > MAX_ITERATIONS) {
            log.at(f.getStart(), end, "the loop runs more than " + MAX_ITERATIONS + " times ("
                    + (Double.isFinite(span) ? String.format("%.0f", Math.floor(span + STEP_TOLERANCE) + 1) : "without end")
                    + "): at most " + MAX_ITERATIONS + " iterations are allowed");
            return;
        }
        if (count == 0) {
            log.warn(f.getStart(), end, "the loop runs no time: " + Value.format(from) + " .. " + Value.format(to)
                    + " is empty with step " + Value.format(step)
                    + (step > 0 ? " (to count down, write step -1)" : ""));
            return;
        }
        Token variable = f.variable;
        String n = variable.getText();
        if (Functions.isFunction(n)) {
            log.at(variable, "'" + n + "' is the name of a function: choose another name");
            return;
        }
        Scope.Binding outer = scope.lookup(n);
        if (outer != null) {
            log.warn(variable, variable, "'" + n + "' shadows " + (outer.where() == null ? "the predefined '" + n + "'"
                    : "the '" + n + "' defined at " + where(outer.where(), variable)) + " in the loop's body");
        }
        Span at = Span.of(variable, log.chain());
        for (long k = 0; k < count; k++) {
            step(f.getStart(), end);
            double v = from + k * step;
            if (k == count - 1 && Math.abs(v - to) <= STEP_TOLERANCE * Math.abs(step)) {
                v = to; // 0 .. 1 step 0.1 ends at 1, not 0.9999999999999999
            }
            Scope inner = scope.child();
            inner.define(n, new Value.NumberValue(v, at, null), null, variable);
            log.newInstance();
            body(f.body(), inner);
        }
    }

    /** A bound or step of a loop: a number, or null (reported). */
    private Double loopNumber(SceneLanguageParser.ExprContext e, String what) {
        Value v = expressions.eval(e);
        if (v == null) {
            return null;
        }
        if (v instanceof Value.NumberValue n) {
            return n.value();
        }
        log.at(v.span(), "a loop's " + what + " must be a number, found " + v.description());
        return null;
    }

    /** Counts one loop iteration or macro call against {@link Limits#steps()}. */
    private void step(Token start, Token stop) {
        if (++steps > limits.steps()) {
            log.at(start, stop, "the scene runs more than " + limits.steps() + " loop iterations and macro calls in "
                    + "all: stopped here");
            throw new Stop();
        }
    }

    /**
     * Thrown to stop the build when the thread that runs it is interrupted (the window's check
     * of a text that has changed since).
     */
    static final class Interrupted extends RuntimeException {
        Interrupted() {
            super(null, null, false, false);
        }
    }

    /**
     * Counts one statement run or part of a value computed against {@link Limits#evaluations()};
     * every 4096 of them, stops the build if its thread has been interrupted.
     */
    void evaluated(Token start, Token stop) {
        if ((evaluations & 0xfff) == 0 && Thread.currentThread().isInterrupted()) {
            throw new Interrupted();
        }
        if (++evaluations > limits.evaluations()) {
            log.at(start, stop, "the scene runs more than " + limits.evaluations() + " statements and computations "
                    + "in all: stopped here");
            throw new Stop();
        }
    }

    /**
     * Counts {@code primitives} objects made by the statement of {@code keyword} (a mesh: its
     * triangles) against {@link Limits#objects()}.
     */
    private void made(long primitives, Token keyword) {
        made += primitives;
        if (made > limits.objects()) {
            long mb = Runtime.getRuntime().maxMemory() >> 20;
            log.at(keyword, "the scene makes more than " + limits.objects() + " objects (a mesh counts its triangles)"
                    + (limits.objects() < MAX_OBJECTS ? ", more than Java's memory of " + mb + " MB holds with their "
                    + "render: give it more, e.g. java -Xmx8g -jar ..." : ": stopped here"));
            throw new Stop();
        }
    }

    /** {@code if CONDITION { ... } else ...}. */
    private void branch(SceneLanguageParser.IfThenContext i) {
        if (i == null || i.exception != null || i.condition() == null || !file.intact(i.condition()) || i.then == null) {
            return;
        }
        Boolean yes = expressions.condition(i.condition());
        if (yes == null) {
            return;
        }
        if (yes) {
            body(i.then, scope.child());
        } else if (i.otherwise != null) {
            body(i.otherwise, scope.child());
        } else if (i.elseIf != null) {
            branch(i.elseIf);
        }
    }

    /** {@code macro NAME(PARAMS) { ... }}: defined here, run at each call. */
    private void macro(SceneLanguageParser.MacroControlContext m) {
        Token name = m.name;
        if (name == null || name.getTokenIndex() < 0) {
            return;
        }
        if (m.exception != null || m.body() == null || !file.intact(m.body()) && m.body().exception != null) {
            if (scope.own(name.getText()) == null) {
                scope.define(name.getText(), null, null, name); // broken: its calls say nothing more
            }
            return;
        }
        Set<String> seen = new LinkedHashSet<>();
        for (Token p : m.params) {
            if (!seen.add(p.getText())) {
                log.at(p, "duplicate parameter '" + p.getText() + "' of macro " + name.getText());
                return;
            }
        }
        // The macro sees itself (it may call itself) and what was defined before it.
        Macro macro = new Macro(name.getText(), List.copyOf(m.params), m.body(), scope, scope.size() + 1, log.chain(), file);
        define(name, null, macro);
    }

    /** {@code NAME(ARGS)}: runs a macro's body with its parameters bound to the values. */
    private void call(SceneLanguageParser.CallControlContext c) {
        Token name = c.name;
        String n = name.getText();
        Scope.Binding b = scope.lookup(n);
        if (b == null) {
            Token later = file.nameDefinition(n);
            if (later != null && later.getTokenIndex() > name.getTokenIndex()) {
                log.at(name, "unknown macro '" + n + "': it is defined later, at " + ErrorLog.where(later)
                        + "; a macro must be defined before it is called");
            } else {
                List<String> macros = new ArrayList<>();
                for (String v : scope.visibleNames()) {
                    Scope.Binding x = scope.lookup(v);
                    if (x != null && x.macro() != null) {
                        macros.add(v);
                    }
                }
                String hint = Suggestions.suggestion(n, macros);
                if (hint.isEmpty()) {
                    hint = Suggestions.suggestion(n, StatementKinds.keywords());
                }
                log.at(name, "unknown macro '" + n + "'" + hint);
            }
            return;
        }
        if (b.macro() == null) {
            if (b.value() != null || b.where() == null) {
                log.at(name, "'" + n + "' is a value, not a macro: only a macro is called with (...)");
            }
            return; // a macro whose definition had errors
        }
        Macro m = b.macro();
        List<Value> args = new ArrayList<>();
        boolean ok = true;
        for (SceneLanguageParser.ExprContext a : c.args) {
            Value v = expressions.eval(a);
            ok &= v != null;
            args.add(v);
        }
        if (args.size() != m.params().size()) {
            List<String> params = m.params().stream().map(Token::getText).toList();
            log.at(c, "macro " + n + " takes " + m.params().size() + (m.params().size() == 1 ? " value" : " values")
                    + (params.isEmpty() ? "" : " (" + String.join(", ", params) + ")") + ", found " + args.size());
            return;
        }
        if (!ok) {
            return;
        }
        if (depth >= MAX_CALL_DEPTH) {
            log.at(c, "macro " + n + " is called more than " + MAX_CALL_DEPTH + " calls deep: a macro that calls "
                    + "itself must stop (by an if) before that");
            throw new Stop();
        }
        step(c.getStart(), c.getStop());
        StringBuilder shown = new StringBuilder();
        Scope inner = m.scope().child(m.limit());
        for (int i = 0; i < args.size(); i++) {
            Token p = m.params().get(i);
            shown.append(i == 0 ? "" : ", ").append(p.getText()).append(" = ").append(args.get(i).show());
            inner.define(p.getText(), args.get(i), null, p);
        }
        Token stop = c.getStop();
        int length = stop.getLine() == name.getLine()
                ? stop.getCharPositionInLine() + stop.getText().length() - name.getCharPositionInLine() : name.getText().length();
        SceneError.Origin origin = new SceneError.Origin(SceneError.Origin.Kind.MACRO, n, log.fileOf(name), name.getLine(),
                name.getCharPositionInLine() + 1, length, shown.toString());
        Chain before = log.chain(Chain.ofCall(origin, log.chain(), m.chain()));
        SourceFile caller = file;
        StatementKind k = kind;
        file = m.file();
        kind = null;
        depth++;
        log.newInstance();
        try {
            body(m.body(), inner);
        } finally {
            depth--;
            kind = k;
            file = caller;
            log.chain(before);
        }
    }

    /** {@code include "FILE"}: runs another file here, in this scope; its name is relative to this file. */
    private void include(SceneLanguageParser.IncludeControlContext inc) {
        Token t = inc.file;
        String text = t.getText();
        if (text.length() < 2 || !text.endsWith("\"")) {
            return; // unterminated: reported when the file was read
        }
        String name = text.substring(1, text.length() - 1);
        if (name.isEmpty()) {
            log.at(t, "include needs the name of a file");
            return;
        }
        if (!name.toLowerCase(java.util.Locale.ROOT).endsWith(SCENE_SUFFIX)) {
            // Errors quote the lines of an included file: only a scene file is read as one, so that
            // naming any other file (a password file) shows nothing of it.
            log.at(t, "include reads scene files, whose names end in " + SCENE_SUFFIX + ": \"" + Printable.cut(name, 64)
                    + "\" is not one");
            return;
        }
        String key;
        try {
            key = file.resolve(name);
        } catch (InvalidPathException e) {
            log.at(t, "invalid file name \"" + name + "\": " + e.getMessage());
            return;
        }
        String display = displayName(file.name, name);
        List<String> open = new ArrayList<>(including);
        int at = open.indexOf(key);
        if (at < 0 && including.size() > MAX_INCLUDE_DEPTH) {
            log.at(t, "files are included more than " + MAX_INCLUDE_DEPTH + " deep: an included file may include "
                    + "others, up to that depth");
            throw new Stop();
        }
        if (at >= 0) {
            List<String> names = new ArrayList<>(includingNames);
            List<String> cycle = new ArrayList<>(names.subList(0, at + 1));
            java.util.Collections.reverse(cycle);
            log.at(t, "include cycle: " + cycleText(cycle));
            return;
        }
        Token stop = inc.getStop();
        SceneError.Origin origin = new SceneError.Origin(SceneError.Origin.Kind.INCLUDE, display, log.fileOf(t),
                inc.getStart().getLine(), inc.getStart().getCharPositionInLine() + 1,
                stop.getLine() == inc.getStart().getLine() ? stop.getCharPositionInLine() + stop.getText().length()
                        - inc.getStart().getCharPositionInLine() : 7, "");
        Chain before = log.chain(log.chain().push(origin));
        try {
            SourceFile source = included.get(key);
            if (source == null) {
                try {
                    source = loader.load(key, display);
                } catch (InputException | InvalidPathException e) {
                    log.chain(before);
                    log.at(t, "cannot read the included file \"" + name + "\": " + e.getMessage());
                    return;
                }
                included.put(key, source);
            }
            SourceFile outer = file;
            file = source;
            including.push(key);
            includingNames.push(display);
            try {
                if (source.tree != null) {
                    for (ParseTree child : children(source.tree)) {
                        if (child instanceof ParserRuleContext item) {
                            item(item);
                        }
                    }
                }
            } finally {
                including.pop();
                includingNames.pop();
                file = outer;
            }
        } finally {
            log.chain(before);
        }
    }

    /** "a.scene includes b.scene, which includes a.scene" for the files of a cycle, the first repeated at the end. */
    private static String cycleText(List<String> files) {
        if (files.size() == 1) {
            return files.get(0) + " includes itself";
        }
        StringBuilder sb = new StringBuilder(files.get(0)).append(" includes ").append(files.get(1));
        for (int i = 2; i < files.size(); i++) {
            sb.append(", which includes ").append(files.get(i));
        }
        return sb.append(", which includes ").append(files.get(0)).toString();
    }

    /** The name errors give a file included as {@code name} from the file errors call {@code from}. */
    static String displayName(String from, String name) {
        try {
            Path p = Path.of(name);
            if (p.isAbsolute()) {
                return p.normalize().toString();
            }
            Path parent = Path.of(from).getParent();
            return (parent == null ? p : parent.resolve(p)).normalize().toString();
        } catch (InvalidPathException e) {
            return name;
        }
    }

    /** The name of a group definition ({@link DefinitionKind}), or null for any other statement. */
    static Token groupName(ParserRuleContext s) {
        return s instanceof SceneLanguageParser.NamedStatementContext n && n.name != null
                && StatementKinds.find(n.keyword.getText(), null) instanceof DefinitionKind ? n.name : null;
    }

    /** The name of a material definition, or null for any other statement. */
    private static Token materialName(ParserRuleContext s) {
        return s instanceof SceneLanguageParser.DefinitionContext d && d.name != null
                && StatementKinds.find(d.keyword.getText(), null) instanceof MaterialKind ? d.name : null;
    }

    // --------------------------------------------------------------------------- statements

    /** Builds a statement and adds what it makes to the scene, or to the group being built. */
    private void statement(ParserRuleContext s) {
        Statement st = Statement.of(s);
        StatementKind k = kind(st);
        if (owner != null) {
            if (k instanceof ObjectKind object) {
                SceneObject o = object(object, st);
                if (o != null) {
                    children.add(o);
                    childKeywords.add(st.keyword);
                }
            } else if (k != null) {
                log.at(s.getStart(), "'" + st.keyword.getText() + "' cannot be written inside " + owner.displayName()
                        + ": it is a statement of the scene's top level");
            }
            return;
        }
        if (k instanceof SettingKind setting) {
            boolean first = once(st.keyword);
            // A repeated setting is checked all the same, into settings that are thrown away.
            setting.build(fields(k, st), first ? settings : new SceneSettings());
        } else if (k instanceof LightKind light) {
            Light l = light.build(fields(k, st));
            if (l != null) {
                lights.add(l);
            }
        } else if (k instanceof MaterialKind material) {
            define(material, st);
        } else if (k instanceof ObjectKind object) {
            SceneObject o = object(object, st);
            if (o != null) {
                // At the top level, what has no material of its own takes the default.
                objects.add(o.inheriting(Material.DEFAULT));
            }
        } else if (k instanceof DefinitionKind definition) {
            defineGroup(definition, st);
        }
        if (k != null && st.block != null && !(k instanceof ObjectKind) && !(k instanceof DefinitionKind)) {
            noChildren(k.displayName(), st.block);
        }
    }

    /** The kind of a statement, or null (reported) when its keyword or sub-kind is unknown or missing. */
    private StatementKind kind(Statement st) {
        StatementKind known = kinds.get(st.keyword);
        if (known != null) {
            return known; // a statement run again (in a loop, a macro)
        }
        StatementKind k = findKind(st);
        if (k != null) {
            kinds.put(st.keyword, k);
        }
        return k;
    }

    private StatementKind findKind(Statement st) {
        String keyword = st.keyword.getText();
        if (!StatementKinds.isKeyword(keyword)) {
            log.at(st.keyword, "unknown statement '" + keyword + "'" + Suggestions.suggestion(keyword,
                    StatementKinds.keywords()));
            return null;
        }
        List<String> subKinds = StatementKinds.subKinds(keyword);
        if (subKinds.isEmpty()) {
            return StatementKinds.find(keyword, null);
        }
        if (st.name == null) {
            log.at(st.keyword, "missing " + keyword + " kind: write " + keyword + " " + subKinds.get(0) + " { ... }");
            return null;
        }
        String sub = st.name.getText();
        StatementKind found = StatementKinds.find(keyword, sub);
        if (found == null) {
            String hint = Suggestions.suggestion(sub, subKinds);
            log.at(st.name, "unknown " + keyword + " kind '" + sub + "'"
                    + (hint.isEmpty() ? " (expected " + Suggestions.list(subKinds, "or") + ")" : hint));
        }
        return found;
    }

    /** Builds an object statement, at the top level or nested in a group. */
    private SceneObject object(ObjectKind k, Statement st) {
        Fields f = fields(k, st);
        SceneObject o = k.build(f, context(k, st));
        if (o != null) {
            // A mesh holds its triangles; a group's children were counted as they were made, and
            // an instance shares its definition's.
            made(o.shape() instanceof TriangleMesh m ? Math.max(1, m.triangleCount()) : 1, st.keyword);
        }
        return o;
    }

    /**
     * What a statement is built in: its nested objects (its block run here, in a scope of its
     * own, for a statement that takes them), its name, and the groups defined so far.
     */
    private ObjectKind.Context context(StatementKind k, Statement st) {
        List<SceneObject> kids = new ArrayList<>();
        List<Token> keywords = new ArrayList<>();
        int written = 0;
        if (k.acceptsChildren()) {
            StatementKind outerOwner = owner;
            List<SceneObject> outerChildren = children;
            List<Token> outerKeywords = childKeywords;
            int outerNested = nested;
            Scope outerScope = scope;
            StatementKind outerKind = kind;
            owner = k;
            children = kids;
            childKeywords = keywords;
            nested = 0;
            scope = scope.child();
            kind = null;
            try {
                for (ParseTree child : children(st.block)) {
                    if (child instanceof SceneLanguageParser.StatementContext || child instanceof SceneLanguageParser.ControlContext) {
                        item((ParserRuleContext) child);
                    }
                }
            } finally {
                written = nested;
                owner = outerOwner;
                children = outerChildren;
                childKeywords = outerKeywords;
                nested = outerNested;
                scope = outerScope;
                kind = outerKind;
            }
        } else if (st.block != null) {
            noChildren(k.displayName(), st.block);
        }
        return new ObjectKind.Context(file.files, kids, keywords, st.name, this, written);
    }

    /** {@code define NAME { ... }}: the group is kept under its name. */
    private void defineGroup(DefinitionKind k, Statement st) {
        SceneObject group = k.build(fields(k, st), context(k, st));
        if (st.name == null) {
            log.at(st.keyword, "missing " + k.keyword() + " name: write " + k.keyword() + " NAME { objects }");
            return;
        }
        String name = st.name.getText();
        Token first = groupNames.get(name);
        if (first != null) {
            Chain firstChain = groupChains.get(name);
            String how = "";
            if (firstChain != log.chain() && !firstChain.isEmpty()) {
                how = ", " + firstChain.toList().get(0).describe();
            } else if (first == st.name) {
                how = ", by an earlier run of this code";
            }
            log.at(st.name, "duplicate " + k.keyword() + " '" + name + "' (the first is at " + log.where(first, st.name)
                    + how + ")");
            return;
        }
        groupNames.put(name, st.name);
        groupChains.put(name, log.chain());
        groups.put(name, group);
    }

    @Override
    public SceneObject find(Token name) {
        String n = name.getText();
        if (groups.containsKey(n)) {
            return groups.get(n); // null when its definition had errors: already reported
        }
        Token later = top.groupDefinition(n);
        if (later == null) {
            later = file.groupDefinition(n);
        }
        if (later != null) {
            log.at(name, "unknown object '" + n + "': it is defined later, at " + log.where(later, name)
                    + "; an object must be defined before it is placed");
        } else {
            log.at(name, "unknown object '" + n + "'" + Suggestions.suggestion(n, groups.keySet()));
        }
        return null;
    }

    /** Reports each statement nested in the block of a statement that takes none. */
    private void noChildren(String ownerName, SceneLanguageParser.BlockContext block) {
        for (SceneLanguageParser.StatementContext child : block.statement()) {
            Token keyword = child.getStart();
            StatementKind k = StatementKinds.find(keyword.getText(), null);
            log.at(keyword, k instanceof ObjectKind
                    ? ownerName + " cannot contain other objects"
                    : "'" + keyword.getText() + "' cannot be written inside " + ownerName
                            + ": it is a statement of the scene's top level");
        }
    }

    /** {@code material NAME { ... }}: the material is kept under its name. */
    private void define(MaterialKind k, Statement st) {
        Material m = k.build(fields(k, st));
        if (st.name == null) {
            log.at(st.keyword, "missing " + k.keyword() + " name: write " + k.keyword() + " NAME { ... }, "
                    + "or write the block inline in an object");
            return;
        }
        String name = st.name.getText();
        Token first = materialNames.get(name);
        if (first != null) {
            Chain firstChain = materialChains.get(name);
            String how = "";
            if (firstChain != log.chain() && !firstChain.isEmpty()) {
                how = ", " + firstChain.toList().get(0).describe();
            } else if (first == st.name) {
                how = ", by an earlier run of this code";
            }
            log.at(st.name, "duplicate material '" + name + "' (the first is defined at " + log.where(first, st.name) + how
                    + ")");
            return;
        }
        Scope.Binding variable = scope.lookup(name);
        if (variable != null && variable.where() != null) {
            log.at(st.name, "'" + name + "' is the name of a value (defined at " + where(variable.where(), st.name)
                    + "): a material needs another name");
            return;
        }
        materialNames.put(name, st.name);
        materialChains.put(name, log.chain());
        materials.put(name, m);
    }

    // ---------------------------------------------------------------------------- materials

    @Override
    public Material named(Value.NameValue name) {
        String n = name.name();
        if (materials.containsKey(n)) {
            return materials.get(n); // null when its definition had errors: already reported
        }
        Token later = top.materialDefinition(n);
        if (later == null) {
            later = file.materialDefinition(n);
        }
        if (later != null) {
            log.at(name.span(), "unknown material '" + n + "': it is defined later, at " + log.where(later, name.token())
                    + "; a material must be defined before it is used");
        } else {
            log.at(name.span(), "unknown material '" + n + "'" + Suggestions.suggestion(n, materials.keySet()));
        }
        return null;
    }

    @Override
    public Material inline(Value.BlockValue block) {
        MaterialKind k = StatementKinds.material();
        Scope outer = scope;
        StatementKind outerKind = kind;
        Chain outerChain = log.chain(block.span().chain());
        scope = block.scope();
        kind = k;
        try {
            Material m = k.build(new Fields(k.keyword(), block.start(), block.block(), k.fields(), k.flags(), this,
                    this, log));
            noChildren(k.keyword(), block.block());
            return m;
        } finally {
            scope = outer;
            kind = outerKind;
            log.chain(outerChain);
        }
    }

    // ------------------------------------------------------------------------ field values

    @Override
    public Value value(SceneLanguageParser.ValueContext value) {
        if (value instanceof SceneLanguageParser.BlockValueContext b) {
            return new Value.BlockValue(b.block(), Span.of(b, log.chain()), scope);
        }
        return expressions.eval(((SceneLanguageParser.ExprValueContext) value).expr());
    }

    @Override
    public Value expr(SceneLanguageParser.ExprContext e) {
        return expressions.eval(e);
    }

    @Override
    public Value name(Token name) {
        Span s = Span.of(name, log.chain());
        Scope.Binding b = scope.lookup(name.getText());
        if (b == null || b.macro() != null) {
            return new Value.NameValue(name.getText(), s);
        }
        Value v = b.value();
        if (v == null) {
            return null;
        }
        return Expressions.withSpan(v, s, true);
    }

    @Override
    public boolean isValueName(String word) {
        Scope.Binding b = scope.lookup(word);
        return b != null && b.macro() == null || materials.containsKey(word);
    }

    @Override
    public Value signed(Token sign, SceneLanguageParser.ExprContext operand) {
        Value v = expressions.eval(operand);
        if (v == null) {
            return null;
        }
        Span s = new Span(sign, operand.getStop(), log.chain());
        boolean minus = sign.getType() == SceneLanguageLexer.MINUS;
        if (v instanceof Value.NumberValue n) {
            double x = minus ? -n.value() : n.value();
            return new Value.NumberValue(x, s, operand instanceof SceneLanguageParser.NumberExprContext ? s : null);
        }
        if (v instanceof Value.VectorValue x) {
            return new Value.VectorValue(minus ? x.value().negate() : x.value(), s);
        }
        if (v instanceof Value.ColorValue c) {
            return new Value.ColorValue(minus ? c.value().times(-1) : c.value(), s, null);
        }
        log.at(s, "cannot " + (minus ? "negate " : "take + of ") + v.description()
                + ": a sign goes before a number, a vector or a colour");
        return null;
    }

    // ------------------------------------------------------------------------------ helpers

    /** The fields of a statement: its block's, or the one value of a value statement. */
    private Fields fields(StatementKind k, Statement st) {
        StatementKind outer = kind;
        kind = k;
        try {
            if (st.value != null) {
                return new Fields(st.keyword, value(st.value), log);
            }
            return new Fields(k.displayName(), st.keyword, st.block, fieldsOf(k), k.flags(), this, this, log);
        } finally {
            kind = outer;
        }
    }

    /** The fields of a kind, asked once per kind (a kind may make its list at each call). */
    private List<String> fieldsOf(StatementKind k) {
        return fieldLists.computeIfAbsent(k, StatementKind::fields);
    }

    /** Whether this is the first statement of its kind; reports a second one. */
    private boolean once(Token keyword) {
        Token first = singletons.putIfAbsent(keyword.getText(), keyword);
        if (first != null) {
            String how = first == keyword ? ", by an earlier run of this code" : "";
            log.at(keyword, "duplicate " + keyword.getText() + " statement: a scene has at most one (the first is at "
                    + log.where(first, keyword) + how + ")");
            return false;
        }
        return true;
    }

    /**
     * The parts of a statement, whatever its form: the keyword, the name after it (or null), and
     * its block or its value (one of them null).
     */
    private record Statement(Token keyword, Token name, SceneLanguageParser.BlockContext block,
                             SceneLanguageParser.ValueContext value) {

        /** The parts of a statement, a definition or an unknown statement (of which only the keyword). */
        static Statement of(ParserRuleContext s) {
            if (s instanceof SceneLanguageParser.ValueStatementContext v) {
                return new Statement(v.keyword, null, null, v.value());
            }
            if (s instanceof SceneLanguageParser.NamedStatementContext n) {
                return new Statement(n.keyword, n.name, n.block(), null);
            }
            if (s instanceof SceneLanguageParser.BlockStatementContext b) {
                return new Statement(b.keyword, null, b.block(), null);
            }
            if (s instanceof SceneLanguageParser.DefinitionContext d) {
                return new Statement(d.keyword, d.name, d.block(), null);
            }
            return new Statement(s.getStart(), null, null, null);
        }
    }
}
