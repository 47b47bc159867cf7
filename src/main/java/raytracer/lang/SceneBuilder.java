package raytracer.lang;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Supplier;
import org.antlr.v4.runtime.ParserRuleContext;
import org.antlr.v4.runtime.Token;
import org.antlr.v4.runtime.tree.ErrorNode;
import org.antlr.v4.runtime.tree.ParseTree;
import org.antlr.v4.runtime.tree.TerminalNode;
import raytracer.geometry.Plane;
import raytracer.geometry.Shape;
import raytracer.geometry.Sphere;
import raytracer.geometry.Triangle;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.scene.Camera;
import raytracer.scene.Cutoff;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.DirectionalLight;
import raytracer.shading.Material;

/**
 * Builds a {@link Scene} from the parse tree, one visitor method per statement, collecting every
 * error on the way. The model's constructors validate too; the builder checks first so as to
 * point at the offending token, and turns any {@link IllegalArgumentException} they still throw
 * into an error at the statement. A statement that has a syntax error is not built (its
 * semantic errors would only repeat the syntax error). One per parse; not thread-safe.
 *
 * <p>To add a statement: an alternative of {@code statement} in the grammar and a visitor method
 * here that reads its {@link Fields} and adds what it builds.
 */
final class SceneBuilder extends SceneLanguageBaseVisitor<Void> implements Fields.MaterialSource {

    static final List<String> IMAGE_FIELDS = List.of("width", "height");
    static final List<String> CAMERA_FIELDS = List.of("distance", "fov", "position", "look_at", "up");
    static final List<String> RENDER_FIELDS = List.of("depth", "samples", "adaptive", "max_samples", "cutoff");
    static final List<String> LIGHT_FIELDS = List.of("direction", "intensity");
    static final List<String> MATERIAL_FIELDS = List.of("color", "kd", "ks", "n");
    static final List<String> SPHERE_FIELDS = List.of("center", "radius", "material");
    static final List<String> PLANE_FIELDS = List.of("point", "normal", "material");
    static final List<String> TRIANGLE_FIELDS = List.of("vertices", "material");
    static final List<String> LIGHT_KINDS = List.of("directional");

    /** Material fields left out take these values: white, purely diffuse ({@link Material#DEFAULT}). */
    static final Material MATERIAL_DEFAULTS = Material.DEFAULT;

    private final ErrorLog log;
    private final ValueBuilder values;
    @SuppressWarnings("unused") // for statements that read files (meshes): relative paths resolve against it
    private final Path baseDir;

    private int width = RenderSettings.DEFAULT_WIDTH;
    private int height = RenderSettings.DEFAULT_HEIGHT;
    private int depth = RenderSettings.DEFAULT.depth();
    private int samples = RenderSettings.DEFAULT.samples();
    private double adaptive = RenderSettings.DEFAULT.adaptiveThreshold();
    private int maxSamples = RenderSettings.DEFAULT.maxSamples();
    private Cutoff cutoff = RenderSettings.DEFAULT.cutoff();
    private Camera camera = Scene.DEFAULT_CAMERA;
    private Rgb ambient = Rgb.BLACK;
    private Rgb background = Rgb.BLACK;
    private final List<DirectionalLight> lights = new ArrayList<>();
    private final List<SceneObject> objects = new ArrayList<>();

    /** Statements that may appear once, by keyword: where the first one is. */
    private final Map<String, Token> singletons = new HashMap<>();
    /** Materials defined so far; a null value is a material whose definition had errors. */
    private final Map<String, Material> materials = new LinkedHashMap<>();
    private final Map<String, Token> materialNames = new HashMap<>();
    /** Every material definition in the file, for the message about a use before the definition. */
    private final Map<String, Token> allMaterialNames = new HashMap<>();

    SceneBuilder(ErrorLog log, Path baseDir) {
        this.log = log;
        this.values = new ValueBuilder(log);
        this.baseDir = baseDir;
    }

    /** The scene, or null when any error (syntax or semantic) has been found in the file. */
    Scene build(SceneLanguageParser.SceneContext tree) {
        for (SceneLanguageParser.StatementContext s : tree.statement()) {
            if (s instanceof SceneLanguageParser.MaterialStatementContext m && m.name != null) {
                allMaterialNames.putIfAbsent(m.name.getText(), m.name);
            }
        }
        for (SceneLanguageParser.StatementContext s : tree.statement()) {
            if (intact(s)) {
                visit(s);
            } else if (s instanceof SceneLanguageParser.MaterialStatementContext m && m.name != null) {
                // Its syntax error is reported; uses of the name should not add "unknown material".
                materials.putIfAbsent(m.name.getText(), null);
            }
        }
        if (!log.isEmpty()) {
            return null;
        }
        RenderSettings settings = RenderSettings.DEFAULT.withSize(width, height).withDepth(depth)
                .withSampling(samples, adaptive, maxSamples).withCutoff(cutoff);
        return new Scene(settings, camera, ambient, background, lights, objects);
    }

