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
}
