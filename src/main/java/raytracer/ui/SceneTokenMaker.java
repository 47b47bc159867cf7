package raytracer.ui;

import java.util.HashSet;
import java.util.List;
import java.util.Set;
import javax.swing.text.Segment;
import org.fife.ui.rsyntaxtextarea.Token;
import org.fife.ui.rsyntaxtextarea.TokenMakerBase;
import raytracer.lang.LanguageWords;

/**
 * Splits one line of the scene language into coloured tokens for the editor: statements
 * ({@code sphere}, {@code camera}...) and the keywords of the program ({@code let}, {@code for},
 * {@code macro}...), field names ({@code radius}, {@code kd}...), the {@code rgb} constructor and
 * the functions ({@code sin}, {@code dot}...), the predefined names ({@code pi}, {@code clock}), numbers, {@code #rrggbb} colours, strings, {@code //} and {@code /* *}{@code /} comments (the
 * latter across lines), punctuation and names. The words come from the language's vocabulary
 * ({@link LanguageWords}), so that a new statement is highlighted without a change here. A small
 * hand lexer, independent of the grammar's parser: it only colours and never rejects anything but
 * stray characters. Not thread-safe (the editor owns one).
 */
public final class SceneTokenMaker extends TokenMakerBase {

    /** The style key under which the editor finds this token maker. */
    public static final String SYNTAX_STYLE = "text/x-raytracer-scene";

    /** Statement keywords: {@code sphere}, {@code light}... */
    static final Set<String> STATEMENTS = Set.copyOf(LanguageWords.statementKeywords());

    /** Words that name a kind or a mode: light kinds, mesh shading, cutoff modes. */
    static final Set<String> KINDS = union(LanguageWords.subKinds(), LanguageWords.valueWords());

    /** The sub-kinds ({@code directional}, {@code point}...), which are kinds only right after their keyword. */
    static final Set<String> SUB_KINDS = Set.copyOf(LanguageWords.subKinds());

    /** Field names inside statements. */
    static final Set<String> FIELDS = Set.copyOf(LanguageWords.fieldNames());

    /** Value constructors and the functions of expressions. */
    static final Set<String> FUNCTIONS = Set.copyOf(LanguageWords.functionWords());

    /** The keywords of the program around the statements: let, include, for, if, macro... */
    static final Set<String> CONTROL = Set.copyOf(LanguageWords.controlKeywords());

    /** The predefined names: pi, clock, frame. */
    static final Set<String> CONSTANTS = Set.copyOf(LanguageWords.constants());

    private static Set<String> union(List<String> a, List<String> b) {
        Set<String> all = new HashSet<>(a);
        all.addAll(b);
        return Set.copyOf(all);
    }

    @Override
    public String[] getLineCommentStartAndEnd(int languageIndex) {
        return new String[] {"//", null};
    }

    @Override
    public boolean getCurlyBracesDenoteCodeBlocks(int languageIndex) {
        return true;
    }

    @Override
    public boolean getMarkOccurrencesOfTokenType(int type) {
        return type == Token.IDENTIFIER;
    }