    // ------------------------------------------------------------------ settings statements

    @Override
    public Void visitImageStatement(SceneLanguageParser.ImageStatementContext ctx) {
        boolean first = once(ctx.IMAGE());
        Fields f = fields(ctx.IMAGE(), ctx.body(), IMAGE_FIELDS);
        Integer w = f.integer("width", RenderSettings.DEFAULT_WIDTH, 1, RenderSettings.MAX_SIZE);
        Integer h = f.integer("height", RenderSettings.DEFAULT_HEIGHT, 1, RenderSettings.MAX_SIZE);
        if (first && f.ok()) {
            width = w;
            height = h;
        }
        return null;
    }

    @Override
    public Void visitRenderStatement(SceneLanguageParser.RenderStatementContext ctx) {
        boolean first = once(ctx.RENDER());
        Fields f = fields(ctx.RENDER(), ctx.body(), RENDER_FIELDS);
        Integer d = f.integer("depth", RenderSettings.DEFAULT.depth(), 0, RenderSettings.MAX_DEPTH);
        Integer s = f.integer("samples", RenderSettings.DEFAULT.samples(), 1, RenderSettings.MAX_SAMPLES);
        Double a = f.number("adaptive", RenderSettings.ADAPTIVE_OFF, v -> v >= 0 && v <= 1, "must lie in [0, 1] (0: off)");
        Integer m = f.integer("max_samples", RenderSettings.DEFAULT_MAX_SAMPLES, 1, RenderSettings.MAX_SAMPLES);
        Cutoff c = f.cutoff("cutoff", RenderSettings.DEFAULT_CUTOFF);
        if (f.ok() && a > 0 && m < s) {
            String message = "max_samples must be at least samples (" + s + ") with adaptive sampling, found " + m;
            if (f.has("max_samples")) {
                f.errorAtValue("max_samples", message);
            } else {
                f.errorAtKey("adaptive", message + " (the default)");
            }
        }
        if (first && f.ok()) {
            depth = d;
            samples = s;
            adaptive = a;
            maxSamples = m;
            cutoff = c;
        }
        return null;
    }

    @Override
    public Void visitCameraStatement(SceneLanguageParser.CameraStatementContext ctx) {
        boolean first = once(ctx.CAMERA());
        Fields f = fields(ctx.CAMERA(), ctx.body(), CAMERA_FIELDS);
        Double fov = f.number("fov", Scene.DEFAULT_FOV, v -> v > 0 && v < 180,
                "must lie strictly between 0 and 180 degrees");
        Camera c = f.has("position") ? generalCamera(f, fov) : referenceCamera(f, fov);
        if (first && c != null && f.ok()) {
            camera = c;
        }
        return null;
    }

    /** {@code camera { position <..> look_at <..> up <..> fov F }}. */
    private Camera generalCamera(Fields f, Double fov) {
        if (f.has("distance")) {
            f.errorAtKey("distance", "distance cannot be combined with position: distance places the reference "
                    + "camera on +z looking at the origin, position places a camera anywhere");
        }
        Vec3 position = f.vector("position", null, false);
        Vec3 lookAt = f.vector("look_at", Vec3.ZERO, false);
        Vec3 up = f.vector("up", Vec3.Y, true);
        if (position == null || lookAt == null || up == null) {
            return null;
        }
        Vec3 view = lookAt.minus(position);
        if (view.isZero()) {
            f.errorAtValue(f.has("look_at") ? "look_at" : "position",
                    "camera position and look_at coincide: the camera has no view direction");
            return null;
        }
        if (!view.isFinite()) {
            f.errorAtValue(f.has("look_at") ? "look_at" : "position",
                    "camera position and look_at are too far apart: their difference overflows");
            return null;
        }
        // The test of the Camera constructor: |forward x up| of the unit vectors.
        if (!(view.normalized().cross(up.normalized()).length() > 1e-9)) {
            if (f.has("up")) {
                f.errorAtValue("up", "up is parallel to the view direction");
            } else {
                f.errorAtValue("position", "the view direction is parallel to the default up <0, 1, 0>: "
                        + "give an up field");
            }
            return null;
        }
        if (fov == null || !f.ok()) {
            return null;
        }
        return construct(f.keyword(), "camera", () -> new Camera(position, lookAt, up, fov));
    }

