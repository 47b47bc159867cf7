package raytracer.lang;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.antlr.v4.runtime.ParserRuleContext;
import org.antlr.v4.runtime.Token;
import org.antlr.v4.runtime.tree.ErrorNode;
import org.antlr.v4.runtime.tree.ParseTree;
import raytracer.scene.Frame;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.Light;
import raytracer.shading.Material;

/**
 * Builds a {@link Scene} from the parse tree, collecting every error on the way. Each statement
 * is looked up in {@link StatementKinds} by its keyword (and sub-kind), its block is read into
 * {@link Fields}, and its kind builds the value: an object or a light is added to the scene, a
 * material is kept under its name, a setting is applied. The model's constructors validate too;
 * the kinds check first so as to point at the offending token, and turn any
 * {@link IllegalArgumentException} the constructors still throw into an error at the statement. A
 * statement that has a syntax error is not built (its semantic errors would only repeat the syntax
 * error). One per parse; not thread-safe.
 *
 * <p>Nothing here names a statement: a new statement is a new {@link StatementKind}.
 */
final class SceneBuilder implements Fields.MaterialSource, ObjectKind.Definitions {

    private final ErrorLog log;
    private final ValueBuilder values;
    /** Where the files the scene names (meshes) are read from. */
    private final SceneFiles files;
    /**
     * The frame the scene is built for: the input from which the language's frame number and
     * clock are to be read ({@link Frame#number()}, {@link Frame#clock()}).
     */
    private final Frame frame;

    private final SceneSettings settings = new SceneSettings();
    private final List<Light> lights = new ArrayList<>();
    private final List<SceneObject> objects = new ArrayList<>();

    /** Setting statements, by keyword: where the first one is. */
    private final Map<String, Token> singletons = new HashMap<>();
    /** Materials defined so far; a null value is a material whose definition had errors. */
    private final Map<String, Material> materials = new LinkedHashMap<>();
    private final Map<String, Token> materialNames = new HashMap<>();
    /** Every material definition in the file, for the message about a use before the definition. */
    private final Map<String, Token> allMaterialNames = new HashMap<>();
    /** Groups defined so far ({@link DefinitionKind}); a null value is a definition that had errors. */
    private final Map<String, SceneObject> groups = new LinkedHashMap<>();
    private final Map<String, Token> groupNames = new HashMap<>();
    /** Every group definition in the file, for the message about a use before the definition. */
    private final Map<String, Token> allGroupNames = new HashMap<>();

    SceneBuilder(ErrorLog log, SceneFiles files, Frame frame) {
        this.log = log;
        this.values = new ValueBuilder(log);
        this.files = files;
        this.frame = frame;
    }

    /** The frame being built. */
    Frame frame() {
        return frame;
    }

    /** The scene, or null when any error (syntax or semantic) has been found in the file. */
    Scene build(SceneLanguageParser.SceneContext tree) {
        List<ParserRuleContext> statements = new ArrayList<>();
        for (ParseTree child : tree.children) {
            if (child instanceof ParserRuleContext s) {
                statements.add(s);
            }
        }
        for (ParserRuleContext s : statements) {
            Token name = materialName(s);
            if (name != null) {
                allMaterialNames.putIfAbsent(name.getText(), name);
            }
            Token group = groupName(s);
            if (group != null) {
                allGroupNames.putIfAbsent(group.getText(), group);
            }
        }
        for (ParserRuleContext s : statements) {
            if (intact(s)) {
                statement(s);
            } else if (materialName(s) != null) {
                // Its syntax error is reported; uses of the name should not add "unknown material".
                materials.putIfAbsent(materialName(s).getText(), null);
            } else if (groupName(s) != null) {
                groups.putIfAbsent(groupName(s).getText(), null);
            }
        }
        if (!log.isEmpty()) {
            return null;
        }
        return new Scene(settings.renderSettings(), settings.camera(), settings.ambient(), settings.background(),
                lights, objects);
    }

    /** The name of a group definition ({@link DefinitionKind}), or null for any other statement. */
    private static Token groupName(ParserRuleContext s) {
        return s instanceof SceneLanguageParser.NamedStatementContext n && n.name != null
                && StatementKinds.find(n.keyword.getText(), null) instanceof DefinitionKind ? n.name : null;
    }

    /** The name of a material definition, or null for any other statement. */
    private static Token materialName(ParserRuleContext s) {
        return s instanceof SceneLanguageParser.DefinitionContext d && d.name != null
                && StatementKinds.find(d.keyword.getText(), null) instanceof MaterialKind ? d.name : null;
    }

    // --------------------------------------------------------------------------- statements

    /** Builds a top-level statement and adds what it makes to the scene. */
    private void statement(ParserRuleContext s) {
        Statement st = Statement.of(s);
        StatementKind kind = kind(st);
        if (kind instanceof SettingKind setting) {
            boolean first = once(st.keyword);
            // A repeated setting is checked all the same, into settings that are thrown away.
            setting.build(fields(kind, st), first ? settings : new SceneSettings());
        } else if (kind instanceof LightKind light) {
            Light l = light.build(fields(kind, st));
            if (l != null) {
                lights.add(l);
            }
        } else if (kind instanceof MaterialKind material) {
            define(material, st);
        } else if (kind instanceof ObjectKind object) {
            SceneObject o = object(object, st);
            if (o != null) {
                // At the top level, what has no material of its own takes the default.
                objects.add(o.inheriting(Material.DEFAULT));
            }
        } else if (kind instanceof DefinitionKind definition) {
            defineGroup(definition, st);
        }
        if (kind != null && st.block != null && !(kind instanceof ObjectKind) && !(kind instanceof DefinitionKind)) {
            noChildren(kind.displayName(), st.block);
        }
    }

