package raytracer.lang;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.antlr.v4.runtime.CharStreams;
import org.antlr.v4.runtime.CommonTokenStream;
import org.antlr.v4.runtime.TokenStream;
import org.junit.jupiter.api.Test;
import raytracer.scene.Frame;

/**
 * Flags, the fields of no value ({@code cylinder { ... open }}): read with {@link Fields#flag}, and a
 * value after one is an error at the value. No registered statement has a flag yet, so the block
 * is parsed by a parser that takes {@code open} to be a flag of the statement being read.
 */
class FlagFieldsTest {

    /** The parser of the language, for which {@code open} is a flag of every statement. */
    private static final class OpenFlagParser extends SceneLanguageParser {
        OpenFlagParser(TokenStream input) {
            super(input);
        }

        @Override
        boolean flagKey() {
            return "open".equals(_input.LT(-1).getText());
        }
    }

    private record Read(Fields fields, List<String> errors) {
    }

    /** The fields of the block of {@code sphere BLOCK}, for a statement whose fields are radius and whose flag is open. */
    private static Read read(String block) {
        ErrorLog log = new ErrorLog("test.scene", "sphere " + block);
        SyntaxErrorListener listener = new SyntaxErrorListener(log);
        SceneLanguageLexer lexer = new SceneLanguageLexer(CharStreams.fromString("sphere " + block));
        OpenFlagParser parser = new OpenFlagParser(new CommonTokenStream(lexer));
        parser.removeErrorListeners();
        parser.addErrorListener(listener);
        parser.setErrorHandler(new SyntaxErrorStrategy());
        SceneLanguageParser.BlockStatementContext s =
                (SceneLanguageParser.BlockStatementContext) parser.scene().statement(0);
        SceneBuilder values = new SceneBuilder(log, Frame.STILL, null, SceneBuilder.Limits.standard());
        Fields f = new Fields("sphere", s.keyword, s.block(), List.of("radius"), List.of("open"), values, values, log);
        return new Read(f, log.sorted().stream().map(e -> e.line() + ":" + e.column() + ": " + e.message()).toList());
    }

    @Test
    void aFlagIsWrittenWithoutAValueAnywhereInTheBlock() {
        for (String block : List.of("{ radius 1 open }", "{ open radius 1 }", "{ open }")) {
            Read r = read(block);
            assertEquals(List.of(), r.errors(), block);
            assertTrue(r.fields().flag("open"), block);
            assertTrue(r.fields().ok(), block);
        }
        Read without = read("{ radius 1 }");
        assertFalse(without.fields().flag("open"));
        assertEquals(1.0, without.fields().number("radius", null, x -> true, ""));
    }

    @Test
    void aValueAfterAFlagIsAnErrorAtTheValue() {
        Read r = read("{ open 1 radius 2 }");
        assertEquals(List.of("1:15: open takes no value"), r.errors());
        assertFalse(r.fields().ok());
        assertEquals(List.of("1:15: open takes no value"), read("{ open <1, 2, 3> }").errors());
    }

    @Test
    void aFieldThatIsNoFlagStillNeedsItsValue() {
        assertEquals(List.of("1:17: expected a value after 'radius' but found '}'"), read("{ radius }").errors());
    }

    @Test
    void onlyADeclaredFlagCanBeRead() {
        assertThrows(IllegalArgumentException.class, () -> read("{ radius 1 }").fields().flag("radius"));
    }

    @Test
    void flagsAreFieldNamesForTheSpellingSuggestions() {
        assertEquals(List.of("1:10: unknown field 'opne' in sphere (did you mean 'open'?)"), read("{ opne 1 }").errors());
    }
}
