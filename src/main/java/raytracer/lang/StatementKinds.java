package raytracer.lang;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import raytracer.lang.statements.AmbientStatement;
import raytracer.lang.statements.AnimationStatement;
import raytracer.lang.statements.AreaLightStatement;
import raytracer.lang.statements.BackgroundStatement;
import raytracer.lang.statements.BoxStatement;
import raytracer.lang.statements.CameraStatement;
import raytracer.lang.statements.ConeStatement;
import raytracer.lang.statements.CylinderStatement;
import raytracer.lang.statements.DefineStatement;
import raytracer.lang.statements.DifferenceStatement;
import raytracer.lang.statements.DirectionalLightStatement;
import raytracer.lang.statements.DiscStatement;
import raytracer.lang.statements.ImageStatement;
import raytracer.lang.statements.IntersectionStatement;
import raytracer.lang.statements.MaterialStatement;
import raytracer.lang.statements.MeshStatement;
import raytracer.lang.statements.ObjectStatement;
import raytracer.lang.statements.PlaneStatement;
import raytracer.lang.statements.PointLightStatement;
import raytracer.lang.statements.RenderStatement;
import raytracer.lang.statements.SphereStatement;
import raytracer.lang.statements.SpotLightStatement;
import raytracer.lang.statements.TorusStatement;
import raytracer.lang.statements.TriangleStatement;
import raytracer.lang.statements.UnionStatement;

/**
 * The registry of statement kinds: the one list of the language's statements. The lexer asks it
 * which words are keywords and which form each takes (see SceneLanguage.g4), the builder finds
 * the kind of each statement here, the spelling suggestions and {@link LanguageWords} (the
 * editor's highlighting) read their words from it. To add a statement: write its
 * {@link StatementKind} class and add one line to {@link #ALL}. The list is checked when the class
 * loads (the kinds of one keyword have distinct sub-kinds, a keyword that is also a field's name
 * takes a name). Immutable; thread-safe.
 */
public final class StatementKinds {

    /** Every statement kind, in the order that messages list them. */
    private static final List<StatementKind> ALL = List.of(
            new ImageStatement(),
            new CameraStatement(),
            new RenderStatement(),
            new AnimationStatement(),
            new AmbientStatement(),
            new BackgroundStatement(),
            new DirectionalLightStatement(),
            new PointLightStatement(),
            new SpotLightStatement(),
            new AreaLightStatement(),
            new MaterialStatement(),
            new SphereStatement(),
            new PlaneStatement(),
            new TriangleStatement(),
            new MeshStatement(),
            new BoxStatement(),
            new CylinderStatement(),
            new ConeStatement(),
            new DiscStatement(),
            new TorusStatement(),
            new UnionStatement(),
            new IntersectionStatement(),
            new DifferenceStatement(),
            new DefineStatement(),
            new ObjectStatement());

    private static final Set<String> FIELD_NAMES = fieldNames(ALL);
    private static final Map<String, List<StatementKind>> BY_KEYWORD = byKeyword(ALL, FIELD_NAMES);
    private static final MaterialKind MATERIAL = materialKind(ALL);
    /** The fields and flags of each registered kind, for the questions asked at every value. */
    private static final Map<StatementKind, Set<String>> NAMES_OF = namesOf(ALL);

    private StatementKinds() {
    }

    /** Every statement kind, in registry order. */
    public static List<StatementKind> all() {
        return ALL;
    }

    /** Every statement keyword, once each, in registry order. */
    public static List<String> keywords() {
        return List.copyOf(BY_KEYWORD.keySet());
    }

    /** The sub-kinds of a keyword ({@code light}: {@code directional}), in registry order; empty when it has none. */
    public static List<String> subKinds(String keyword) {
        List<String> subs = new ArrayList<>();
        for (StatementKind k : BY_KEYWORD.getOrDefault(keyword, List.of())) {
            if (k.subKind() != null) {
                subs.add(k.subKind());
            }
        }
        return subs;
    }

    /**
     * The kind of a statement: for a keyword with sub-kinds, the one named {@code subKind};
     * otherwise the keyword's only kind. Null when there is none.
     */
    public static StatementKind find(String keyword, String subKind) {
        for (StatementKind k : BY_KEYWORD.getOrDefault(keyword, List.of())) {
            if (k.subKind() == null || k.subKind().equals(subKind)) {
                return k;
            }
        }
        return null;
    }

    /** The kind that reads material blocks, named and inline. */
    static MaterialKind material() {
        return MATERIAL;
    }

    // ---------------------------------------------------------- the grammar's questions

    /** Whether a word starts a statement. */
    static boolean isKeyword(String word) {
        return BY_KEYWORD.containsKey(word);
    }

    /** Whether a keyword is followed by a value ({@code ambient 0.1}). */
    static boolean takesValue(String keyword) {
        List<StatementKind> kinds = BY_KEYWORD.get(keyword);
        return kinds != null && kinds.get(0).takesValue();
    }

