package raytracer.hardcases;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import raytracer.lang.SceneParser;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import raytracer.geometry.Sphere;
import raytracer.math.Vec3;
import raytracer.scene.Camera;
import raytracer.scene.Scene;

/**
 * Hard case 1: a tiny sphere far away, framed by a narrow field of view. The disc must be
 * complete: its pixel count within 1% of the exact disc's, no hole inside it, no speckle outside.
 */
class TinyDistantSphereTest {

    static final int SIZE = 160;

    /** Where the camera is, and the direction in which it sees the sphere (not along an axis). */
    static final Vec3 EYE = new Vec3(1.25, -2.5, 0.75), TOWARD = new Vec3(0.48, 0.6, -0.64);

    /** The disc fills 3/4 of the image width. */
    static Scene scene(double radius, double distance) {
        double fov = Math.toDegrees(2 * Math.atan(radius / distance * 4 / 3));
        Vec3 centre = EYE.plus(TOWARD.times(distance));
        return HardScenes.scene(SIZE, new Camera(EYE, centre, Vec3.Y, fov), 0.25,
                List.of(HardScenes.light(new Vec3(1, 1, 1), 0.75)),
                List.of(HardScenes.object("sphere", new Sphere(centre, radius), HardScenes.WHITE)));
    }

    /** What an image shows against the exact disc. */
    record Disc(int exact, int hit, int holes, int speckles) {
        double countError() {
            return Math.abs(hit - exact) / (double) exact;
        }

        boolean complete() {
            return countError() <= 0.01 && holes == 0 && speckles == 0;
        }
    }

    static Disc measure(Image img, double radius, double distance) {
        return measure(img, scene(radius, distance));
    }

    /** Measures the disc of the scene's one sphere, at the centre of the camera's view. */
    static Disc measure(Image img, Scene scene) {
        Sphere sphere = (Sphere) scene.objects().get(0).shape();
        Camera camera = scene.camera();
        double radius = sphere.radius(), distance = sphere.center().minus(camera.position()).length();
        // The silhouette is the cone of half-angle asin(r/D); on the screen, at the camera's
        // distance d from the eye, it is a circle of radius d tan(asin(r/D)) = d r / sqrt(D^2 - r^2).
        double d = camera.distance();
        double pixel = camera.screenWidth() / SIZE;
        double rho = d * radius / Math.sqrt((distance - radius) * (distance + radius)) / pixel;
        int exact = 0, hit = 0, holes = 0, speckles = 0;
        for (int j = 0; j < SIZE; j++) {
            for (int i = 0; i < SIZE; i++) {
                double x = i + 0.5 - SIZE / 2.0, y = SIZE / 2.0 - (j + 0.5);
                double rr = Math.sqrt(x * x + y * y);
                boolean h = img.value(j * SIZE + i, 0) > 0;
                if (rr < rho) {
                    exact++;
                }
                if (h) {
                    hit++;
                }
                if (!h && rr < rho - 1) {
                    holes++;
                }
                if (h && rr > rho + 1) {
                    speckles++;
                }
            }
        }
        return new Disc(exact, hit, holes, speckles);
    }

    @Test
    void theSceneFileAsPosed() throws Exception {
        Scene scene = SceneParser.parse(Path.of("scenes/hard/tiny-distant-sphere.scene"));
        Disc ours = measure(Renders.project(scene), scene);
        assertTrue(ours.complete(), ours.toString());
        assertFalse(measure(Renders.textbookShapes(scene), scene).complete());
    }

    /**
     * Radius over distance from 1e-9 (the case as posed: 1e-3 at 1e6) to 1e-14, where the radius is
     * 65 ulps of the distance and the positions themselves can no longer be written more finely.
     */
    @ParameterizedTest(name = "radius {0} at distance {1}")
    @CsvSource({"1, 1e7", "1e-3, 1e6", "1e-3, 1e8", "1e-6, 1e6", "1e-3, 1e10", "1e-3, 1e11"})
    void theDiscIsComplete(double radius, double distance) {
        Disc ours = measure(Renders.project(scene(radius, distance)), radius, distance);
        assertTrue(ours.complete(), ours.toString());
    }

    /** The quadratic b^2 - 4ac cancels: from 1e-7 on, the disc is wrong; at 1e-9 it fills the frame. */
    @ParameterizedTest(name = "radius {0} at distance {1}")
    @CsvSource({"1, 1e7", "1e-3, 1e6"})
    void theTextbookQuadraticIsNot(double radius, double distance) {
        Disc textbook = measure(Renders.textbookShapes(scene(radius, distance)), radius, distance);
        assertFalse(textbook.complete(), textbook.toString());
    }

    /** Up to 1e-6 the textbook quadratic is still right: the difference is one of range, not of kind. */
    @ParameterizedTest(name = "radius {0} at distance {1}")
    @CsvSource({"1, 1e6"})
    void theTextbookQuadraticHoldsAtModerateRatios(double radius, double distance) {
        Disc textbook = measure(Renders.textbookShapes(scene(radius, distance)), radius, distance);
        assertTrue(textbook.complete(), textbook.toString());
    }
}
