package raytracer.lang;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static raytracer.lang.SceneSources.parse;
import static raytracer.lang.SceneSources.positioned;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import raytracer.geometry.Box;
import raytracer.geometry.Cone;
import raytracer.geometry.Cylinder;
import raytracer.geometry.Disc;
import raytracer.geometry.Ray;
import raytracer.geometry.Torus;
import raytracer.math.Vec3;
import raytracer.scene.Scene;

/**
 * The objects of the language (box, cylinder, cone, disc, torus, union, intersection, difference,
 * define and object) in a program: their fields take expressions like every other kind, groups
 * take loops, conditions and macro calls in their blocks, and their errors come with the chain
 * that led to them. Expected values are worked out by hand from the program's text.
 */
class ProgramObjectsTest {

    @TempDir
    Path dir;

    @Test
    void theFieldsOfEveryNewObjectAreExpressions() throws Exception {
        Scene s = parse("""
                let s = 0.5
                let h = 2 ^ 2
                box      { min <-s, 0, -s>  max <s, 2 * s, s> }
                cylinder { base <0, 0, 0>  cap <0, h, 0>  radius s / 2  open }
                cone     { base <0, 0, 0>  base_radius sqrt(4)  cap <0, h - 1, 0>  cap_radius max(0, -1) }
                disc     { center <0, 0, 0>  normal <0, 1, 0>  radius 3 * s  hole s / 5 }
                torus    { major 2 * s  minor s / 4 }
                """);
        Box box = (Box) s.objects().get(0).shape();
        assertEquals(new Vec3(-0.5, 0, -0.5), box.min());
        assertEquals(new Vec3(0.5, 1, 0.5), box.max());
        Cylinder c = (Cylinder) s.objects().get(1).shape();
        assertEquals(0.25, c.radius());
        assertTrue(c.isOpen());
        Cone cone = (Cone) s.objects().get(2).shape();
        assertEquals(2.0, cone.baseRadius());
        assertEquals(0.0, cone.capRadius());
        Disc d = (Disc) s.objects().get(3).shape();
        assertEquals(1.5, d.radius());
        assertEquals(0.1, d.hole());
        Torus t = (Torus) s.objects().get(4).shape();
        assertEquals(1.0, t.major());
        assertEquals(0.125, t.minor());
    }

    @Test
    void theIssuesPillarsAreCylindersMadeByAMacro() throws Exception {
        Scene s = parse("""
                material stone { color rgb(0.7, 0.7, 0.65) }
                macro pillar(x, h) {
                  cylinder { base <x, -1, -4>  cap <x, -1 + h, -4>  radius 0.2  material stone }
                }
                pillar(-2, 3)  pillar(2, 3)
                """);
        assertEquals(2, s.objects().size());
        // a ray straight down at x = 2, z = -4 meets the second pillar's top disc at y = -1 + 3 = 2
        Ray down = new Ray(2, 10, -4, 0, -1, 0);
        assertEquals(8, s.objects().get(1).shape().intersect(down, Double.POSITIVE_INFINITY, 0), 1e-12);
        assertEquals(Double.POSITIVE_INFINITY, s.objects().get(0).shape().intersect(down, Double.POSITIVE_INFINITY, 0));
    }

    @Test
    void aGroupsBlockRunsLoopsConditionsAndMacroCalls() throws Exception {
        Scene s = parse("""
                macro bead(x) { sphere { center <x, 0, 0>  radius 0.4 } }
                union {
                  for i in 0 .. 4 {
                    if i != 2 { bead(i) } else { box { min <1.6, -0.4, -0.4>  max <2.4, 0.4, 0.4> } }
                  }
                }
                define row { for i in 1 .. 3 { sphere { center <i, 0, 0>  radius 0.3 } } }
                object row { translate <0, 2, 0> }
                """);
        assertEquals(2, s.objects().size());
        // the union: beads at x = 0, 1, 3, 4 and a box at 2; a ray along the x axis from the left
        // meets the first bead at x = -0.4
        Ray right = new Ray(-10, 0, 0, 1, 0, 0);
        assertEquals(9.6, s.objects().get(0).shape().intersect(right, Double.POSITIVE_INFINITY, 0), 1e-12);
        // the instance, moved up by 2: its first sphere (x = 1, radius 0.3) from below at y = 1.7
        Ray up = new Ray(1, -10, 0, 0, 1, 0);
        assertEquals(11.7, s.objects().get(1).shape().intersect(up, Double.POSITIVE_INFINITY, 0), 1e-12);
    }

