package raytracer.cluster;

import java.io.Serializable;
import raytracer.lang.FrameScenes;
import raytracer.math.Vec3;
import raytracer.render.TestScenes;
import raytracer.scene.Animation;
import raytracer.scene.Camera;
import raytracer.scene.Frame;
import raytracer.scene.Scene;

/**
 * An animation built in code, for tests: the camera of {@link TestScenes#mirrors} circles the
 * scene, a quarter turn over the frames. Each frame's image differs. (A scene file does the same
 * with the language's {@code clock}: see SparkLocalTest.)
 */
record OrbitingScene(int width, int height, int frames, int samples, double adaptive) implements FrameScenes,
        Serializable {

    @Override
    public Scene scene(Frame frame) {
        Scene s = TestScenes.mirrors(width, height, 3, 1);
        double angle = Math.toRadians(90 * frame.clock());
        Camera camera = new Camera(new Vec3(5 * Math.sin(angle), 0.5, 5 * Math.cos(angle) - 3), new Vec3(0, 0, -3),
                Vec3.Y, 60);
        return new Scene(s.settings().withSampling(samples, adaptive, Math.max(samples, 3))
                .withAnimation(new Animation(frames, 12)), camera, s.ambient(), s.background(), s.lights(), s.objects());
    }
}