    @Override
    public Token getTokenList(Segment text, int initialTokenType, int startOffset) {
        resetTokenList();
        char[] a = text.array;
        int begin = text.offset, end = text.offset + text.count;
        int shift = startOffset - begin; // document offset of a[i] is i + shift
        int i = begin;
        if (initialTokenType == Token.COMMENT_MULTILINE) {
            int close = indexOfCommentEnd(a, i, end);
            if (close < 0) {
                addToken(a, i, end - 1, Token.COMMENT_MULTILINE, i + shift);
                return firstToken; // the comment goes on to the next line
            }
            addToken(a, i, close + 1, Token.COMMENT_MULTILINE, i + shift);
            i = close + 2;
        }
        String previousWord = null; // the last word on the line, for a sub-kind after its keyword
        while (i < end) {
            char c = a[i];
            int start = i;
            if (c == ' ' || c == '\t' || c == '\f' || c == '\r') {
                while (i < end && (a[i] == ' ' || a[i] == '\t' || a[i] == '\f' || a[i] == '\r')) {
                    i++;
                }
                addToken(a, start, i - 1, Token.WHITESPACE, start + shift);
                continue; // spaces keep the word before them
            } else if (c == '/' && i + 1 < end && a[i + 1] == '/') {
                addToken(a, start, end - 1, Token.COMMENT_EOL, start + shift);
                i = end;
            } else if (c == '/' && i + 1 < end && a[i + 1] == '*') {
                int close = indexOfCommentEnd(a, i + 2, end);
                if (close < 0) {
                    addToken(a, start, end - 1, Token.COMMENT_MULTILINE, start + shift);
                    return firstToken;
                }
                addToken(a, start, close + 1, Token.COMMENT_MULTILINE, start + shift);
                i = close + 2;
            } else if (c == '"') {
                i++;
                while (i < end && a[i] != '"') {
                    i += a[i] == '\\' && i + 1 < end ? 2 : 1;
                }
                boolean closed = i < end;
                i = Math.min(end, i + 1);
                addToken(a, start, i - 1, closed ? Token.LITERAL_STRING_DOUBLE_QUOTE : Token.ERROR_STRING_DOUBLE,
                        start + shift);
            } else if (isDigit(c) || (c == '.' || c == '-' || c == '+') && startsNumber(a, i, end)) {
                i = scanNumber(a, i, end);
                addToken(a, start, i - 1, Token.LITERAL_NUMBER_FLOAT, start + shift);
            } else if (c == '#') {
                i++;
                while (i < end && (Character.isLetterOrDigit(a[i]) || a[i] == '_')) {
                    i++;
                }
                addToken(a, start, i - 1, Token.LITERAL_NUMBER_HEXADECIMAL, start + shift);
            } else if (Character.isLetter(c) || c == '_') {
                while (i < end && (Character.isLetterOrDigit(a[i]) || a[i] == '_')) {
                    i++;
                }
                String word = new String(a, start, i - start);
                int type = wordType(word, previousWord);
                if (type != Token.FUNCTION && FUNCTIONS.contains(word) && callFollows(a, i, end)) {
                    type = Token.FUNCTION; // min(a, b), where min is also a field (box { min ... })
                }
                addToken(a, start, i - 1, type, start + shift);
                previousWord = word;
                continue;
            } else if ("{}()<>,".indexOf(c) >= 0) {
                addToken(a, start, start, c == ',' ? Token.OPERATOR : Token.SEPARATOR, start + shift);
                i++;
            } else if ("=;:*/+-.^!".indexOf(c) >= 0) {
                addToken(a, start, start, Token.OPERATOR, start + shift);
                i++;
            } else {
                addToken(a, start, start, Token.ERROR_CHAR, start + shift);
                i++;
            }
            previousWord = null; // any other token ends the word's context
        }
        addNullToken();
        return firstToken;
    }

    /**
     * The type of a word after {@code previous} (the word before it on the line, or null): a
     * sub-kind is a kind right after a statement keyword ({@code light point}); elsewhere a word
     * that is also a field's name ({@code plane { point ... }}) is that field.
     */
    static int wordType(String word, String previous) {
        if (SUB_KINDS.contains(word) && previous != null && STATEMENTS.contains(previous)) {
            return Token.RESERVED_WORD_2;
        }
        return wordType(word);
    }

    /** The type of a word out of context: a field's name before a sub-kind that is spelt the same. */
    static int wordType(String word) {
        if (FIELDS.contains(word) && SUB_KINDS.contains(word) && !STATEMENTS.contains(word)) {
            return Token.DATA_TYPE;
        }
        if (STATEMENTS.contains(word) || CONTROL.contains(word)) {
            return Token.RESERVED_WORD;
        }
        if (CONSTANTS.contains(word)) {
            return Token.VARIABLE;
        }
        if (KINDS.contains(word)) {
            return Token.RESERVED_WORD_2;
        }
        if (FIELDS.contains(word)) {
            return Token.DATA_TYPE; // a field spelt like a function (min) is a function only when called
        }
        if (FUNCTIONS.contains(word)) {
            return Token.FUNCTION;
        }
        return Token.IDENTIFIER;
    }

    /** Whether the next character after blanks from {@code i} is '(': a word before it is called. */
    private static boolean callFollows(char[] a, int i, int end) {
        while (i < end && (a[i] == ' ' || a[i] == '\t')) {
            i++;
        }
        return i < end && a[i] == '(';
    }

    private static boolean isDigit(char c) {
        return c >= '0' && c <= '9';
    }

    /** A sign or a dot begins a number only when a digit follows it (after an optional dot). */
    private static boolean startsNumber(char[] a, int i, int end) {
        int j = i;
        if (a[j] == '-' || a[j] == '+') {
            j++;
        }
        if (j < end && a[j] == '.') {
            j++;
        }
        return j < end && isDigit(a[j]);
    }

    private static int scanNumber(char[] a, int i, int end) {
        if (a[i] == '-' || a[i] == '+') {
            i++;
        }
        while (i < end && isDigit(a[i])) {
            i++;
        }
        if (i < end && a[i] == '.') {
            i++;
            while (i < end && isDigit(a[i])) {
                i++;
            }
        }
        if (i < end && (a[i] == 'e' || a[i] == 'E')) {
            int j = i + 1;
            if (j < end && (a[j] == '-' || a[j] == '+')) {
                j++;
            }
            if (j < end && isDigit(a[j])) {
                i = j;
                while (i < end && isDigit(a[i])) {
                    i++;
                }
            }
        }
        return i;
    }

    /** Index of the '*' of the first "*" + "/" at or after {@code from}, or -1. */
    private static int indexOfCommentEnd(char[] a, int from, int end) {
        for (int j = from; j + 1 < end; j++) {
            if (a[j] == '*' && a[j + 1] == '/') {
                return j;
            }
        }
        return -1;
    }
}
