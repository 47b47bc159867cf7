package raytracer.lang;

import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import org.antlr.v4.runtime.Vocabulary;

/**
 * The vocabulary of the scene language, for tools that show it (the editor's highlighting): the
 * statements' words come from the registry of statement kinds ({@link StatementKinds}), the
 * keywords of the program from the grammar, the functions and predefined names from
 * {@link Functions}. Immutable lists; thread-safe.
 */
public final class LanguageWords {

    private LanguageWords() {
    }

    /** The words that start a statement: {@code image}, {@code sphere}, {@code light}... */
    public static List<String> statementKeywords() {
        return StatementKinds.keywords();
    }

    /** The words that select a kind after its keyword: the light kinds ({@code directional}...). */
    public static List<String> subKinds() {
        Set<String> words = new LinkedHashSet<>();
        for (String keyword : StatementKinds.keywords()) {
            words.addAll(StatementKinds.subKinds(keyword));
        }
        return List.copyOf(words);
    }

    /** The names of every kind's fields: {@code radius}, {@code kd}... (including {@code material}, which is also a keyword). */
    public static List<String> fieldNames() {
        return List.copyOf(StatementKinds.fieldNames());
    }

    /** Words that are values of fields: {@code smooth}, {@code flat}, {@code auto}, {@code off}. */
    public static List<String> valueWords() {
        Set<String> words = new LinkedHashSet<>();
        for (StatementKind k : StatementKinds.all()) {
            words.addAll(k.valueWords());
        }
        return List.copyOf(words);
    }

    /**
     * The functions: {@code rgb}, which makes a colour, and the functions of expressions
     * ({@code sin}, {@code dot}, ...; see {@link Functions}).
     */
    public static List<String> functionWords() {
        Set<String> words = new LinkedHashSet<>();
        words.add("rgb");
        words.addAll(Functions.names());
        return List.copyOf(words);
    }

    /**
     * The keywords of the program around the statements: {@code let}, {@code include}, {@code for},
     * {@code in}, {@code step}, {@code if}, {@code else}, {@code macro}, {@code and}, {@code or},
     * {@code not}. These are the grammar's literal tokens made of letters, but for {@code rgb}.
     */
    public static List<String> controlKeywords() {
        Vocabulary v = SceneLanguageLexer.VOCABULARY;
        Set<String> words = new LinkedHashSet<>();
        for (int type = 1; type <= v.getMaxTokenType(); type++) {
            String literal = v.getLiteralName(type);
            if (literal != null && type != SceneLanguageLexer.RGB) {
                String word = literal.substring(1, literal.length() - 1);
                if (word.chars().allMatch(c -> Character.isLetter(c) || c == '_')) {
                    words.add(word);
                }
            }
        }
        return List.copyOf(words);
    }

    /** The predefined names: {@code pi}, and the animation's {@code clock} and {@code frame}. */
    public static List<String> constants() {
        return Functions.CONSTANTS;
    }
}
