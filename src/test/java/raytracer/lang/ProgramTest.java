package raytracer.lang;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static raytracer.lang.SceneSources.errors;
import static raytracer.lang.SceneSources.parse;
import static raytracer.lang.SceneSources.positioned;
import static raytracer.lang.SceneSources.warnings;

import java.util.List;
import org.junit.jupiter.api.Test;
import raytracer.geometry.Sphere;
import raytracer.math.Vec3;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;

/**
 * The program around the statements: names and their scopes, loops, conditions and macros, with
 * the values they make worked out by hand, and their errors at their places with their chains.
 */
class ProgramTest {

    /** Asserts that the source has exactly one error, at the text marked [[...]], with this message. */
    private static SceneError assertOneError(String marked, String message) {
        MarkedSource m = MarkedSource.of(marked);
        List<SceneError> errors = errors(m.text());
        assertEquals(1, errors.size(), () -> new SceneException(errors).getMessage());
        SceneError e = errors.get(0);
        assertEquals(message, e.message());
        assertEquals(m.line() + ":" + m.column() + "+" + m.length(), e.line() + ":" + e.column() + "+" + e.length(),
                "place of: " + message);
        return e;
    }

    private static List<Vec3> centers(Scene s) {
        return s.objects().stream().map(SceneObject::shape).map(x -> ((Sphere) x).center()).toList();
    }

    private static List<Double> radii(Scene s) {
        return s.objects().stream().map(SceneObject::shape).map(x -> ((Sphere) x).radius()).toList();
    }

    // ------------------------------------------------------------------------------- names

    @Test
    void letNamesAValueOfAnyKind() throws Exception {
        Scene s = parse("""
                let r = 0.5
                let base = <0, -1 + r, -3>
                let warm = rgb(1, 0.8 * 0.9, 0.6)
                let mesh_name = "models/" + "cube.obj"
                material m { color warm }
                sphere { center base + <1, 0, 0>  radius r  material m }
                """);
        assertEquals(List.of(new Vec3(1, -0.5, -3)), centers(s));
        assertEquals(List.of(0.5), radii(s));
        assertEquals(0.8 * 0.9, ((raytracer.shading.WhittedMaterial) s.objects().get(0).material()).color().g(), 0.0);
    }

    @Test
    void aLetInsideABodyIsLocalToIt() throws Exception {
        Scene s = parse("""
                let r = 1
                for i in 1 .. 2 {
                    let r = i / 10
                    sphere { center <i, 0, 0>  radius r }
                }
                sphere { center <0, 0, 0>  radius r }
                """);
        assertEquals(List.of(0.1, 0.2, 1.0), radii(s));
        assertOneError("if 1 < 2 { let k = 1 }\nsphere { center <[[k]], 0, 0>  radius 1 }",
                "'k' is not defined here: its definition at 1:16 is local to the loop, branch or macro it is written in");
    }

    @Test
    void anInnerLetThatShadowsAnOuterNameIsAWarningThatSaysWhere() throws Exception {
        assertEquals(List.of("3:9: 'r' shadows the 'r' defined at 1:5: here and in what follows, 'r' is this one"),
                warnings("""
                        let r = 1
                        for i in 1 .. 3 {
                            let r = 2
                            sphere { center <i, 0, 0>  radius r }
                        }
                        """));
        assertEquals(List.of("1:5: 'pi' shadows the predefined 'pi': here and in what follows, 'pi' is this one"),
                warnings("let pi = 3\nsphere { center <pi, 0, 0>  radius 1 }"));
        assertEquals(List.of("2:5: 'i' shadows the 'i' defined at 1:5 in the loop's body"),
                warnings("let i = 0\nfor i in 1 .. 2 { sphere { center <i, 0, 0>  radius 1 } }"));
    }