    /** Whether a keyword is followed by a name or a sub-kind, then a block ({@code material chrome { }}). */
    static boolean takesName(String keyword) {
        List<StatementKind> kinds = BY_KEYWORD.get(keyword);
        return kinds != null && (kinds.get(0).takesName() || kinds.get(0).subKind() != null);
    }

    /** Whether the block of a keyword's statement may hold nested statements. */
    static boolean acceptsChildren(String keyword) {
        for (StatementKind k : BY_KEYWORD.getOrDefault(keyword, List.of())) {
            if (k.acceptsChildren()) {
                return true;
            }
        }
        return false;
    }

    /** Whether a word is the name of a field of some kind. */
    static boolean isFieldName(String word) {
        return FIELD_NAMES.contains(word);
    }

    static Set<String> fieldNames() {
        return FIELD_NAMES;
    }

    /** Whether {@code word} is a field or a flag of {@code kind}. */
    static boolean hasField(StatementKind kind, String word) {
        Set<String> names = NAMES_OF.get(kind);
        return names != null ? names.contains(word) : kind.fields().contains(word) || kind.flags().contains(word);
    }

    private static Map<StatementKind, Set<String>> namesOf(List<StatementKind> all) {
        Map<StatementKind, Set<String>> map = new java.util.IdentityHashMap<>();
        for (StatementKind k : all) {
            Set<String> names = new LinkedHashSet<>(k.fields());
            names.addAll(k.flags());
            map.put(k, Set.copyOf(names));
        }
        return Collections.unmodifiableMap(map);
    }

    // ------------------------------------------------------------------------ validation

    /**
     * The kinds by keyword, checked: the kinds of one keyword are told apart by their sub-kinds (so
     * that they are written alike); only a setting takes a value; a keyword that is also a field
     * name takes a name.
     *
     * @throws IllegalStateException naming what is wrong with the list
     */
    static Map<String, List<StatementKind>> byKeyword(List<StatementKind> all, Set<String> fieldNames) {
        Map<String, List<StatementKind>> map = new LinkedHashMap<>();
        for (StatementKind k : all) {
            String w = Objects.requireNonNull(k.keyword(), k.getClass().getName());
            if (!w.matches("[a-zA-Z_][a-zA-Z_0-9]*")) {
                throw new IllegalStateException("keyword '" + w + "' of " + k.getClass().getName() + " is not a word");
            }
            if (k.takesValue() && (k.takesName() || k.subKind() != null || !k.fields().isEmpty()
                    || !(k instanceof SettingKind))) {
                throw new IllegalStateException(w + ": only a setting is written with a value, and it takes no name, "
                        + "sub-kind or fields");
            }
            if (!(k instanceof ObjectKind || k instanceof LightKind || k instanceof MaterialKind || k instanceof SettingKind
                    || k instanceof DefinitionKind)) {
                throw new IllegalStateException(w + ": a kind is an ObjectKind, LightKind, MaterialKind, SettingKind or "
                        + "DefinitionKind");
            }
            if (!k.fields().containsAll(k.flags())) {
                throw new IllegalStateException(w + ": its flags must be among its fields");
            }
            map.computeIfAbsent(w, x -> new ArrayList<>()).add(k);
        }
        for (Map.Entry<String, List<StatementKind>> e : map.entrySet()) {
            List<StatementKind> kinds = e.getValue();
            Set<String> subs = new LinkedHashSet<>();
            for (StatementKind k : kinds) {
                if (kinds.size() > 1 && k.subKind() == null) {
                    throw new IllegalStateException(e.getKey() + " has several kinds: each needs a sub-kind");
                }
                if (k.subKind() != null && !subs.add(k.subKind())) {
                    throw new IllegalStateException(e.getKey() + " " + k.subKind() + " is registered twice");
                }
                if (k.takesName() && k.subKind() != null) {
                    throw new IllegalStateException(e.getKey() + ": a kind has a sub-kind or a name, not both");
                }
                if (fieldNames.contains(e.getKey()) && !k.takesName()) {
                    // Inside a block the word is the field, whose value is the name of such a definition.
                    throw new IllegalStateException(e.getKey() + " is also a field's name: its statement must take a name");
                }
            }
            e.setValue(List.copyOf(kinds));
        }
        return Collections.unmodifiableMap(map);
    }

    static Set<String> fieldNames(List<StatementKind> all) {
        Set<String> names = new LinkedHashSet<>();
        for (StatementKind k : all) {
            names.addAll(k.fields());
            names.addAll(k.flags());
        }
        return Collections.unmodifiableSet(names);
    }

    private static MaterialKind materialKind(List<StatementKind> all) {
        List<MaterialKind> found = all.stream().filter(k -> k instanceof MaterialKind).map(k -> (MaterialKind) k).toList();
        if (found.size() != 1) {
            throw new IllegalStateException("the registry needs exactly one material kind, found " + found.size());
        }
        return found.get(0);
    }
}
