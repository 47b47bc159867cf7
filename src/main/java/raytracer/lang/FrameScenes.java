package raytracer.lang;

import raytracer.scene.Frame;
import raytracer.scene.Scene;

/**
 * A scene as a function of the frame: what an animation is rendered from. {@link SceneSource}
 * builds the frames of a scene file; tests build them in code. The scene of {@link Frame#STILL}
 * says in its settings' {@link raytracer.scene.Animation} how many frames there are.
 */
@FunctionalInterface
public interface FrameScenes {

    /**
     * The scene of {@code frame}.
     *
     * @throws SceneException with every error of that frame
     */
    Scene scene(Frame frame) throws SceneException;
}
