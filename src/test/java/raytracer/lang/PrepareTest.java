package raytracer.lang;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.junit.jupiter.api.Test;
import raytracer.geometry.Box;
import raytracer.geometry.Plane;
import raytracer.geometry.Sphere;
import raytracer.geometry.Triangle;
import raytracer.math.Vec3;
import raytracer.scene.Scene;

/** The language's head start in a fresh JVM reads a real scene, and leaves real parses alone. */
class PrepareTest {

    @Test
    void theBuiltInSceneIsValidAndReachesTheStatementsAndTheProgram() throws SceneException {
        // If it had an error, prepare would stop at it and warm up nothing after it.
        Scene s = SceneParser.parse(SceneParser.PREPARE_SCENE, "prepare.scene", null);
        assertEquals(2, s.lights().size());
        // plane; i = 0, 1 take the if branch only when i < 2 and i != 1: sphere, box, box, box; triangle
        assertEquals(6, s.objects().size());
        assertInstanceOf(Plane.class, s.objects().get(0).shape());
        Sphere first = assertInstanceOf(Sphere.class, s.objects().get(1).shape());
        // k = 2 * 3 + -(1 ^ 2) = 5, so the sphere of i = 0 is at x = -5
        assertEquals(new Vec3(-5, 0, -2), first.center());
        for (int i = 2; i < 5; i++) {
            assertInstanceOf(Box.class, s.objects().get(i).shape());
        }
        assertInstanceOf(Triangle.class, s.objects().get(5).shape());
    }

    @Test
    void parsesRunningBesideItGiveTheirOwnScenesAndErrors() throws Exception {
        List<Throwable> failures = Collections.synchronizedList(new ArrayList<>());
        Thread[] preparing = new Thread[3];
        for (int t = 0; t < preparing.length; t++) {
            preparing[t] = new Thread(SceneParser::prepare);
            preparing[t].setUncaughtExceptionHandler((th, e) -> failures.add(e));
            preparing[t].start();
        }
        for (int k = 0; k < 20; k++) {
            Scene s = SceneParser.parse("sphere { center <" + k + ", 0, 0> radius 1 }", "a.scene", null);
            assertEquals(1, s.objects().size());
            assertEquals(new Vec3(k, 0, 0), ((Sphere) s.objects().get(0).shape()).center());
            SceneException e = org.junit.jupiter.api.Assertions.assertThrows(SceneException.class,
                    () -> SceneParser.parse("sphere { radius 1 }\nbox { min <0,0,0> }", "b.scene", null));
            assertTrue(e.getMessage().startsWith("b.scene:1:1: "), e.getMessage());
            assertEquals(2, e.errors().size(), e.getMessage());
        }
        for (Thread t : preparing) {
            t.join();
        }
        assertEquals(List.of(), failures);
    }
}