    /** {@code camera { distance D fov F }}: the reference camera of the model. */
    private Camera referenceCamera(Fields f, Double fov) {
        for (String general : List.of("look_at", "up")) {
            if (f.has(general)) {
                f.errorAtKey(general, general + " needs a position: without one the camera is the reference "
                        + "camera, on +z looking at the origin");
            }
        }
        Double d = f.number("distance", Scene.DEFAULT_CAMERA_DISTANCE, v -> v > 0, "must be positive");
        if (d == null || fov == null || !f.ok()) {
            return null;
        }
        return construct(f.keyword(), "camera", () -> Camera.reference(d, fov));
    }

    @Override
    public Void visitAmbientStatement(SceneLanguageParser.AmbientStatementContext ctx) {
        boolean first = once(ctx.AMBIENT());
        Value v = values.visit(ctx.value());
        Rgb c = v == null ? null : Fields.color(v, "ambient", log);
        if (first && c != null) {
            ambient = c;
        }
        return null;
    }

    @Override
    public Void visitBackgroundStatement(SceneLanguageParser.BackgroundStatementContext ctx) {
        boolean first = once(ctx.BACKGROUND());
        Value v = values.visit(ctx.value());
        Rgb c = v == null ? null : Fields.color(v, "background", log);
        if (first && c != null) {
            background = c;
        }
        return null;
    }

    // ------------------------------------------------------------------- lights, materials

    @Override
    public Void visitLightStatement(SceneLanguageParser.LightStatementContext ctx) {
        Token keyword = ctx.LIGHT().getSymbol();
        if (ctx.kind == null) {
            log.at(keyword, "missing light kind: write light directional { ... }");
            return null;
        }
        String kind = ctx.kind.getText();
        if (!LIGHT_KINDS.contains(kind)) {
            String hint = Keywords.suggestion(kind, LIGHT_KINDS);
            log.at(ctx.kind, "unknown light kind '" + kind + "'"
                    + (hint.isEmpty() ? " (expected " + Keywords.list(LIGHT_KINDS, "or") + ")" : hint));
            return null;
        }
        Fields f = new Fields("light " + kind, keyword, ctx.body(), LIGHT_FIELDS, values, log);
        Vec3 direction = f.vector("direction", null, true);
        Rgb intensity = f.color("intensity", Rgb.WHITE);
        if (f.ok()) {
            DirectionalLight light = construct(keyword, "light", () -> new DirectionalLight(direction, intensity));
            if (light != null) {
                lights.add(light);
            }
        }
        return null;
    }

    @Override
    public Void visitMaterialStatement(SceneLanguageParser.MaterialStatementContext ctx) {
        Token keyword = ctx.MATERIAL().getSymbol();
        Material m = material(new Fields("material", keyword, ctx.body(), MATERIAL_FIELDS, values, log));
        if (ctx.name == null) {
            log.at(keyword, "missing material name: write material NAME { ... }, or write the block "
                    + "inline in an object");
            return null;
        }
        String name = ctx.name.getText();
        Token first = materialNames.get(name);
        if (first != null) {
            log.at(ctx.name, "duplicate material '" + name + "' (the first is defined at " + ErrorLog.where(first) + ")");
            return null;
        }
        materialNames.put(name, ctx.name);
        materials.put(name, m);
        return null;
    }

    /** The material of a material block; fields left out take the values of {@link #MATERIAL_DEFAULTS}. */
    private Material material(Fields f) {
        Rgb color = f.color("color", MATERIAL_DEFAULTS.color());
        Double kd = f.number("kd", MATERIAL_DEFAULTS.kd(), v -> v >= 0 && v <= 1, "must lie in [0, 1]");
        Double ks = f.number("ks", MATERIAL_DEFAULTS.ks(), v -> v >= 0 && v <= 1, "must lie in [0, 1]");
        Double n = f.number("n", MATERIAL_DEFAULTS.n(), v -> v > 0, "must be positive");
        if (!f.ok()) {
            return null;
        }
        return construct(f.keyword(), "material", () -> new Material(color, kd, ks, n));
    }

