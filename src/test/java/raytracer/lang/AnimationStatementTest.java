package raytracer.lang;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import raytracer.scene.Animation;
import raytracer.scene.Frame;

/** {@code animation { frames N  fps F }}: the scene's frames and their rate. */
class AnimationStatementTest {

    private static Animation animation(String text) throws SceneException {
        return SceneParser.parse(text, "a.scene", Path.of(".")).settings().animation();
    }

    @Test
    void theStatementSetsTheFramesAndTheRate() throws SceneException {
        assertEquals(new Animation(48, 24), animation("animation { frames 48  fps 24 }"));
        assertEquals(new Animation(12, 24), animation("animation { frames 12 }"));
        assertEquals(new Animation(1, 12.5), animation("animation { fps 12.5 }"));
        assertEquals(Animation.STILL, animation("sphere { center <0, 0, -3>  radius 1 }"));
    }

    @Test
    void everyFrameOfAnAnimationIsBuiltFromTheSameText() throws SceneException {
        String text = "animation { frames 5 }\nsphere { center <0, 0, -3>  radius 1 }";
        for (int k = 1; k <= 5; k++) {
            assertEquals(new Animation(5, 24),
                    SceneParser.parse(text, "a.scene", SceneFiles.of(java.util.Map.of()), new Frame(k, 5)).settings()
                            .animation());
        }
    }

    @Test
    void badValuesAreReportedAtTheirPlace() {
        SceneException e = assertThrows(SceneException.class, () -> animation("animation { frames 0  fps -2 }"));
        assertEquals(2, e.errors().size(), e.errors().toString());
        assertTrue(e.errors().get(0).format().startsWith("a.scene:1:20:"), e.errors().get(0).format());
        assertTrue(e.errors().get(0).message().contains("frames"), e.errors().get(0).message());
        assertTrue(e.errors().get(1).message().contains("fps must lie in (0, 1000]"), e.errors().get(1).message());
        SceneException twice = assertThrows(SceneException.class,
                () -> animation("animation { frames 2 }\nanimation { frames 3 }"));
        assertTrue(twice.errors().get(0).format().startsWith("a.scene:2:1:"), twice.errors().toString());
    }
}
