package raytracer.hardcases;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import raytracer.geometry.Plane;
import raytracer.geometry.Shape;
import raytracer.geometry.Sphere;
import raytracer.geometry.Triangle;
import raytracer.lang.SceneParser;
import raytracer.math.Vec3;
import raytracer.scene.Camera;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;

/**
 * Hard case 8: a whole scene translated far from the origin renders as it does at the origin:
 * within 1/255 on at least 99.9% of pixels. Translated by {@code T (1, -1, 1)}: every coordinate
 * of every shape and of the camera moves, so that every subtraction in the intersection tests
 * cancels 6 to 12 digits.
 */
class FarFromOriginTest {

    static Scene base;
    static Image reference;

    @BeforeAll
    static void renderAtTheOrigin() throws Exception {
        base = SceneParser.parse(Path.of("scenes/hard/far-from-origin.scene"));
        reference = Renders.project(base);
    }

    static Shape translate(Shape s, Vec3 t) {
        if (s instanceof Sphere sp) {
            return new Sphere(sp.center().plus(t), sp.radius());
        }
        if (s instanceof Plane p) {
            return new Plane(p.point().plus(t), p.normal());
        }
        Triangle tr = (Triangle) s;
        return new Triangle(tr.v0().plus(t), tr.v1().plus(t), tr.v2().plus(t));
    }

    static Scene translate(Scene s, Vec3 t) {
        Camera c = s.camera();
        return new Scene(s.settings(), new Camera(c.position().plus(t), c.lookAt().plus(t), c.up(), c.fovDegrees()),
                s.ambient(), s.background(), s.lights(),
                s.objects().stream().map(o -> new SceneObject(o.kind(), translate(o.shape(), t), o.material())).toList());
    }

    static Vec3 by(double t) {
        return new Vec3(t, -t, t);
    }

    /**
     * 1e6 and 2^24 as posed, and on to 1e12, where the unit of the scene is 8000 ulps of its
     * coordinates. (At 1e13, 800 ulps, the rounding of the scene's own coordinates moves its
     * edges by a visible fraction of a pixel: 98.5% of the pixels agree.)
     */
    @ParameterizedTest(name = "translated by {0}")
    @CsvSource({"1e6", "16777216", "4294967296", "1e10", "1e12"})
    void theImageIsTheSame(double t) {
        Image far = Renders.project(translate(base, by(t)));
        double agreement = far.agreement(reference, 1);
        assertTrue(agreement >= 0.999, "agreement " + agreement);
    }

    /**
     * In double precision the textbook methods agree too at 1e6 and 2^24: their hit points'
     * rounding (half an ulp of 2^24 is 1.9e-9) is far below the fixed 1e-4. Acne that shows at
     * 1/255 needs a light whose term is worth a level, hence one well above the surface, where the
     * self-hit distance is the rounding over the sine of the light's angle; it appears between
     * 1e11 and 1e12 (96.6% of the pixels agree at 1e12).
     */
    @ParameterizedTest(name = "translated by {0}")
    @CsvSource({"1e6, true", "16777216, true", "4294967296, true", "1e10, true", "1e12, false"})
    void theTextbookImageHoldsUpTo1e10(double t, boolean holds) {
        Image textbookReference = Renders.textbook(base);
        double agreement = Renders.textbook(translate(base, by(t))).agreement(textbookReference, 1);
        assertTrue(holds == agreement >= 0.999, "agreement " + agreement);
    }
}
