package raytracer.lang;

import static org.junit.jupiter.api.Assertions.assertAll;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;
import static raytracer.lang.SceneSources.errors;
import static raytracer.lang.SceneSources.parse;
import static raytracer.lang.SceneSources.positioned;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import raytracer.geometry.Box;
import raytracer.geometry.Composite;
import raytracer.geometry.Cone;
import raytracer.geometry.Csg;
import raytracer.geometry.Cylinder;
import raytracer.geometry.Disc;
import raytracer.geometry.LeafHit;
import raytracer.geometry.Ray;
import raytracer.geometry.Sphere;
import raytracer.geometry.Transformed;
import raytracer.math.Vec3;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.Material;
import raytracer.shading.WhittedMaterial;

/**
 * The statements of the new objects: boxes, cylinders, cones, discs, tori, constructive solid
 * geometry, definitions and instances; their transforms, the inheritance of materials, and their
 * errors at the right place.
 */
class ObjectStatementsTest {

    static final String MATERIALS = "material red { color rgb(1, 0, 0) }\nmaterial blue { color rgb(0, 0, 1) }\n";

    static Material red(Scene s) {
        return new WhittedMaterial(new raytracer.math.Rgb(1, 0, 0), 1, 0, 1);
    }

    static Material blue() {
        return new WhittedMaterial(new raytracer.math.Rgb(0, 0, 1), 1, 0, 1);
    }

    @Test
    void everyShapeWithItsFields() throws Exception {
        Scene s = parse("""
                box      { min <-1, -1, -1>  max <1, 1, 1> }
                cylinder { base <0, -1, 0>  cap <0, 1, 0>  radius 0.5 }
                cylinder { base <0, -1, 0>  cap <0, 1, 0>  radius 0.5  open }
                cone     { base <0, -1, 0>  base_radius 1  cap <0, 1, 0>  cap_radius 0 }
                cone     { base <0, -1, 0>  base_radius 1  cap <0, 1, 0>  open }
                disc     { center <0, 0, 0>  normal <0, 1, 0>  radius 2  hole 0.5 }
                torus    { major 1  minor 0.25 }
                """);
        List<SceneObject> o = s.objects();
        assertInstanceOf(Box.class, o.get(0).shape());
        assertTrue(!((Cylinder) o.get(1).shape()).isOpen() && ((Cylinder) o.get(2).shape()).isOpen());
        assertTrue(!((Cone) o.get(3).shape()).isOpen() && ((Cone) o.get(4).shape()).isOpen());
        assertEquals(0.5, ((Disc) o.get(5).shape()).hole());
        assertEquals("torus", o.get(6).kind());
        // The torus about the y axis at the origin: down onto its tube at x = 1, t = 5 - 0.25.
        assertEquals(4.75, o.get(6).shape().intersect(new Ray(1, 5, 0, 0, -1, 0), Double.POSITIVE_INFINITY, 0), 1e-14);
        for (SceneObject x : o) {
            assertSame(Material.DEFAULT, x.material());
        }
    }

    @Test
    void transformsOnEveryObject() throws Exception {
        Scene s = parse("""
                box    { min <0, 0, 0>  max <1, 1, 1>  scale <2, 3, 4>  translate <1, 0, 0> }
                box    { min <0, 0, 0>  max <1, 1, 1>  rotate <0, 0, 30> }
                sphere { center <0, 0, 0>  radius 1  scale <2, 1, 1> }
                sphere { center <0, 0, 0>  radius 1  scale 2  rotate <10, 20, 30> }
                cylinder { base <0, 0, 0>  cap <0, 1, 0>  radius 1  scale <1, 1, 3> }
                torus  { major 1  minor 0.1  translate <0, 5, 0> }
                """);
        List<SceneObject> o = s.objects();
        // Scale then translate moves the box exactly: (1..3, 0..3, 0..4).
        Box b = assertInstanceOf(Box.class, o.get(0).shape());
        assertEquals(new Vec3(1, 0, 0), b.min());
        assertEquals(new Vec3(3, 3, 4), b.max());
        assertInstanceOf(Transformed.class, o.get(1).shape());
        // An ellipsoid of semi-axes (2, 1, 1): from (5, 0, 0) towards -x, t = 3.
        assertEquals(3, o.get(2).shape().intersect(new Ray(5, 0, 0, -1, 0, 0), Double.POSITIVE_INFINITY, 0), 1e-14);
        assertEquals(2, assertInstanceOf(Sphere.class, o.get(3).shape()).radius(), 1e-12);
        assertInstanceOf(Transformed.class, o.get(4).shape());
        assertEquals(0.1, o.get(5).shape().intersect(new Ray(1, 5.2, 0, 0, -1, 0), Double.POSITIVE_INFINITY, 0), 1e-14);
    }