    @Test
    void aNameIsUsedAfterItsLetOnly() {
        assertOneError("sphere { center <0, 0, 0> radius [[r]] }\nlet r = 1",
                "'r' is used before its let (at 2:5): a name is defined before it is used");
        assertOneError("let r = 1\nlet [[r]] = 2", "'r' is already defined in this scope, at 1:5: a name has one value "
                + "(write another name, or define it in a loop or macro body)");
        assertOneError("let radius = 1 let x = 2 let y = [[radiu]]", "unknown name 'radiu' (did you mean 'radius'?)");
        assertOneError("let [[sin]] = 1", "'sin' is the name of a function: choose another name");
        assertOneError("material m { }\nlet [[m]] = 1", "'m' is the name of a material (defined at 1:10): choose another name");
    }

    @Test
    void aMacroSeesTheNamesDefinedBeforeItNotThoseOfItsCaller() throws Exception {
        SceneError e = assertOneError("macro m() { sphere { center <0, 0, 0> radius [[r]] } }\nlet r = 1\nm()",
                "'r' is used before its let (at 2:5): a name is defined before it is used");
        assertEquals(List.of("in macro 'm' called from test.scene:3:1"), e.chain().stream().map(SceneError.Origin::describe).toList());
        // a name defined before the macro is seen, whatever the caller defines
        Scene s = parse("let r = 1\nmacro m() { sphere { center <0, 0, 0> radius r } }\nfor i in 1 .. 1 { let r = 2  m() }");
        assertEquals(List.of(1.0), radii(s));
    }

    @Test
    void aVariableNamedLikeAFieldOfTheStatementCannotBeUsedInItsBlock() throws Exception {
        assertOneError("let radius = 1\nsphere { center <0, 0, 0> radius [[radius]] }", "'radius' is a field of sphere: "
                + "in its block the word starts that field and cannot name a value (rename the variable)");
        // elsewhere it is a name like any other
        Scene s = parse("let radius = 2\nlet c = <radius, 0, 0>\nsphere { center c  radius 1 }");
        assertEquals(List.of(new Vec3(2, 0, 0)), centers(s));
    }

    @Test
    void valuesSideBySideEndAtTheNextFieldsName() throws Exception {
        // `scale -1` is a field of its own, not `... - 1`
        Scene s = parse("triangle { vertices <-1, 0, 0> <1, 0, 0> <0, 1, 0>  translate <1, 0, 0>  scale -1 }");
        assertEquals(1, s.objects().size());
        Scene t = parse("let a = <0, 0, 0>  let b = <1, 0, 0>  let c = <0, 1, 0>\ntriangle { vertices a b c }");
        assertEquals(1, t.objects().size());
        assertOneError("sphere { center <0, 0, 0>  radius 1 + 1  [[radiu]] -2 }",
                "unknown field 'radiu' in sphere (did you mean 'radius'?)");
    }

    // ------------------------------------------------------------------------------- loops

    @Test
    void aLoopRunsFromItsFirstToItsLastValueInclusive() throws Exception {
        assertEquals(List.of(0.0, 1.0, 2.0, 3.0), centers(parse("for i in 0 .. 3 { sphere { center <i, 0, 0>  radius 1 } }"))
                .stream().map(Vec3::x).toList());
        assertEquals(List.of(0.0, 1.0, 2.0, 3.0), centers(parse("for i in 0..3 { sphere { center <i, 0, 0>  radius 1 } }"))
                .stream().map(Vec3::x).toList());
        assertEquals(List.of(3.0, 1.0, -1.0), centers(parse("for i in 3 .. -1 step -2 { sphere { center <i, 0, 0>  radius 1 } }"))
                .stream().map(Vec3::x).toList());
        // a decimal step reaches its end exactly
        List<Double> tenths = centers(parse("for t in 0 .. 1 step 0.1 { sphere { center <t, 0, 0>  radius 1 } }"))
                .stream().map(Vec3::x).toList();
        assertEquals(11, tenths.size());
        assertEquals(1.0, tenths.get(10), 0.0);
        assertEquals(0.7000000000000001, tenths.get(7), 0.0); // 0 + 7 * 0.1, not a sum of ten steps
    }