    @Override
    public Material named(Value.NameValue name) {
        String n = name.name();
        if (materials.containsKey(n)) {
            return materials.get(n); // null when its definition had errors: already reported
        }
        Token later = allMaterialNames.get(n);
        if (later != null) {
            log.at(name.token(), "unknown material '" + n + "': it is defined later, at " + ErrorLog.where(later)
                    + "; a material must be defined before it is used");
        } else {
            log.at(name.token(), "unknown material '" + n + "'" + Keywords.suggestion(n, materials.keySet()));
        }
        return null;
    }

    @Override
    public Material inline(Value.BlockValue block) {
        return material(new Fields("material", block.start(), block.body(), MATERIAL_FIELDS, values, log));
    }

    // ------------------------------------------------------------------------------ objects

    @Override
    public Void visitSphereStatement(SceneLanguageParser.SphereStatementContext ctx) {
        Fields f = fields(ctx.SPHERE(), ctx.body(), SPHERE_FIELDS);
        Vec3 center = f.vector("center", null, false);
        Double radius = f.number("radius", null, v -> v > 0, "must be positive");
        Material m = f.material("material", MATERIAL_DEFAULTS, this);
        if (f.ok()) {
            add(f, "sphere", () -> new Sphere(center, radius), m);
        }
        return null;
    }

    @Override
    public Void visitPlaneStatement(SceneLanguageParser.PlaneStatementContext ctx) {
        Fields f = fields(ctx.PLANE(), ctx.body(), PLANE_FIELDS);
        Vec3 point = f.vector("point", null, false);
        Vec3 normal = f.vector("normal", null, true);
        Material m = f.material("material", MATERIAL_DEFAULTS, this);
        if (f.ok()) {
            add(f, "plane", () -> new Plane(point, normal), m);
        }
        return null;
    }

    @Override
    public Void visitTriangleStatement(SceneLanguageParser.TriangleStatementContext ctx) {
        Fields f = fields(ctx.TRIANGLE(), ctx.body(), TRIANGLE_FIELDS);
        List<Vec3> v = f.vectors("vertices", 3);
        Material m = f.material("material", MATERIAL_DEFAULTS, this);
        if (v != null && Triangle.checkedNormal(v.get(0), v.get(1), v.get(2)) == null) {
            f.errorAtKey("vertices", "degenerate triangle: its vertices are collinear or coincide");
        }
        if (f.ok()) {
            add(f, "triangle", () -> new Triangle(v.get(0), v.get(1), v.get(2)), m);
        }
        return null;
    }

    @Override
    public Void visitUnknownStatement(SceneLanguageParser.UnknownStatementContext ctx) {
        String name = ctx.name.getText();
        log.at(ctx.name, "unknown statement '" + name + "'" + Keywords.suggestion(name, Keywords.STATEMENTS));
        return null;
    }

    // ------------------------------------------------------------------------------ helpers

    private Fields fields(TerminalNode keyword, SceneLanguageParser.BodyContext body, List<String> allowed) {
        return new Fields(keyword.getText(), keyword.getSymbol(), body, allowed, values, log);
    }

    /** Whether this is the first statement of its kind; reports a second one. */
    private boolean once(TerminalNode keyword) {
        Token t = keyword.getSymbol();
        Token first = singletons.putIfAbsent(t.getText(), t);
        if (first != null) {
            log.at(t, "duplicate " + t.getText() + " statement: a scene has at most one (the first is at "
                    + ErrorLog.where(first) + ")");
            return false;
        }
        return true;
    }

    private void add(Fields f, String kind, Supplier<Shape> shape, Material material) {
        SceneObject o = construct(f.keyword(), kind, () -> new SceneObject(kind, shape.get(), material));
        if (o != null) {
            objects.add(o);
        }
    }

    /** Runs a model constructor; its IllegalArgumentException becomes an error at {@code at}. */
    private <T> T construct(Token at, String what, Supplier<T> constructor) {
        try {
            return constructor.get();
        } catch (IllegalArgumentException e) {
            log.at(at, "invalid " + what + ": " + e.getMessage());
            return null;
        }
    }

    /** Whether a subtree parsed without a syntax error. */
    static boolean intact(ParseTree tree) {
        if (tree instanceof ErrorNode) {
            return false;
        }
        if (tree instanceof ParserRuleContext c && c.exception != null) {
            return false;
        }
        for (int i = 0; i < tree.getChildCount(); i++) {
            if (!intact(tree.getChild(i))) {
                return false;
            }
        }
        return true;
    }
}
