package raytracer.hardcases;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import raytracer.geometry.Hit;
import raytracer.geometry.Ray;
import raytracer.geometry.ShapeList;
import raytracer.lang.SceneParser;
import raytracer.render.PrimaryRays;
import raytracer.render.RenderJob;
import raytracer.render.Renderer;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;

/**
 * Hard case 9: coplanar, overlapping surfaces give one result, the same on every run and with
 * any number of threads (3 x 3 jittered samples per pixel included), and at exactly equal t the
 * first object of the file is the one seen.
 */
class CoplanarSurfacesTest {

    static Scene scene;
    static Image reference;

    @BeforeAll
    static void renderOnce() throws Exception {
        scene = SceneParser.parse(Path.of("scenes/hard/coplanar.scene"));
        reference = Renders.project(scene);
    }

    @Test
    void theSameImageOnEveryRunAndWithAnyNumberOfThreads() {
        for (int threads : new int[] {1, 2, 3, 4, 7, 1, 2}) {
            RenderJob.Result r = Renderer.render(scene, threads);
            assertEquals(0, r.framebuffer().nonFiniteCount());
            assertTrue(Image.of(r.framebuffer()).sameBits(reference), threads + " threads");
        }
    }

    /**
     * The planes given by the same numbers meet every ray at the same t, and the first in the
     * file wins. (So does the third, given by another point and normal: a plane's t is
     * {@code (p - o).n / d.n}, whose numerator is the same for every ray of one origin, so for
     * primary rays two such planes tie everywhere or nowhere.)
     */
    @Test
    void atExactlyEqualTTheFirstObjectIsSeen() {
        ShapeList world = new ShapeList(scene.objects().stream().map(SceneObject::shape).toList());
        PrimaryRays rays = new PrimaryRays(scene.camera(), scene.settings().width(), scene.settings().height());
        int floor = 0, wallBlue = 0, wallRed = 0;
        for (int j = 0; j < scene.settings().height(); j++) {
            for (int i = 0; i < scene.settings().width(); i++) {
                Ray ray = rays.through(i + 0.5, j + 0.5);
                Hit hit = world.closestHit(ray, Double.POSITIVE_INFINITY);
                if (hit == null) {
                    continue;
                }
                double t0 = scene.objects().get(0).shape().intersect(ray, Double.POSITIVE_INFINITY, 0);
                double t1 = scene.objects().get(1).shape().intersect(ray, Double.POSITIVE_INFINITY, 0);
                assertEquals(t0, t1, "planes given by the same numbers meet the ray at the same t");
                assertTrue(hit.shape() != 1, "the second of two identical planes is never seen");
                if (hit.t() == t0) {
                    floor++;
                    assertEquals(0, hit.shape(), "at t equal to the first plane's, the first plane is seen");
                }
                double tb = scene.objects().get(4).shape().intersect(ray, Double.POSITIVE_INFINITY, 0);
                double tr = scene.objects().get(5).shape().intersect(ray, Double.POSITIVE_INFINITY, 0);
                if (tb < Double.POSITIVE_INFINITY && tr < Double.POSITIVE_INFINITY) {
                    if (hit.shape() == 4) {
                        wallBlue++;
                    } else if (hit.shape() == 5) {
                        wallRed++;
                    }
                }
            }
        }
        // The two wall triangles lie in one plane but are given by different vertices: their t
        // differ by rounding, pixel by pixel, and each wins part of their overlap (z-fighting):
        // the first test shows that pattern to be the same on every run.
        assertTrue(floor > 0 && wallBlue > 0 && wallRed > 0, floor + " " + wallBlue + " " + wallRed);
    }
}
