package raytracer.lang;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static raytracer.lang.SceneSources.parse;
import static raytracer.lang.SceneSources.positioned;

import java.util.List;
import org.antlr.v4.runtime.CharStreams;
import org.antlr.v4.runtime.CommonTokenStream;
import org.junit.jupiter.api.Test;
import raytracer.geometry.Cylinder;
import raytracer.scene.Frame;

/**
 * Flags, the fields of no value ({@code cylinder { ... open }}): read with {@link Fields#flag}, a
 * flag only in the block of a statement that has it, and a value after one is an error at the
 * value.
 */
class FlagFieldsTest {

    private static final String AXIS = "base <0, 0, 0>  cap <0, 1, 0>";

    private static boolean open(String cylinderBlock) throws SceneException {
        return ((Cylinder) parse("cylinder " + cylinderBlock).objects().get(0).shape()).isOpen();
    }

    @Test
    void aFlagIsWrittenWithoutAValueAnywhereInTheBlock() throws Exception {
        for (String block : List.of("{ " + AXIS + "  radius 1  open }", "{ open " + AXIS + "  radius 1 }",
                "{ " + AXIS + "  open  radius 1 }")) {
            assertTrue(open(block), block);
        }
        assertFalse(open("{ " + AXIS + "  radius 1 }"));
    }

    @Test
    void aValueAfterAFlagIsAnErrorAtTheValue() {
        // "cylinder { base <0, 0, 0>  cap <0, 1, 0>  open " is 47 characters: the value is at 48
        assertEquals(List.of("1:48: expected a field name or '}' but found '1'"),
                positioned("cylinder { " + AXIS + "  open 1  radius 2 }"));
        assertEquals(List.of("1:48: expected a field name or '}' but found '<'"),
                positioned("cylinder { " + AXIS + "  open <1, 2, 3>  radius 2 }"));
    }

    @Test
    void aFieldThatIsNoFlagStillNeedsItsValue() {
        // "cylinder { base <0, 0, 0>  cap <0, 1, 0>  radius " is 49 characters
        assertEquals(List.of("1:50: expected a value after 'radius' but found '}'"),
                positioned("cylinder { " + AXIS + "  radius }"));
    }

    @Test
    void aFlagsWordIsANameLikeAnyOtherOutsideTheBlockOfAStatementThatHasIt() throws Exception {
        assertEquals(2.0, ((raytracer.geometry.Sphere) parse("let open = 2\nsphere { center <0, 0, 0>  radius open }")
                .objects().get(0).shape()).radius());
    }

    @Test
    void onlyADeclaredFlagCanBeRead() {
        String text = "sphere { radius 1 }";
        ErrorLog log = new ErrorLog("test.scene", text);
        SceneLanguageParser parser = new SceneLanguageParser(new CommonTokenStream(
                new SceneLanguageLexer(CharStreams.fromString(text))));
        SceneLanguageParser.BlockStatementContext s =
                (SceneLanguageParser.BlockStatementContext) parser.scene().statement(0);
        SceneBuilder values = new SceneBuilder(log, Frame.STILL, null, SceneBuilder.Limits.standard());
        Fields f = new Fields("sphere", s.keyword, s.block(), List.of("radius"), List.of("open"), values, values, log);
        assertFalse(f.flag("open"));
        assertThrows(IllegalArgumentException.class, () -> f.flag("radius"));
    }

    @Test
    void flagsAreFieldNamesForTheSpellingSuggestions() {
        // "cylinder { base <0, 0, 0>  cap <0, 1, 0>  radius 1  " is 52 characters
        assertEquals(List.of("1:53: unknown field 'opne' in cylinder (did you mean 'open'?)"),
                positioned("cylinder { " + AXIS + "  radius 1  opne }"));
    }
}
