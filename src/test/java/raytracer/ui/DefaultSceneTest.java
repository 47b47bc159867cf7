package raytracer.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Map;
import java.util.stream.Collectors;
import org.junit.jupiter.api.Test;
import raytracer.lang.SceneParser;
import raytracer.scene.Scene;
import raytracer.shading.WhittedMaterial;
import raytracer.scene.SceneObject;

/** The scene the window opens without a file is bundled, valid, and the showcase it claims to be. */
class DefaultSceneTest {

    static String text() throws Exception {
        try (InputStream in = MainFrame.class.getResourceAsStream(MainFrame.DEFAULT_SCENE_RESOURCE)) {
            assertThat(in).as("bundled default scene").isNotNull();
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        }
    }

    @Test
    void isAValidShowcaseOfTheModel() throws Exception {
        Scene s = SceneParser.parse(text(), MainFrame.DEFAULT_SCENE_NAME, Path.of(""));
        Map<String, Long> kinds = s.objects().stream().collect(Collectors.groupingBy(SceneObject::kind,
                Collectors.counting()));
        assertThat(kinds).containsEntry("plane", 1L);
        assertThat(kinds.get("sphere")).isGreaterThanOrEqualTo(5);
        assertThat(kinds.get("triangle")).isGreaterThanOrEqualTo(3);
        assertThat(s.lights()).hasSizeGreaterThanOrEqualTo(3);
        // coloured lights: not every light is grey
        assertThat(s.lights()).anySatisfy(l -> assertThat(l.intensity().r()).isNotEqualTo(l.intensity().b()));
        // mirror reflections
        assertThat(s.settings().depth()).isGreaterThanOrEqualTo(3);
        assertThat(s.objects()).anySatisfy(o -> assertThat(((WhittedMaterial) o.material()).ks()).isGreaterThan(0.8));
        assertThat(s.settings().width()).isEqualTo(640);
        assertThat(s.settings().height()).isEqualTo(480);
    }
}
