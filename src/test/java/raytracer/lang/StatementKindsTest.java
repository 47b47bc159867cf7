package raytracer.lang;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static raytracer.lang.SceneSources.positioned;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.antlr.v4.runtime.Vocabulary;
import org.junit.jupiter.api.Test;
import raytracer.scene.SceneObject;
import raytracer.shading.DirectionalLight;

/**
 * The registry of statement kinds is the one list of the language's statements: the grammar names
 * none of them, and the parser, the builder's messages and the spelling suggestions take every
 * registered word from it.
 */
class StatementKindsTest {

    /** "light directional" for a light, "material m" for the material, the keyword otherwise. */
    private static String opening(StatementKind k) {
        return k.keyword() + (k.subKind() != null ? " " + k.subKind() : k.takesName() ? " m" : "");
    }

    @Test
    void theGrammarNamesNoStatement() {
        Vocabulary v = SceneLanguageLexer.VOCABULARY;
        List<String> literals = new ArrayList<>();
        for (int type = 1; type <= v.getMaxTokenType(); type++) {
            if (v.getLiteralName(type) != null) {
                literals.add(v.getLiteralName(type).replace("'", ""));
            }
        }
        for (String keyword : StatementKinds.keywords()) {
            assertFalse(literals.contains(keyword), keyword + " is a token of the grammar");
        }
    }

    @Test
    void everyBlockStatementIsParsedWithTheFieldsItRegisters() {
        for (StatementKind k : StatementKinds.all()) {
            if (k.takesValue()) {
                continue;
            }
            String fields = k.fields().size() == 1 ? "its field is " + k.fields().get(0)
                    : "its fields are " + String.join(", ", k.fields().subList(0, k.fields().size() - 1))
                            + " and " + k.fields().get(k.fields().size() - 1);
            String source = opening(k) + " { zzqqxx 1 }";
            int column = source.indexOf("zzqqxx") + 1;
            assertTrue(positioned(source).contains("1:" + column + ": unknown field 'zzqqxx' in " + k.displayName()
                    + " (" + fields + ")"), () -> source + ": " + positioned(source));
        }
    }

    @Test
    void everyValueStatementIsParsedWithItsValue() {
        for (StatementKind k : StatementKinds.all()) {
            if (k.takesValue()) {
                String source = k.keyword() + " \"a string\"";
                assertEquals(List.of("1:" + (k.keyword().length() + 2) + ": " + k.keyword()
                        + " must be a colour (a number, rgb(r, g, b) or #rrggbb), found a string"), positioned(source));
            }
        }
    }

    @Test
    void aMisspeltKeywordOrKindSuggestsEveryRegisteredOne() {
        for (String keyword : StatementKinds.keywords()) {
            String typo = keyword + keyword.charAt(keyword.length() - 1); // one letter too many
            assertEquals(List.of("1:1: unknown statement '" + typo + "' (did you mean '" + keyword + "'?)"),
                    positioned(typo + " { }"));
            for (String sub : StatementKinds.subKinds(keyword)) {
                String subTypo = sub.substring(0, sub.length() - 1);
                assertEquals(List.of("1:" + (keyword.length() + 2) + ": unknown " + keyword + " kind '" + subTypo
                        + "' (did you mean '" + sub + "'?)"), positioned(keyword + " " + subTypo + " { }"));
            }
        }
    }

    @Test
    void theVocabularyIsTheRegistrys() {
        assertEquals(StatementKinds.keywords(), LanguageWords.statementKeywords());
        assertEquals(List.of("image", "camera", "render", "animation", "ambient", "background", "light", "material",
                "sphere", "plane", "triangle", "mesh", "box", "cylinder", "cone", "disc", "torus", "union",
                "intersection", "difference", "define", "object"), LanguageWords.statementKeywords());
        assertEquals(List.of("directional", "point", "spot", "area"), LanguageWords.subKinds());
        assertEquals(List.of("auto", "off", "on", "schlick", "exact", "flat", "smooth"), LanguageWords.valueWords());
        assertEquals(List.of("rgb", "sin", "cos", "tan", "asin", "acos", "atan", "sqrt", "exp", "log", "abs", "floor",
                "ceil", "round", "radians", "degrees", "atan2", "pow", "min", "max", "clamp", "mod", "dot", "cross",
                "length", "normalize"), LanguageWords.functionWords());
        assertEquals(List.of("let", "include", "for", "in", "step", "if", "else", "macro", "and", "or", "not"),
                LanguageWords.controlKeywords());
        assertEquals(List.of("pi", "clock", "frame"), LanguageWords.constants());
        for (StatementKind k : StatementKinds.all()) {
            assertTrue(LanguageWords.fieldNames().containsAll(k.fields()), k.keyword());
            assertEquals(k.keyword().toLowerCase(Locale.ROOT), k.keyword(), "keywords are lower case");
        }
    }

    // ----------------------------------------------------------- the checks of the registry

    private record Kind(String keyword, String subKind, boolean takesName, List<String> fields) implements ObjectKind {
        @Override
        public SceneObject build(Fields f, Context context) {
            return null;
        }
    }

    private record Light(String subKind) implements LightKind {
        @Override
        public List<String> fields() {
            return List.of();
        }

        @Override
        public DirectionalLight build(Fields f) {
            return null;
        }
    }

    private record ValueObject() implements ObjectKind {
        @Override
        public String keyword() {
            return "fog";
        }

        @Override
        public boolean takesValue() {
            return true;
        }

        @Override
        public List<String> fields() {
            return List.of();
        }

        @Override
        public SceneObject build(Fields f, Context context) {
            return null;
        }
    }

    private static String refusal(List<StatementKind> kinds) {
        return assertThrows(IllegalStateException.class,
                () -> StatementKinds.byKeyword(kinds, StatementKinds.fieldNames(kinds))).getMessage();
    }

    @Test
    void theRegistryRefusesKindsThatCannotBeToldApart() {
        assertEquals("box has several kinds: each needs a sub-kind", refusal(List.of(
                new Kind("box", null, false, List.of()), new Kind("box", null, false, List.of()))));
        assertEquals("light point is registered twice", refusal(List.of(new Light("point"), new Light("point"))));
        assertEquals("box: a kind has a sub-kind or a name, not both",
                refusal(List.of(new Kind("box", "a", true, List.of()))));
        assertEquals("fog: only a setting is written with a value, and it takes no name, sub-kind or fields",
                refusal(List.of(new ValueObject())));
        assertEquals("keyword 'two words' of " + Kind.class.getName() + " is not a word",
                refusal(List.of(new Kind("two words", null, false, List.of()))));
        assertEquals("box is also a field's name: its statement must take a name", refusal(List.of(
                new Kind("box", null, false, List.of()), new Kind("group", null, false, List.of("box")))));
        assertEquals(2, StatementKinds.byKeyword(List.of(new Light("point"), new Light("spot")), java.util.Set.of())
                .get("light").size());
    }
}