    @Test
    void csgChildrenTakeTheGroupsMaterialAndTransform() throws Exception {
        Scene s = parse(MATERIALS + """
                union { cylinder { base <0, 0, 0>  cap <0, 1, 0>  radius 0.5 }
                        sphere { center <0, 1, 0>  radius 0.5  material red }
                        material blue  translate <0, 1, 0> }
                difference { box { min <-1, -1, -1>  max <1, 1, 1> }  sphere { center <0, 0, 0>  radius 1.3 } }
                """);
        SceneObject u = s.objects().get(0);
        assertEquals("union", u.kind());
        assertEquals(List.of(blue(), red(s)), u.leafMaterials());
        // Moved up by 1: the sphere's top at y = 2.5, hit from above at t = 2.5.
        LeafHit w = new LeafHit();
        assertEquals(2.5, ((Composite) u.shape()).intersect(new Ray(0, 5, 0, 0, -1, 0), Double.POSITIVE_INFINITY, w), 1e-14);
        assertEquals(1, w.leaf);
        SceneObject d = s.objects().get(1);
        assertInstanceOf(Csg.class, d.shape());
        assertEquals(List.of(Material.DEFAULT, Material.DEFAULT), d.leafMaterials());
    }

    @Test
    void nestedToAnyDepth() throws Exception {
        Scene s = parse(MATERIALS + """
                difference {
                  intersection { box { min <-1, -1, -1>  max <1, 1, 1> }  sphere { center <0, 0, 0>  radius 1.4 } }
                  union { sphere { center <0, 0, 1.1>  radius 0.2  material red }
                          difference { sphere { center <1.1, 0, 0>  radius 0.3 }  sphere { center <1.1, 0, 0>  radius 0.1 } } }
                  material blue rotate <0, 90, 0> }
                """);
        SceneObject d = s.objects().get(0);
        assertEquals(5, d.leafCount());
        assertEquals(List.of(blue(), blue(), red(s), blue(), blue()), d.leafMaterials());
    }

    @Test
    void instancesShareTheirGroupAndTakeTheirMaterial() throws Exception {
        Scene s = parse(MATERIALS + """
                define pawn { union { sphere { center <0, 0.8, 0>  radius 0.2 }
                                      cone { base <0, 0, 0>  base_radius 0.3  cap <0, 0.7, 0>  cap_radius 0.1  material red } } }
                object pawn { translate <1, 0, -2>  material blue }
                object pawn { translate <-1, 0, -2> }
                define pair { object pawn { translate <-0.5, 0, 0> }  object pawn { translate <0.5, 0, 0>  material red } }
                object pair { scale 2 }
                """);
        List<SceneObject> o = s.objects();
        assertEquals(3, o.size());
        assertEquals("object pawn", o.get(0).kind());
        assertEquals(List.of(blue(), red(s)), o.get(0).leafMaterials());
        assertEquals(List.of(Material.DEFAULT, red(s)), o.get(1).leafMaterials());
        // Both instances see one group: the same shape object inside their transforms.
        assertSame(((Transformed) o.get(0).shape()).shape(), ((Transformed) o.get(1).shape()).shape());
        assertEquals(List.of(Material.DEFAULT, red(s), red(s), red(s)), o.get(2).leafMaterials());
        // The pair scaled by 2: the second pawn's sphere top at x = 1, y = 2 (0.8 + 0.2) * 2.
        assertEquals(3, o.get(2).shape().intersect(new Ray(1, 5, 0, 0, -1, 0), Double.POSITIVE_INFINITY, 0), 1e-13);
    }

    @Test
    void aThousandBunniesShareOneMeshAndOneHierarchy() throws Exception {
        assumeTrue(Files.isReadable(Path.of("../shared/models/stanford-bunny.obj")), "shared models are not present");
        Scene s = SceneParser.parse(Path.of("bench", "bunnies.scene"));
        assertEquals(1001, s.objects().size());
        raytracer.geometry.Shape group = ((Transformed) s.objects().get(1).shape()).shape();
        assertInstanceOf(raytracer.accel.Bvh.class, group);
        for (SceneObject o : s.objects().subList(1, 1001)) {
            assertSame(group, ((Transformed) o.shape()).shape());
        }
    }

    @Test
    void aDefinitionRendersNothing() throws Exception {
        assertEquals(List.of(), parse("define d { sphere { center <0, 0, 0>  radius 1 } }").objects());
    }

