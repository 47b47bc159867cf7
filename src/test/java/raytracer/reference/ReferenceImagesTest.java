package raytracer.reference;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import raytracer.lang.SceneParser;
import raytracer.render.Framebuffer;
import raytracer.render.Renderer;
import raytracer.scene.Scene;

/**
 * Every scene of {@code scenes/} and {@code scenes/hard/} (and {@code scenes/room/room.scene}), small, against the image the
 * independent {@link ReferenceTracer} says it should give: the report of docs/test-scenes.md in
 * miniature (TestScenesReport writes it at full size).
 */
class ReferenceImagesTest {

    static List<Path> scenes() throws Exception {
        List<Path> out = new java.util.ArrayList<>();
        for (Path dir : List.of(Path.of("scenes"), Path.of("scenes", "hard"))) {
            if (Files.isDirectory(dir)) {
                try (Stream<Path> s = Files.list(dir)) {
                    s.filter(p -> p.toString().endsWith(".scene")).sorted().forEach(out::add);
                }
            }
        }
        // a scene of several files, in a folder of its own (its materials.scene only defines)
        Path room = Path.of("scenes", "room", "room.scene");
        if (Files.isRegularFile(room)) {
            out.add(room);
        }
        return out;
    }

    /** The scene at most {@code maxWidth} wide (keeping its shape), one sample per pixel. */
    static Scene sized(Path file, int maxWidth) throws Exception {
        Scene s = SceneParser.parse(file);
        int w = s.settings().width(), h = s.settings().height();
        int nw = Math.min(w, maxWidth), nh = Math.max(1, (int) Math.round((double) h * nw / w));
        return s.withSettings(s.settings().withSize(nw, nh).withSampling(1, 0, s.settings().maxSamples()));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("scenes")
    void theProgramGivesTheImageTheReferenceTracerSaysItShould(Path file) throws Exception {
        assumeTrue(Files.isRegularFile(file));
        Scene s = sized(file, 64);
        Framebuffer actual = Renderer.render(s, 2).framebuffer();
        ReferenceTracer reference = new ReferenceTracer(s);
        double[] expected = reference.render(s.settings().width(), s.settings().height());
        Comparison c = Comparison.of(expected, actual);
        System.out.printf("%s: %d of %d pixels differ, %d by more than one step, at most %d%n", file, c.differ(),
                c.pixels(), c.beyondOne(), c.max());
        if (file.getFileName().toString().equals("coplanar.scene")) {
            // Where two surfaces are given by different numbers of one plane, which of them a pixel
            // shows is decided by the rounding of each method's t (hard case 9): there the two
            // tracers differ, on 100 of these 3,072 pixels (3.3%; 3.2% at the file's size).
            assertThat(c.differShare()).as(file + ": pixels that differ").isLessThan(0.035);
            return;
        }
        agrees(file.toString(), c);
    }

    /**
     * The two tracers add the same terms in different orders, so a value within rounding of a
     * step's boundary may fall to either side: one pixel in a thousand may be one step off; none
     * more. (Every scene of scenes/ and scenes/hard/ but coplanar.scene agrees exactly today.)
     */
    private static void agrees(String what, Comparison c) {
        assertThat(c.beyondOne()).as(what + ": pixels more than one step off").isZero();
        assertThat(c.differ()).as(what + ": pixels one step off").isLessThanOrEqualTo(c.pixels() / 1000);
    }

    /**
     * Glass through every kind of surface whose orientation only refraction shows (an opaque
     * surface is shaded from the side the ray comes from whichever way its normal points): a glass
     * box with a spherical bubble (a difference: the bubble's wall, whose normal points into the
     * hole, is where a ray leaves the glass), a dome (a sphere cut by a plane, the half-space
     * opposite its normal), a turned torus, an ellipsoid, an open cylinder and a tilted disc (each
     * entered from the side its normal points away from), before coloured bars, with shadows
     * through them all.
     */
    @Test
    void glassThroughCsgTransformsTheTorusAndOpenShapes() throws Exception {
        String text = """
                image    { width 96  height 72 }
                camera   { position <0, 2.4, 6.5>  look_at <0, 0.6, 0>  fov 48 }
                render   { depth 6 }
                ambient  0.25
                background rgb(0.3, 0.45, 0.7)
                light directional { direction <-0.5, 1.5, 1>  intensity 0.8 }
                material glass { color rgb(0.95, 0.97, 1)  kd 0.05  ks 0.05  n 80  kt 0.9  ior 1.5 }
                material amber { color rgb(1, 0.8, 0.5)  kd 0.05  ks 0.05  n 80  kt 0.85  ior 1.33  fresnel "schlick" }
                material floor { color rgb(0.8, 0.8, 0.75)  kd 0.8 }
                material red   { color rgb(0.9, 0.2, 0.2)  kd 0.8 }
                material green { color rgb(0.2, 0.8, 0.3)  kd 0.8 }
                material blue  { color rgb(0.2, 0.3, 0.9)  kd 0.8 }
                plane { point <0, 0, 0>  normal <0, 1, 0>  material floor }
                box { min <-4, 0, -2.4>  max <-2.4, 2.5, -2.2>  material red }
                box { min <-1.6, 0, -2.4>  max <-0.4, 2.5, -2.2>  material green }
                box { min <0.4, 0, -2.4>  max <1.6, 2.5, -2.2>  material blue }
                box { min <2.4, 0, -2.4>  max <4, 2.5, -2.2>  material red }
                difference {
                  box { min <-0.6, 0.02, -0.6>  max <0.6, 1.2, 0.6> }
                  sphere { center <0.1, 0.6, 0.2>  radius 0.42  material amber }
                  material glass  rotate <0, 20, 0>  translate <-2.1, 0, 0>
                }
                intersection {
                  sphere { center <0, 0, 0>  radius 0.8 }
                  plane { point <0, 0.3, 0>  normal <0, -1, 0> }
                  material glass  translate <0, -0.26, -0.2>
                }
                torus { major 0.5  minor 0.2  rotate <70, 20, 0>  translate <2.1, 0.75, 0>  material glass }
                sphere { center <0, 0, 0>  radius 1  scale <0.55, 0.3, 0.4>  rotate <0, 0, 25>  translate <0, 0.45, 1.7>  material amber }
                cylinder { base <1.2, 0, 1.4>  cap <1.2, 0.8, 1.4>  radius 0.3  open  material glass }
                disc { center <-1.2, 0.55, 1.4>  normal <0.3, 0.2, 1>  radius 0.4  hole 0.1  material amber }
                """;
        Scene s = SceneParser.parse(text, "glass.scene", Path.of("."));
        Framebuffer actual = Renderer.render(s, 2).framebuffer();
        double[] expected = new ReferenceTracer(s).render(s.settings().width(), s.settings().height());
        Comparison c = Comparison.of(expected, actual);
        System.out.printf("glass: %d of %d pixels differ, %d by more than one step, at most %d%n", c.differ(),
                c.pixels(), c.beyondOne(), c.max());
        agrees("glass", c);
    }
}
