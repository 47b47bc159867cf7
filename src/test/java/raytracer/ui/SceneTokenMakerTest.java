package raytracer.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import javax.swing.text.Segment;
import org.fife.ui.rsyntaxtextarea.Token;
import org.junit.jupiter.api.Test;
import raytracer.lang.StatementKind;
import raytracer.lang.StatementKinds;

class SceneTokenMakerTest {

    private record Tok(String text, int type) {
    }

    private static List<Tok> tokens(String line, int initial) {
        return tokens(line, initial, 100);
    }

    private static List<Tok> tokens(String line, int initial, int docOffset) {
        SceneTokenMaker maker = new SceneTokenMaker();
        char[] chars = ("xx" + line).toCharArray(); // a segment that does not start at index 0
        Segment seg = new Segment(chars, 2, line.length());
        List<Tok> out = new ArrayList<>();
        int expectedOffset = docOffset;
        for (Token t = maker.getTokenList(seg, initial, docOffset); t != null && t.isPaintable(); t = t.getNextToken()) {
            assertThat(t.getOffset()).as("document offset of '%s'", t.getLexeme()).isEqualTo(expectedOffset);
            expectedOffset += t.length();
            if (t.getType() != Token.WHITESPACE) {
                out.add(new Tok(t.getLexeme(), t.getType()));
            }
        }
        return out;
    }

    @Test
    void statementsFieldsValuesAndComments() {
        assertThat(tokens("sphere { center <0, -1.5, 2e-3>  radius 1  material gold } // big", Token.NULL))
                .containsExactly(
                        new Tok("sphere", Token.RESERVED_WORD), new Tok("{", Token.SEPARATOR),
                        new Tok("center", Token.DATA_TYPE), new Tok("<", Token.SEPARATOR),
                        new Tok("0", Token.LITERAL_NUMBER_FLOAT), new Tok(",", Token.OPERATOR),
                        new Tok("-1.5", Token.LITERAL_NUMBER_FLOAT), new Tok(",", Token.OPERATOR),
                        new Tok("2e-3", Token.LITERAL_NUMBER_FLOAT), new Tok(">", Token.SEPARATOR),
                        new Tok("radius", Token.DATA_TYPE), new Tok("1", Token.LITERAL_NUMBER_FLOAT),
                        new Tok("material", Token.RESERVED_WORD), new Tok("gold", Token.IDENTIFIER),
                        new Tok("}", Token.SEPARATOR), new Tok("// big", Token.COMMENT_EOL));
        assertThat(tokens("light directional { intensity rgb(1, 0.5, .25) color #ff8000 }", Token.NULL))
                .extracting(Tok::type)
                .startsWith(Token.RESERVED_WORD, Token.RESERVED_WORD_2, Token.SEPARATOR, Token.DATA_TYPE,
                        Token.FUNCTION)
                .contains(Token.LITERAL_NUMBER_HEXADECIMAL);
        assertThat(tokens("x \"a file.obj\" \"open", Token.NULL)).extracting(Tok::type)
                .containsExactly(Token.IDENTIFIER, Token.LITERAL_STRING_DOUBLE_QUOTE, Token.ERROR_STRING_DOUBLE);
        assertThat(tokens("a ? b", Token.NULL)).extracting(Tok::type)
                .containsExactly(Token.IDENTIFIER, Token.ERROR_CHAR, Token.IDENTIFIER);
    }

    @Test
    void blockCommentsRunAcrossLines() {
        SceneTokenMaker maker = new SceneTokenMaker();
        // an open comment leaves the line in the comment state, with no null token at the end
        String open = "plane { } /* starts";
        Token t = maker.getTokenList(new Segment(open.toCharArray(), 0, open.length()), Token.NULL, 0);
        assertThat(maker.getLastTokenTypeOnLine(new Segment(open.toCharArray(), 0, open.length()), Token.NULL))
                .isEqualTo(Token.COMMENT_MULTILINE);
        assertThat(t).isNotNull();

        assertThat(tokens("still inside", Token.COMMENT_MULTILINE))
                .containsExactly(new Tok("still inside", Token.COMMENT_MULTILINE));
        // an empty line inside the comment carries the state on with one empty comment token
        assertThat(tokens("", Token.COMMENT_MULTILINE)).containsExactly(new Tok("", Token.COMMENT_MULTILINE));
        assertThat(maker.getLastTokenTypeOnLine(new Segment(new char[0], 0, 0), Token.COMMENT_MULTILINE))
                .isEqualTo(Token.COMMENT_MULTILINE);
        assertThat(tokens("ends */ sphere", Token.COMMENT_MULTILINE))
                .containsExactly(new Tok("ends */", Token.COMMENT_MULTILINE), new Tok("sphere", Token.RESERVED_WORD));
        assertThat(tokens("/* one line */ n 3", Token.NULL))
                .containsExactly(new Tok("/* one line */", Token.COMMENT_MULTILINE), new Tok("n", Token.DATA_TYPE),
                        new Tok("3", Token.LITERAL_NUMBER_FLOAT));
    }