    @Test
    void aGroupWhoseLoopMakesNothingNeedsAnObject() {
        assertEquals(List.of("1:1: a union needs at least one object in its block"),
                positioned("union { for i in 1 .. 0 { sphere { center <i, 0, 0>  radius 1 } } }"));
    }

    @Test
    void anErrorInAnObjectOfAnIncludedMacroNamesTheCallAndTheInclude() throws Exception {
        Files.writeString(dir.resolve("pillars.scene"), """
                material stone { }

                macro pillar(x, h) {
                  cylinder { base <x, -1, -4>  cap <x, -1 + h, -4>  radius h - 3.2  material stone }
                }
                """);
        Path scene = Files.writeString(dir.resolve("scene.scene"), """
                let r = 0.5
                include "pillars.scene"
                pillar(-2, 3)
                """);
        List<SceneError> e = assertThrows(SceneException.class, () -> SceneParser.parse(scene)).errors();
        assertEquals(1, e.size());
        // "  cylinder { base <x, -1, -4>  cap <x, -1 + h, -4>  radius " is 59 characters
        assertEquals(dir.resolve("pillars.scene") + ":4:60: radius must be positive, found -0.20000000000000018\n"
                + "      cylinder { base <x, -1, -4>  cap <x, -1 + h, -4>  radius h - 3.2  material stone }\n"
                + "    " + " ".repeat(59) + "^^^^^^^\n"
                + "  in macro 'pillar' called from " + scene + ":3:1 (x = -2, h = 3)\n"
                + "  in file included from " + scene + ":2:1", e.get(0).format());
    }

    @Test
    void aDefinitionInALoopIsDefinedOnce() {
        assertEquals(List.of("1:26: duplicate define 'd' (the first is at 1:26, by an earlier run of this code)"),
                positioned("for i in 1 .. 2 { define d { sphere { center <i, 0, 0>  radius 1 } } }"));
    }

    @Test
    void anInstanceOfAGroupDefinedLaterSaysWhere() {
        assertEquals(List.of("1:26: unknown object 'd': it is defined later, at 2:8; an object must be defined before "
                + "it is placed"), positioned("for i in 1 .. 3 { object d { } }\ndefine d { sphere { center <0, 0, 0>  radius 1 } }"));
    }

    @Test
    void aCylindersWordsAreNotFlagsElsewhere() throws Exception {
        // open is a flag of cylinders and cones only: a value's name anywhere else (in their blocks
        // it is the flag, as any field's name there)
        Scene s = parse("let open = 1\nlet r = open / 2\ncylinder { base <0, 0, 0>  cap <0, 1, 0>  radius r  open }");
        assertInstanceOf(Cylinder.class, s.objects().get(0).shape());
        assertTrue(((Cylinder) s.objects().get(0).shape()).isOpen());
        assertEquals(0.5, ((Cylinder) s.objects().get(0).shape()).radius());
    }

    /** The example of the language's specification, as it is written there, with a materials file. */
    @Test
    void theSpecificationsExampleBuildsItsScene() throws Exception {
        Files.writeString(dir.resolve("materials.scene"), "material chrome { ks 0.8 }\nmaterial stone { kd 0.9 }\n");
        Path scene = Files.writeString(dir.resolve("scene.scene"), """
                let r = 0.5                                   // a number, vector, colour or string
                let base = <0, -1 + r, -3>
                let warm = rgb(1, 0.8 * 0.9, 0.6)
                include "materials.scene"                     // relative to the including file
                for i in 0 .. 9 {                             // inclusive; `step s` optional
                  sphere { center base + <i * 2 * r, 0, -i>  radius r  material chrome }
                }
                if r > 0.25 { light point { position <0, 5, 0>  intensity 0.5 } } else { ambient 0.2 }
                macro pillar(x, h) {
                  cylinder { base <x, -1, -4>  cap <x, -1 + h, -4>  radius 0.2  material stone }
                }
                pillar(-2, 3)  pillar(2, 3)
                """);
        SceneParser.Result r = SceneParser.compile(scene, raytracer.scene.Frame.STILL);
        Scene s = r.scene();
        assertEquals(List.of(), r.warnings());
        // ten spheres, then the two pillars; r > 0.25, so the point light and no ambient
        assertEquals(12, s.objects().size());
        assertEquals(1, s.lights().size());
        // the sphere of i = 9: base + <9, 0, -9> = <9, -0.5, -12>
        assertEquals(new Vec3(9, -0.5, -12), ((raytracer.geometry.Sphere) s.objects().get(9).shape()).center());
        assertInstanceOf(Cylinder.class, s.objects().get(10).shape());
    }
}