    /** The kind of a statement, or null (reported) when its keyword or sub-kind is unknown or missing. */
    private StatementKind kind(Statement st) {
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
        StatementKind kind = StatementKinds.find(keyword, sub);
        if (kind == null) {
            String hint = Suggestions.suggestion(sub, subKinds);
            log.at(st.name, "unknown " + keyword + " kind '" + sub + "'"
                    + (hint.isEmpty() ? " (expected " + Suggestions.list(subKinds, "or") + ")" : hint));
        }
        return kind;
    }

    /** Builds an object statement, at the top level or nested in a group. */
    private SceneObject object(ObjectKind kind, Statement st) {
        Fields f = fields(kind, st);
        return kind.build(f, context(kind, st));
    }

    /** The context of a statement: its nested objects (built here), its name, the groups defined so far. */
    private ObjectKind.Context context(StatementKind kind, Statement st) {
        List<SceneObject> children = new ArrayList<>();
        List<Token> keywords = new ArrayList<>();
        if (kind.acceptsChildren()) {
            for (SceneLanguageParser.StatementContext child : st.block.statement()) {
                SceneObject o = child(kind, child);
                if (o != null) {
                    children.add(o);
                    keywords.add(child.getStart());
                }
            }
        } else if (st.block != null) {
            noChildren(kind.displayName(), st.block);
        }
        int nested = st.block == null ? 0 : st.block.statement().size();
        return new ObjectKind.Context(files, children, keywords, st.name, this, nested);
    }

    /** {@code define NAME { ... }}: the group is kept under its name. */
    private void defineGroup(DefinitionKind kind, Statement st) {
        SceneObject group = kind.build(fields(kind, st), context(kind, st));
        if (st.name == null) {
            log.at(st.keyword, "missing " + kind.keyword() + " name: write " + kind.keyword() + " NAME { objects }");
            return;
        }
        String name = st.name.getText();
        Token first = groupNames.get(name);
        if (first != null) {
            log.at(st.name, "duplicate " + kind.keyword() + " '" + name + "' (the first is at " + ErrorLog.where(first)
                    + ")");
            return;
        }
        groupNames.put(name, st.name);
        groups.put(name, group);
    }

    @Override
    public SceneObject find(Token name) {
        String n = name.getText();
        if (groups.containsKey(n)) {
            return groups.get(n); // null when its definition had errors: already reported
        }
        Token later = allGroupNames.get(n);
        if (later != null) {
            log.at(name, "unknown object '" + n + "': it is defined later, at " + ErrorLog.where(later)
                    + "; an object must be defined before it is placed");
        } else {
            log.at(name, "unknown object '" + n + "'" + Suggestions.suggestion(n, groups.keySet()));
        }
        return null;
    }

    /** A statement nested in the block of a group {@code owner}: an object, or null (reported). */
    private SceneObject child(StatementKind owner, SceneLanguageParser.StatementContext s) {
        Statement st = Statement.of(s);
        StatementKind kind = kind(st);
        if (kind instanceof ObjectKind object) {
            return object(object, st);
        }
        if (kind != null) {
            log.at(s.getStart(), "'" + st.keyword.getText() + "' cannot be written inside " + owner.displayName()
                    + ": it is a statement of the scene's top level");
        }
        return null;
    }

    /** Reports each statement nested in the block of a statement that takes none. */
    private void noChildren(String owner, SceneLanguageParser.BlockContext block) {
        for (SceneLanguageParser.StatementContext child : block.statement()) {
            Token keyword = child.getStart();
            StatementKind kind = StatementKinds.find(keyword.getText(), null);
            log.at(keyword, kind instanceof ObjectKind
                    ? owner + " cannot contain other objects"
                    : "'" + keyword.getText() + "' cannot be written inside " + owner
                            + ": it is a statement of the scene's top level");
        }
    }

    /** {@code material NAME { ... }}: the material is kept under its name. */
    private void define(MaterialKind kind, Statement st) {
        Material m = kind.build(fields(kind, st));
        if (st.name == null) {
            log.at(st.keyword, "missing " + kind.keyword() + " name: write " + kind.keyword() + " NAME { ... }, "
                    + "or write the block inline in an object");
            return;
        }
        String name = st.name.getText();
        Token first = materialNames.get(name);
        if (first != null) {
            log.at(st.name, "duplicate material '" + name + "' (the first is defined at " + ErrorLog.where(first) + ")");
            return;
        }
        materialNames.put(name, st.name);
        materials.put(name, m);
    }

    // ---------------------------------------------------------------------------- materials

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
            log.at(name.token(), "unknown material '" + n + "'" + Suggestions.suggestion(n, materials.keySet()));
        }
        return null;
    }

    @Override
    public Material inline(Value.BlockValue block) {
        MaterialKind kind = StatementKinds.material();
        Material m = kind.build(new Fields(kind.keyword(), block.start(), block.block(), kind.fields(), values, this, log));
        noChildren(kind.keyword(), block.block());
        return m;
    }

    // ------------------------------------------------------------------------------ helpers

    /** The fields of a statement: its block's, or the one value of a value statement. */
    private Fields fields(StatementKind kind, Statement st) {
        if (st.value != null) {
            return new Fields(st.keyword, values.visit(st.value), log);
        }
        return new Fields(kind.displayName(), st.keyword, st.block, kind.fields(), values, this, log);
    }

    /** Whether this is the first statement of its kind; reports a second one. */
    private boolean once(Token keyword) {
        Token first = singletons.putIfAbsent(keyword.getText(), keyword);
        if (first != null) {
            log.at(keyword, "duplicate " + keyword.getText() + " statement: a scene has at most one (the first is at "
                    + ErrorLog.where(first) + ")");
            return false;
        }
        return true;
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