    @Test
    void anEmptyLoopIsAWarningAndAStepOfZeroAnError() throws Exception {
        assertEquals(List.of("1:1: the loop runs no time: 3 .. 0 is empty with step 1 (to count down, write step -1)"),
                warnings("for i in 3 .. 0 { sphere { center <i, 0, 0>  radius 1 } }"));
        assertEquals(List.of("1:22: step must not be 0: the loop would never end"),
                positioned("for i in 0 .. 3 step 0 { }"));
        assertEquals(List.of("1:15: a loop's to must be a number, found a vector"), positioned("for i in 0 .. <1, 2, 3> { }"));
    }

    @Test
    void aLoopOfMoreThanTenMillionIterationsIsRefusedBeforeItRuns() {
        List<SceneError> e = errors("for i in 1 .. 10000001 { sphere { center <i, 0, 0>  radius 1 } }");
        assertEquals(1, e.size());
        assertEquals("the loop runs more than 10000000 times (10000001): at most 10000000 iterations are allowed",
                e.get(0).message());
        assertEquals(1, e.get(0).column());
        assertEquals("for i in 1 .. 10000001".length(), e.get(0).length());
    }

    @Test
    void nestedLoopsAreBoundedInAllToo() {
        List<SceneError> e = errors("for i in 1 .. 10000 { for j in 1 .. 10000 { } }");
        assertEquals(List.of("the scene runs more than 10000000 loop iterations and macro calls in all: stopped here"),
                e.stream().map(SceneError::message).toList());
        assertEquals(23, e.get(0).column());
    }

    @Test
    void anErrorInALoopIsReportedOnceWithTheValuesOfTheFirstIterationThatErrs() {
        // the whole expression is underlined; its first bad value is 3 - 3 = 0
        assertOneError("for i in 1 .. 20000 { sphere { center <0, 0, 0>  radius [[3 - i]] } }",
                "radius must be positive, found 0");
        // two places, each once
        assertEquals(List.of("1:54: radius must be positive, found -1", "1:66: unknown material 'x'"),
                positioned("for i in 1 .. 100 { sphere { center <0, 0, 0> radius -i material x } }"));
    }

    @Test
    void aLoopOfTenMillionIterationsThatErrsInEachGivesOneErrorAndStopsEarly() {
        SceneException e = org.junit.jupiter.api.Assertions.assertThrows(SceneException.class,
                () -> SceneSources.compile("for i in 1 .. 10000000 { sphere { center <0, 0, 0>  radius -i } }"));
        assertEquals(List.of("1:60: radius must be positive, found -1"),
                e.errors().stream().map(x -> x.line() + ":" + x.column() + ": " + x.message()).toList());
        assertEquals(List.of("1:60: this error repeats in every run of its code: the scene stopped being run after "
                        + "100000 repeats"),
                e.warnings().stream().map(x -> x.line() + ":" + x.column() + ": " + x.message()).toList());
    }

    // ------------------------------------------------------------------------- conditions

    @Test
    void conditionsCompareAndCombine() throws Exception {
        String s = """
                let r = 0.3
                if r > 0.25 { sphere { center <1, 0, 0>  radius 1 } } else { sphere { center <2, 0, 0>  radius 1 } }
                if r < 0.25 { sphere { center <3, 0, 0>  radius 1 } } else if r == 0.3 { sphere { center <4, 0, 0>  radius 1 } }
                if not r >= 1 and (r != 0 or r <= -1) { sphere { center <5, 0, 0>  radius 1 } }
                if r > 1 or r < 0 and r == 0.3 { sphere { center <6, 0, 0>  radius 1 } }
                if <1, 2, 3> == <1, 2, 3> and "a" != "b" { sphere { center <7, 0, 0>  radius 1 } }
                """;
        // `and` binds tighter than `or`: the fifth condition is r > 1 or (r < 0 and ...), false
        assertEquals(List.of(1.0, 4.0, 5.0, 7.0), centers(parse(s)).stream().map(Vec3::x).toList());
        assertEquals(List.of("1:4: cannot compare a vector with a number: < compares two numbers"),
                positioned("if <1, 2, 3> < 1 { }"));
    }

    // ------------------------------------------------------------------------------ macros