    /** The highlighting takes its words from the registry of statements: a new kind is coloured with no change here. */
    @Test
    void everyRegisteredWordIsHighlighted() {
        for (StatementKind k : StatementKinds.all()) {
            assertThat(tokens(k.keyword() + " {", Token.NULL).get(0)).isEqualTo(new Tok(k.keyword(), Token.RESERVED_WORD));
            if (k.subKind() != null) {
                // a sub-kind is a kind after its keyword, even one spelt like a field (light point)
                assertThat(tokens(k.keyword() + " " + k.subKind() + " {", Token.NULL).get(1))
                        .isEqualTo(new Tok(k.subKind(), Token.RESERVED_WORD_2));
            }
            for (String field : k.fields()) {
                int expected = StatementKinds.keywords().contains(field) ? Token.RESERVED_WORD : Token.DATA_TYPE;
                assertThat(SceneTokenMaker.wordType(field)).as(k.keyword() + " " + field).isEqualTo(expected);
            }
            for (String word : k.valueWords()) {
                assertThat(SceneTokenMaker.wordType(word)).as(word).isEqualTo(Token.RESERVED_WORD_2);
            }
        }
        assertThat(SceneTokenMaker.wordType("rgb")).isEqualTo(Token.FUNCTION);
        // and a field spelt like a sub-kind is a field inside a block
        assertThat(tokens("plane { point <0, 0, 0> }", Token.NULL).get(2)).isEqualTo(new Tok("point", Token.DATA_TYPE));
        assertThat(SceneTokenMaker.wordType("sphere_light")).isEqualTo(Token.IDENTIFIER);
    }

    /** The program's keywords, the functions and the predefined names are coloured, each by its category. */
    @Test
    void theProgramsWordsFunctionsAndNamesAreHighlighted() {
        assertThat(tokens("for i in 0 .. 9 step 2 { pillar(sin(i * 30) ^ 2, pi) }", Token.NULL))
                .extracting(Tok::text, Tok::type)
                .contains(org.assertj.core.groups.Tuple.tuple("for", Token.RESERVED_WORD),
                        org.assertj.core.groups.Tuple.tuple("in", Token.RESERVED_WORD),
                        org.assertj.core.groups.Tuple.tuple("step", Token.RESERVED_WORD),
                        org.assertj.core.groups.Tuple.tuple("pillar", Token.IDENTIFIER),
                        org.assertj.core.groups.Tuple.tuple("sin", Token.FUNCTION),
                        org.assertj.core.groups.Tuple.tuple("^", Token.OPERATOR),
                        org.assertj.core.groups.Tuple.tuple("pi", Token.VARIABLE));
        for (String word : raytracer.lang.LanguageWords.controlKeywords()) {
            assertThat(SceneTokenMaker.wordType(word)).as(word).isEqualTo(Token.RESERVED_WORD);
        }
        for (String word : raytracer.lang.LanguageWords.functionWords()) {
            assertThat(tokens(word + "(1)", Token.NULL).get(0)).as(word).isEqualTo(new Tok(word, Token.FUNCTION));
        }
        // min and max are also fields of box: a field in the block, a function where called
        assertThat(tokens("box { min <0, 0, 0>  max <1, max(1, 2), 1> }", Token.NULL))
                .extracting(Tok::text, Tok::type)
                .containsSubsequence(org.assertj.core.groups.Tuple.tuple("min", Token.DATA_TYPE),
                        org.assertj.core.groups.Tuple.tuple("max", Token.DATA_TYPE),
                        org.assertj.core.groups.Tuple.tuple("max", Token.FUNCTION));
        for (String word : raytracer.lang.LanguageWords.constants()) {
            assertThat(SceneTokenMaker.wordType(word)).as(word).isEqualTo(Token.VARIABLE);
        }
        assertThat(tokens("if a != b and not c", Token.NULL)).extracting(Tok::type).doesNotContain(Token.ERROR_CHAR);
    }
}
