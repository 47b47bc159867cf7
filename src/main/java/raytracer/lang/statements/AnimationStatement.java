package raytracer.lang.statements;

import java.util.List;
import raytracer.lang.Fields;
import raytracer.lang.SceneSettings;
import raytracer.lang.SettingKind;
import raytracer.scene.Animation;

/**
 * {@code animation { frames N  fps F }}: the scene is an animation of N frames, played F times a
 * second (a GIF's frame delay); without it the scene is a still. Frames are numbered from 1.
 */
public final class AnimationStatement implements SettingKind {

    @Override
    public String keyword() {
        return "animation";
    }

    @Override
    public List<String> fields() {
        return List.of("frames", "fps");
    }

    @Override
    public void build(Fields f, SceneSettings settings) {
        Integer frames = f.integer("frames", Animation.STILL.frames(), 1, Animation.MAX_FRAMES);
        Double fps = f.number("fps", Animation.DEFAULT_FPS, v -> v > 0 && v <= Animation.MAX_FPS,
                "must lie in (0, " + (int) Animation.MAX_FPS + "]");
        if (f.ok()) {
            settings.animation(new Animation(frames, fps));
        }
    }
}
