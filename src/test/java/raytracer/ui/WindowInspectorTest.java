package raytracer.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Point;
import org.assertj.swing.core.MouseButton;
import org.junit.jupiter.api.Test;
import raytracer.math.Rgb;
import raytracer.render.ShadingTrace;
import raytracer.render.ShadingTrace.Visibility;

class WindowInspectorTest extends WindowTestSupport {

    /**
     * Pixel (31, 23) of the 63 x 47 head-on scene looks straight down -z at (0, 0, 1) of the unit
     * sphere, where N = L = H = (0, 0, 1): ambient kd Ia C = 0.1 C, diffuse kd (N.L) I C = 0.5 C,
     * specular ks (N.H)^n I C = 0.5 C, and the reflection goes up into the black background;
     * C = (1, 0.5, 0.25), so the pixel is 1.1 C = (1.1, 0.55, 0.275).
     */
    @Test
    void clickingAPixelShowsEachTermOfTheFormula() throws Exception {
        Rendering r = openAndRender(scene("head-on.scene", HEAD_ON));
        Point p = pointOf(31, 23);

        robot.moveMouse(frame.view(), p);
        await("the pixel to be shown", () -> edt(() -> frame.status().pixel.getText()).startsWith("x 31  y 23"),
                RENDER_TIMEOUT);
        assertThat(edt(() -> frame.status().pixel.getText())).isEqualTo("x 31  y 23  ·  RGB 1.100 0.550 0.275  ·  255 140 70");

        robot.click(frame.view(), p, MouseButton.LEFT_BUTTON, 1);
        await("the inspector to show the pixel", () -> edt(() -> frame.inspector().shown()) != null, RENDER_TIMEOUT);

        InspectorReport.Pixel shown = edt(() -> frame.inspector().shown());
        assertThat(shown.x()).isEqualTo(31);
        assertThat(shown.y()).isEqualTo(23);
        ShadingTrace t = shown.trace();
        assertThat(t.bounces()).hasSize(2);
        assertThat(t.bounces().get(0).kind()).isEqualTo("sphere");
        assertThat(t.bounces().get(0).lights()).singleElement()
                .satisfies(l -> assertThat(l.visibility()).isEqualTo(Visibility.VISIBLE));
        assertThat(t.bounces().get(1).missed()).isTrue();
        // the inspector's terms add up to the very value the render put in the pixel
        assertThat(t.sum()).isEqualTo(new Rgb(r.framebuffer().get(31, 23, 0), r.framebuffer().get(31, 23, 1),
                r.framebuffer().get(31, 23, 2)));

        String text = edt(() -> frame.inspector().text()).replaceAll("[\\s\\u00a0]+", " ");
        assertThat(text).contains("Pixel (31, 23)")
                .contains("Primary ray: sphere (object 1)")
                .contains("t = 4.0000 at <0.0000, 0.0000, 1.0000>")
                .contains("normal N <0.0000, 0.0000, 1.0000>")
                .contains("ambient ■ 0.1000 0.0500 0.0250 kd Ia C")
                .contains("light 1 visible, N·L 1.0000, N·H 1.0000")
                .contains("diffuse ■ 0.5000 0.2500 0.1250 kd (N·L) I C")
                .contains("specular ■ 0.5000 0.2500 0.1250 ks (N·H)n I C")
                .contains("Reflection 1: no hit")
                .contains("weight 0.5000 0.2500 0.1250")
                .contains("colour ■ 1.1000 0.5500 0.2750 (clamped to 1 in the image)");
        assertThat(edt(() -> frame.view().image())).isSameAs(r.image);
    }

    /**
     * A glass ball (kt 0.8, ior 1.5) in front of a wall, under a point light and an area light of
     * 2 x 2 samples: the centre pixel's tree holds the primary ray, its reflection and its
     * refraction through the ball, and the inspector's terms add up to the rendered pixel.
     */
    @Test
    void theInspectorShowsTheTreeOfRaysOfAGlassBall() throws Exception {
        Rendering r = openAndRender(scene("glass.scene", """
                image  { width 41  height 31 }
                render { depth 4 }
                ambient 0.1
                light point { position <2, 3, 3>  intensity 0.7  attenuation <1, 0, 0.01> }
                light area  { position <-2, 4, 2>  u <1, 0, 0>  v <0, 0, 1>  samples 2  intensity 0.4 }
                material glass { color rgb(1, 0.9, 0.8)  kd 0  ks 0.1  n 100  kt 0.8  ior 1.5 }
                material wall  { color rgb(0.6, 0.7, 0.9)  kd 0.9 }
                sphere { center <0, 0, 0>  radius 1  material glass }
                plane  { point <0, 0, -3>  normal <0, 0, 1>  material wall }
                """));
        Point p = pointOf(20, 15);
        robot.click(frame.view(), p, MouseButton.LEFT_BUTTON, 1);
        await("the inspector to show the pixel", () -> edt(() -> frame.inspector().shown()) != null, RENDER_TIMEOUT);
        ShadingTrace t = edt(() -> frame.inspector().shown()).trace();
        assertThat(t.bounces().get(0).kind()).isEqualTo("sphere");
        assertThat(t.bounces()).anySatisfy(b -> assertThat(b.branch()).isEqualTo(ShadingTrace.Branch.REFRACTION));
        assertThat(t.bounces()).anySatisfy(b -> assertThat(b.kind()).isEqualTo("plane"));
        assertThat(t.sum()).isEqualTo(new Rgb(r.framebuffer().get(20, 15, 0), r.framebuffer().get(20, 15, 1),
                r.framebuffer().get(20, 15, 2)));
        String text = edt(() -> frame.inspector().text()).replaceAll("[\\s\\u00a0]+", " ");
        assertThat(text).contains("Tree of rays")
                .contains("#1 Primary ray: sphere (object 1)")
                .contains("Refraction 1: sphere (object 1)")
                .contains("entering the object")
                .contains("light 2 sample 4")
                .contains("+ kt C Crefr");
    }
}