    @Test
    void aMacroMakesStatementsFromItsValues() throws Exception {
        Scene s = parse("""
                material stone { }
                macro pillar(x, h, m) {
                    sphere { center <x, h, -4>  radius 0.5  material m }
                }
                pillar(-2, 3, stone)  pillar(2, 1, stone)
                """);
        assertEquals(List.of(new Vec3(-2, 3, -4), new Vec3(2, 1, -4)), centers(s));
    }

    @Test
    void aMacroMayCallItselfUntilItStops() throws Exception {
        Scene s = parse("""
                macro tower(n) {
                    sphere { center <0, n, 0>  radius 0.5 }
                    if n > 1 { tower(n - 1) }
                }
                tower(5)
                """);
        assertEquals(List.of(5.0, 4.0, 3.0, 2.0, 1.0), centers(s).stream().map(Vec3::y).toList());
    }

    @Test
    void aMacroThatDoesNotStopIsAnErrorWithItsCallChain() {
        List<SceneError> e = errors("macro f(n) {\n  f(n + 1)\n}\nf(1)");
        assertEquals(1, e.size());
        SceneError err = e.get(0);
        assertEquals("macro f is called more than 100 calls deep: a macro that calls itself must stop (by an if) before that",
                err.message());
        assertEquals(2, err.line());
        assertEquals(3, err.column());
        assertEquals(100, err.chain().size());
        assertEquals("in macro 'f' called from test.scene:2:3 (n = 100)", err.chain().get(0).describe());
        assertEquals("in macro 'f' called from test.scene:4:1 (n = 1)", err.chain().get(99).describe());
        String formatted = err.format();
        assertTrue(formatted.contains("\n  ... 89 more ...\n"), formatted);
        assertEquals(2 + 1 + 12, formatted.split("\n").length, formatted); // message, line, carets, 12 chain lines
    }

    @Test
    void anErrorInAMacroNamesTheCallAndItsValues() {
        List<SceneError> e = errors("""
                macro pillar(x, h) {
                    sphere { center <x, -1, -4>  radius h - 3.2 }
                }

                pillar(-2, 3)
                """);
        assertEquals(1, e.size());
        assertEquals("""
                test.scene:2:41: radius must be positive, found -0.20000000000000018
                        sphere { center <x, -1, -4>  radius h - 3.2 }
                                                            ^^^^^^^
                  in macro 'pillar' called from test.scene:5:1 (x = -2, h = 3)""", e.get(0).format());
    }

    @Test
    void macroCallsAreChecked() {
        assertOneError("macro m(a, b) { }\n[[m(1)]]", "macro m takes 2 values (a, b), found 1");
        assertOneError("macro pillar(x) { }\n[[pilar]](1)", "unknown macro 'pilar' (did you mean 'pillar'?)");
        assertOneError("[[m]]()\nmacro m() { }", "unknown macro 'm': it is defined later, at 2:7; a macro must be defined "
                + "before it is called");
        assertOneError("let r = 1\n[[r]]()", "'r' is a value, not a macro: only a macro is called with (...)");
        assertOneError("macro m() { }\nlet x = 1 + [[m]]", "'m' is a macro: it makes statements and has no value (call it "
                + "on its own, m(...))");
        assertOneError("macro m(a, [[a]]) { }", "duplicate parameter 'a' of macro m");
    }

    @Test
    void aLoopCallingAMacroReportsItsErrorOnceWithTheFirstValues() {
        List<SceneError> e = errors("macro m(r) { sphere { center <0, 0, 0>  radius r } }\nfor i in -3 .. 3 { m(i) }");
        assertEquals(1, e.size());
        assertEquals(List.of("in macro 'm' called from test.scene:2:20 (r = -3)"),
                e.get(0).chain().stream().map(SceneError.Origin::describe).toList());
    }

    @Test
    void statementsOfTheTopLevelStayAtTheTopLevel() {
        assertOneError("for i in 1 .. 2 { [[camera]] { fov 30 } }", "duplicate camera statement: a scene has at most "
                + "one (the first is at 1:19, by an earlier run of this code)");
        assertOneError("for i in 1 .. 3 { material [[m]] { } }", "duplicate material 'm' (the first is defined at 1:28, by "
                + "an earlier run of this code)");
    }
}
