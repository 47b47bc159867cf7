package raytracer.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.Map;
import java.util.TreeMap;
import org.junit.jupiter.api.Test;
import raytracer.lang.SceneParser;
import raytracer.render.Framebuffer;
import raytracer.render.Renderer;
import raytracer.scene.Scene;

/** Scenes of scenes/ whose every pixel value the model fixes, checked pixel by pixel. */
class SceneImagesTest {

    private static Framebuffer render(String file, int w, int h) throws Exception {
        Scene s = SceneParser.parse(Path.of("scenes", file));
        return Renderer.render(s.withSettings(s.settings().withSize(w, h)), 2).framebuffer();
    }

    @Test
    void ambientSceneHasExactlyTheFourColoursItsCommentGives() throws Exception {
        Framebuffer fb = render("ambient.scene", 160, 120);
        Map<Integer, Integer> counts = new TreeMap<>();
        for (int y = 0; y < fb.height(); y++) {
            for (int x = 0; x < fb.width(); x++) {
                counts.merge(fb.rgb8(x, y), 1, Integer::sum);
            }
        }
        int black = 0, floor = 102 << 16 | 102 << 8 | 128, left = 102 << 16 | 51 << 8, right = 51 << 8 | 64;
        assertEquals(Map.of(black, counts.get(black), floor, counts.get(floor), left, counts.get(left), right,
                counts.get(right)), counts, "only the four colours of the scene's comment");
        // Where they must be: the centre of each sphere, the bottom row (floor), the top row (sky).
        assertEquals(floor, fb.rgb8(80, 119));
        assertEquals(black, fb.rgb8(80, 0));
        assertEquals(left, fb.rgb8(50, 60));
        assertEquals(right, fb.rgb8(110, 60));
    }

    @Test
    void shadowOnTheFloorHasOnlyTheAmbientTerm() throws Exception {
        // shadows.scene: floor kd 0.8, C 0.9, Ia 0.15: kd Ia C = 0.108 -> 28. The light comes from
        // <-1, 2, 1>, so the big sphere's shadow falls to its lower right, on the floor just below
        // and right of the sphere; lit floor is far brighter.
        Framebuffer fb = render("shadows.scene", 240, 180);
        int shadow = 28 << 16 | 28 << 8 | 28;
        int inShadow = 0;
        for (int y = 90; y < 180; y++) {
            for (int x = 0; x < 240; x++) {
                if (fb.rgb8(x, y) == shadow) {
                    inShadow++;
                }
            }
        }
        assertTrue(inShadow > 100, "shadow pixels with exactly the ambient value: " + inShadow);
        // A lit floor pixel at the bottom centre: ambient + kd (N.L) I C with N.L = 2 / sqrt(6).
        double lit = 0.8 * 0.15 * 0.9 + 0.8 * (2 / Math.sqrt(6)) * 0.9 * 0.9;
        assertEquals(Framebuffer.toByte(lit), fb.rgb8(120, 179) & 0xFF);
    }
}
