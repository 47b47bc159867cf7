package raytracer.lang;

import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.Collections;
import java.util.HashMap;
import java.util.IdentityHashMap;
import java.util.Map;
import java.util.Set;
import org.antlr.v4.runtime.ParserRuleContext;
import org.antlr.v4.runtime.Token;
import org.antlr.v4.runtime.tree.ErrorNode;
import org.antlr.v4.runtime.tree.ParseTree;

/**
 * One parsed file of a scene (the scene file, or a file it includes): its name as errors give it,
 * its name among the scene's files and the files it reads (relative to its own folder), its parse
 * tree, which parts of the tree have a syntax error, and where each name is first defined in it
 * (for the messages about a name used before its definition). Immutable after construction.
 */
final class SourceFile {

    /** The name errors give ({@code scenes/materials.scene}). */
    final String name;
    /**
     * Its name among the scene's files ({@link SceneFiles}): relative to the scene file's folder,
     * normalized ({@code lib/materials.scene}); the scene file's own file name for the scene file.
     */
    final String key;
    /** The files its includes and meshes name, resolved against its folder. */
    final SceneFiles files;
    /** Its parse tree; null when the text was not parsed (nested too deeply). */
    final SceneLanguageParser.SceneContext tree;
    private final Set<ParseTree> broken;
    /** The first definition in the file of each name: lets, loop variables, macros and their parameters. */
    private final Map<String, Token> names = new HashMap<>();
    /** The first definition in the file of each material, and of each group ({@code define}). */
    private final Map<String, Token> materials = new HashMap<>();
    private final Map<String, Token> groups = new HashMap<>();
    /** The folder of {@link #key} among the scene's files, or null for the scene file's folder. */
    private final Path folder;

    /**
     * @param name  the name errors give
     * @param key   its name among {@code scene}, the scene's files
     * @param scene the scene's files, by their names relative to the scene file's folder
     * @param tree  its parse tree, or null
     */
    SourceFile(String name, String key, SceneFiles scene, SceneLanguageParser.SceneContext tree) {
        this.name = name;
        this.key = key;
        this.folder = parent(key);
        this.files = folder == null ? scene : (n, limit) -> scene.read(resolve(n), limit);
        this.tree = tree;
        Set<ParseTree> b = Collections.newSetFromMap(new IdentityHashMap<>());
        if (tree != null) {
            scan(tree, b);
        }
        this.broken = b;
    }

    /**
     * The name among the scene's files of the file this one calls {@code name}: resolved against
     * this file's folder and normalized ({@code ../x.scene} from {@code lib/a.scene} is
     * {@code x.scene}); an absolute name stands for itself.
     *
     * @throws InvalidPathException if {@code name} is no valid path
     */
    String resolve(String name) {
        Path p = Path.of(name);
        return (folder == null || p.isAbsolute() ? p : folder.resolve(p)).normalize().toString();
    }

    private static Path parent(String key) {
        try {
            return Path.of(key).getParent();
        } catch (InvalidPathException e) {
            return null;
        }
    }

    /** Marks the broken nodes (a syntax error in them) and records the definitions; true if {@code t} is broken. */
    private void scan(ParseTree root, Set<ParseTree> b) {
        // Depth first, without recursion (a chain of a thousand operators is a tree as deep): a
        // node's definition is recorded on the way down, so in file order; whether it is broken is
        // known on the way up.
        java.util.ArrayDeque<Visit> stack = new java.util.ArrayDeque<>();
        stack.push(new Visit(root));
        define(root);
        while (!stack.isEmpty()) {
            Visit v = stack.peek();
            if (v.next < v.node.getChildCount()) {
                ParseTree child = v.node.getChild(v.next++);
                if (child instanceof ErrorNode) {
                    v.bad = true;
                } else {
                    define(child);
                    stack.push(new Visit(child));
                }
                continue;
            }
            stack.pop();
            if (v.bad) {
                b.add(v.node);
                if (!stack.isEmpty()) {
                    stack.peek().bad = true;
                }
            }
        }
    }

    /** A node being scanned: the next child to visit, and whether a syntax error was found in it. */
    private static final class Visit {
        final ParseTree node;
        int next;
        boolean bad;

        Visit(ParseTree node) {
            this.node = node;
            this.bad = node instanceof ParserRuleContext c && c.exception != null;
        }
    }

    /** Records the definition a node makes, if it is the first of its name in the file. */
    private void define(ParseTree t) {
        if (t instanceof SceneLanguageParser.LetControlContext let && let.name != null) {
            names.putIfAbsent(let.name.getText(), let.name);
        } else if (t instanceof SceneLanguageParser.ForControlContext f && f.variable != null) {
            names.putIfAbsent(f.variable.getText(), f.variable);
        } else if (t instanceof SceneLanguageParser.MacroControlContext m && m.name != null) {
            names.putIfAbsent(m.name.getText(), m.name);
        } else if (t instanceof SceneLanguageParser.DefinitionContext d && d.name != null
                && StatementKinds.find(d.keyword.getText(), null) instanceof MaterialKind) {
            materials.putIfAbsent(d.name.getText(), d.name);
        } else if (t instanceof ParserRuleContext c && SceneBuilder.groupName(c) != null) {
            groups.putIfAbsent(SceneBuilder.groupName(c).getText(), SceneBuilder.groupName(c));
        }
    }

    /** Whether a subtree parsed without a syntax error. */
    boolean intact(ParseTree t) {
        return !broken.contains(t);
    }

    /** The first let, loop variable or macro of that name in the file, or null. */
    Token nameDefinition(String name) {
        return names.get(name);
    }

    /** The first definition of the group ({@code define NAME}) in the file, or null. */
    Token groupDefinition(String name) {
        return groups.get(name);
    }

    /** The first definition of the material in the file, or null. */
    Token materialDefinition(String name) {
        return materials.get(name);
    }
}