    private static Arguments error(String marked, String message) {
        return Arguments.of(marked, message);
    }

    @ParameterizedTest(name = "{1}")
    @MethodSource
    void eachMistakeIsOneErrorAtItsPlace(String marked, String message) {
        MarkedSource m = MarkedSource.of(marked);
        List<SceneError> errors = errors(m.text());
        assertEquals(1, errors.size(), () -> new SceneException(errors).getMessage());
        SceneError e = errors.get(0);
        assertAll(
                () -> assertEquals(message, e.message()),
                () -> assertEquals(m.line(), e.line(), "line"),
                () -> assertEquals(m.column(), e.column(), "column"),
                () -> assertEquals(m.length(), e.length(), "length of the underline"));
    }

    static Stream<Arguments> eachMistakeIsOneErrorAtItsPlace() {
        String solids = " does not enclose a volume: a difference combines solids (spheres, boxes, closed cylinders "
                + "and cones, tori, planes, and unions, intersections and differences of solids)";
        return Stream.of(
                error("box { min <0, 0, 0>  max [[<1, 0, 1>]] }",
                        "every coordinate of max must be larger than min's: the box would be empty"),
                error("cylinder { base <0, 0, 0>  cap [[<0, 0, 0>]]  radius 1 }",
                        "cap must differ from base: the cylinder would have no axis"),
                error("cylinder { base <0, 0, 0>  cap <0, 1, 0>  radius [[-1]] }", "radius must be positive, found -1"),
                error("cylinder { base <0, 0, 0>  cap <0, 1, 0>  radius 1  open [[1]] }",
                        "expected a field name or '}' but found '1'"),
                error("cone { base <0, 0, 0>  base_radius [[0]]  cap <0, 1, 0> }",
                        "base_radius and cap_radius are both 0: the cone would be a line"),
                error("disc { center <0, 0, 0>  normal <0, 1, 0>  radius 1  hole [[1]] }",
                        "hole must be smaller than the radius (1.0): nothing would be left"),
                error("disc { center <0, 0, 0>  normal [[<0, 0, 0>]]  radius 1 }", "normal must not be the zero vector"),
                error("torus { major 1  minor [[2]] }", "minor must be smaller than major (1.0): the tube would cross the axis"),
                error("sphere { center <0, 0, 0>  radius 1  scale [[<1, 0, 1>]] }",
                        "scale must not be zero: it would flatten the shape"),
                error("box { min <0, 0, 0>  max <1, 1, 1>  scale [[1e-300]] }",
                        "invalid transform: transform must be invertible (a scale of zero flattens space)"),
                error("difference { box { min <0, 0, 0>  max <1, 1, 1> }  [[cylinder]] { base <0, 0, 0>  cap <0, 1, 0>  "
                        + "radius 1  open } }", "an open cylinder" + solids),
                error("difference { box { min <0, 0, 0>  max <1, 1, 1> }  [[disc]] { center <0, 0, 0>  normal <0, 1, 0>  "
                        + "radius 1 } }", "a disc" + solids),
                error("difference { [[triangle]] { vertices <0, 0, 0> <1, 0, 0> <0, 1, 0> } }", "a triangle" + solids),
                error("intersection { sphere { center <0, 0, 0>  radius 1 }  [[union]] { disc { center <0, 0, 0>  "
                        + "normal <0, 1, 0>  radius 1 } } }", "a union" + solids.replace("a difference", "an intersection")),
                error("[[difference]] { }", "a difference needs at least one object in its block"),
                error("object [[pawn]] { }", "unknown object 'pawn'"),
                error("object [[pawn]] { }\ndefine pawn { sphere { center <0, 0, 0>  radius 1 } }",
                        "unknown object 'pawn': it is defined later, at 2:8; an object must be defined before "
                                + "it is placed"),
                error("define pawn { sphere { center <0, 0, 0>  radius 1 } }\nobject [[pwan]] { }",
                        "unknown object 'pwan' (did you mean 'pawn'?)"),
                error("define pawn { sphere { center <0, 0, 0>  radius 1 } }\ndefine [[pawn]] { sphere { center <0, 0, 0>  "
                        + "radius 2 } }", "duplicate define 'pawn' (the first is at 1:8)"),
                error("[[object]] { }", "missing name: write object NAME { ... } with the NAME of a define"));
    }

    @Test
    void aMistakeInsideAGroupIsReportedOnceAndTheGroupNotBuilt() {
        assertEquals(List.of("1:81: radius must be positive, found -1"),
                positioned("union { box { min <0, 0, 0>  max <1, 1, 1> }  sphere { center <0, 0, 0>  radius -1 } }"));
    }
}
