package raytracer.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import raytracer.geometry.Hit;
import raytracer.geometry.Intersector;
import raytracer.geometry.Ray;
import raytracer.geometry.ShapeList;
import raytracer.geometry.TriangleMesh;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.mesh.ObjReader;
import raytracer.scene.Camera;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.DirectionalLight;
import raytracer.shading.Material;
import raytracer.shading.WhittedMaterial;

/** Smooth normals shade smoothly and cast no shadow of a convex mesh onto itself. */
class SmoothShadingTest {

    /** Hits as the list finds them, and no shadow anywhere. */
    private record Unshadowed(Intersector inner) implements Intersector {
        @Override
        public Hit closestHit(Ray ray, double tMax) {
            return inner.closestHit(ray, tMax);
        }

        @Override
        public boolean occluded(Ray ray, double tMax) {
            return false;
        }
    }

    private static Scene icosphere(boolean smooth) throws Exception {
        TriangleMesh m = ObjReader.read(Path.of("scenes/models/icosphere.obj"), smooth).mesh();
        Material mat = new WhittedMaterial(new Rgb(0.8, 0.8, 0.8), 0.7, 0.3, 20); // ks > 0: reflected rays too
        // Light from the side: the terminator crosses the middle of the image.
        List<DirectionalLight> lights = List.of(new DirectionalLight(new Vec3(1, 0.3, 0.2), Rgb.WHITE));
        return new Scene(RenderSettings.DEFAULT.withSize(120, 120).withDepth(2), Camera.reference(4, 40), Rgb.gray(0.1),
                Rgb.gray(0.05), lights, List.of(new SceneObject("mesh", m, mat)));
    }

    private static Framebuffer render(Scene s, boolean shadows) {
        ShapeList list = new ShapeList(List.of(s.objects().get(0).shape()));
        PreparedScene p = new PreparedScene(s, shadows ? list : new Unshadowed(list));
        return Renderer.start(p, 2, TileListener.NONE).await().framebuffer();
    }

    @Test
    void aConvexSmoothMeshNeverShadowsItself() throws Exception {
        // On a convex mesh no shadow ray can meet the mesh again if it leaves on the right side of
        // the true surface: the image with shadow rays equals the image without any.
        Scene s = icosphere(true);
        Framebuffer withShadows = render(s, true), without = render(s, false);
        for (int y = 0; y < 120; y++) {
            for (int x = 0; x < 120; x++) {
                for (int c = 0; c < 3; c++) {
                    assertEquals(without.get(x, y, c), withShadows.get(x, y, c), "pixel " + x + "," + y);
                }
            }
        }
        assertEquals(0, withShadows.nonFiniteCount());
    }

    @Test
    void smoothDiffersFromFlatOnlyInsideTheSilhouette() throws Exception {
        Framebuffer smooth = render(icosphere(true), true), flat = render(icosphere(false), true);
        int differ = 0;
        for (int y = 0; y < 120; y++) {
            for (int x = 0; x < 120; x++) {
                boolean background = flat.rgb8(x, y) == 0x0d0d0d; // 0.05 * 255 = 12.75 -> 13
                if (background) {
                    assertEquals(flat.rgb8(x, y), smooth.rgb8(x, y), "same silhouette at " + x + "," + y);
                } else if (flat.rgb8(x, y) != smooth.rgb8(x, y)) {
                    differ++;
                }
            }
        }
        assertTrue(differ > 1000, "smooth shading changed only " + differ + " pixels");
    }
}
