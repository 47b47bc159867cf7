package raytracer.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.junit.jupiter.api.Test;
import raytracer.accuracy.ImageError;
import raytracer.geometry.Plane;
import raytracer.geometry.Sphere;
import raytracer.geometry.Triangle;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.scene.Camera;
import raytracer.scene.Cutoff;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.DirectionalLight;
import raytracer.shading.Material;
import raytracer.shading.WhittedMaterial;

/** Uniform and adaptive sampling: exactness of one sample, convergence, where adaptive sampling spends rays. */
class SamplingTest {

    /** A white triangle and a red sphere on black, edges at many angles. */
    private static Scene edgeScene(RenderSettings settings) {
        Material white = new WhittedMaterial(Rgb.WHITE, 1, 0, 1);
        Material red = new WhittedMaterial(new Rgb(0.9, 0.1, 0.1), 1, 0, 1);
        List<SceneObject> objects = List.of(
                new SceneObject("triangle", new Triangle(new Vec3(-2.4, -1.6, 0), new Vec3(-0.3, 1.7, 0),
                        new Vec3(0.4, -1.2, 0)), white),
                new SceneObject("sphere", new Sphere(new Vec3(1.3, 0.1, 0), 1.1), red));
        return new Scene(settings, Camera.reference(5, 60), Rgb.gray(0.2), Rgb.BLACK,
                List.of(new DirectionalLight(new Vec3(0, 0, 1), Rgb.gray(0.8))), objects);
    }

    /**
     * A plane facing the camera lit head-on (every pixel of it has the same colour) with a sphere in
     * front of its centre.
     */
    private static Scene flatScene(RenderSettings settings) {
        Material wall = new WhittedMaterial(new Rgb(0.2, 0.6, 0.3), 1, 0, 1);
        Material ball = new WhittedMaterial(new Rgb(1, 1, 0.5), 1, 0, 1);
        List<SceneObject> objects = List.of(
                new SceneObject("plane", new Plane(new Vec3(0, 0, -1), Vec3.Z), wall),
                new SceneObject("sphere", new Sphere(new Vec3(0, 0, 0), 0.5), ball));
        // The light comes from behind the camera along the view axis: N.L = 1 on the whole wall,
        // and the sphere's shadow falls right behind it, hidden by the sphere itself.
        return new Scene(settings, Camera.reference(5, 60), Rgb.gray(0.1), Rgb.BLACK,
                List.of(new DirectionalLight(new Vec3(0, 0, 1), Rgb.gray(0.7))), objects);
    }

    private static Framebuffer render(Scene scene, int threads) {
        return Renderer.render(scene, threads).framebuffer();
    }

    @Test
    void oneSampleIsThePixelCentreImageOfTheModelBitForBit() {
        Scene scene = TestScenes.mirrors(40, 30, 5, 1).withSettings(
                TestScenes.mirrors(40, 30, 5, 1).settings().withCutoff(Cutoff.OFF));
        Framebuffer image = render(scene, 2);
        PreparedScene prepared = new PreparedScene(scene);
        Tracer tracer = new Tracer(prepared);
        PrimaryRays camera = new PrimaryRays(scene.camera(), 40, 30);
        double[] c = new double[3];
        for (int j = 0; j < 30; j++) {
            for (int i = 0; i < 40; i++) {
                tracer.trace(camera.through(i + 0.5, j + 0.5), c);
                for (int k = 0; k < 3; k++) {
                    assertEquals(Double.doubleToRawLongBits(c[k]), Double.doubleToRawLongBits(image.get(i, j, k)),
                            "pixel " + i + "," + j + " channel " + k);
                }
            }
        }
    }

    @Test
    void errorDecreasesAsSamplesIncreaseOnAnEdgeScene() {
        RenderSettings base = RenderSettings.DEFAULT.withSize(48, 36);
        Framebuffer reference = render(edgeScene(base.withSamples(16)), 2);
        double previous = Double.POSITIVE_INFINITY;
        for (int n = 1; n <= 4; n++) {
            double rmse = ImageError.between(render(edgeScene(base.withSamples(n)), 2), reference).rmse();
            assertTrue(rmse < previous, n + "x" + n + " samples: RMSE " + rmse + " is not below " + previous);
            previous = rmse;
        }
        // The edges are aliased with one sample: a broken sampler that ignored samples would stay there.
        double one = ImageError.between(render(edgeScene(base.withSamples(1)), 2), reference).rmse();
        assertTrue(previous < one / 3, "4x4 RMSE " + previous + " against 1x1 " + one);
    }

    @Test
    void adaptiveSamplingLeavesFlatRegionsAtOneSampleAndRefinesTheSilhouette() {
        int w = 64, h = 48;
        RenderSettings settings = RenderSettings.DEFAULT.withSize(w, h).withSampling(1, 0.05, 4);
        Scene scene = flatScene(settings);
        RenderJob job = Renderer.startMappingSamples(new PreparedScene(scene), 2, TileListener.NONE);
        Framebuffer adaptive = job.await().framebuffer();
        int[] map = job.samplesPerPixel();
        Framebuffer one = render(flatScene(settings.withSampling(1, 0, 4)), 2);
        Framebuffer four = render(flatScene(settings.withSampling(4, 0, 4)), 2);

        // The sphere's silhouette on the screen: centre (0, 0), radius about 0.5 * 5 / sqrt(25 - 0.25).
        double pixel = scene.camera().screenWidth() / w, radius = 0.5 * 5 / Math.sqrt(25 - 0.25) / pixel;
        int flat = 0, silhouette = 0;
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                double d = Math.hypot(x + 0.5 - w / 2.0, y + 0.5 - h / 2.0) - radius;
                int s = map[y * w + x];
                if (Math.abs(d) > 3) { // far from the edge: the wall alone, or the sphere's smooth face
                    if (d > 3) {
                        assertEquals(1, s, "flat wall pixel " + x + "," + y);
                        flat++;
                    }
                } else if (Math.abs(d) < 0.5) {
                    assertEquals(16, s, "silhouette pixel " + x + "," + y);
                    silhouette++;
                }
                // A pixel is either the one-sample pixel or the 4x4 pixel, bit for bit.
                Framebuffer expected = s == 1 ? one : four;
                for (int c = 0; c < 3; c++) {
                    assertEquals(expected.get(x, y, c), adaptive.get(x, y, c), 0.0, "pixel " + x + "," + y);
                }
            }
        }
        assertTrue(flat > w * h / 2 && silhouette > 20, flat + " flat and " + silhouette + " silhouette pixels checked");
        // And it is far cheaper than 4x4 everywhere.
        assertTrue(job.cameraSamplesSoFar() < 4L * w * h, "camera samples: " + job.cameraSamplesSoFar());
    }

    @Test
    void adaptiveSamplingFindsAnEdgeBetweenSurfacesOfTheSameColour() {
        // Two overlapping spheres of one material: the colour changes little across the edge where
        // the front one hides the back one, but the objects differ.
        Material m = new WhittedMaterial(Rgb.gray(0.8), 1, 0, 1);
        List<SceneObject> objects = List.of(
                new SceneObject("sphere", new Sphere(new Vec3(-0.4, 0, 0), 1), m),
                new SceneObject("sphere", new Sphere(new Vec3(0.6, 0, -1), 1.2), m));
        Scene scene = new Scene(RenderSettings.DEFAULT.withSize(48, 36).withSampling(1, 1, 4), Camera.reference(5, 60),
                Rgb.gray(1), Rgb.BLACK, List.of(), objects);
        // Ambient light only: every surface pixel has exactly the same colour, so a threshold of 1
        // (the largest) refines nothing by colour, and only the object test can find the edges.
        RenderJob job = Renderer.startMappingSamples(new PreparedScene(scene), 1, TileListener.NONE);
        job.await();
        int[] map = job.samplesPerPixel();
        long refined = java.util.Arrays.stream(map).filter(s -> s == 16).count();
        assertTrue(refined > 30, "refined pixels: " + refined);
        // The pixels whose 3x3 neighbourhood sees one object only stay at one sample.
        PreparedScene prepared = new PreparedScene(scene);
        int[] id = new int[48 * 36];
        for (int y = 0; y < 36; y++) {
            for (int x = 0; x < 48; x++) {
                var hit = prepared.world().closestHit(new PrimaryRays(scene.camera(), 48, 36).through(x + 0.5, y + 0.5),
                        Double.POSITIVE_INFINITY);
                id[y * 48 + x] = hit == null ? -1 : hit.shape();
            }
        }
        int inner = 0;
        for (int y = 1; y < 35; y++) {
            for (int x = 1; x < 47; x++) {
                boolean front = false, back = false, sky = false;
                for (int dy = -1; dy <= 1; dy++) {
                    for (int dx = -1; dx <= 1; dx++) {
                        int k = id[(y + dy) * 48 + x + dx];
                        front |= k == 0;
                        back |= k == 1;
                        sky |= k == -1;
                    }
                }
                if (front && back && !sky) { // on the edge between the spheres, away from the background
                    assertEquals(16, map[y * 48 + x], "pixel " + x + "," + y + " on the edge between the spheres");
                    inner++;
                }
            }
        }
        assertTrue(inner > 10, "pixels on the inner edge: " + inner);
        for (int y = 2; y < 34; y++) {
            for (int x = 2; x < 46; x++) {
                boolean same = true;
                for (int dy = -2; dy <= 2; dy++) {
                    for (int dx = -2; dx <= 2; dx++) {
                        same &= id[(y + dy) * 48 + x + dx] == id[y * 48 + x];
                    }
                }
                if (same) {
                    assertEquals(1, map[y * 48 + x], "pixel " + x + "," + y + " inside one surface");
                }
            }
        }
    }

    @Test
    void adaptiveImageIsTheSameWhateverTheThreadsAndTheTileOrder() {
        Scene scene = TestScenes.mirrors(80, 60, 5, 1);
        scene = scene.withSettings(scene.settings().withSampling(1, 0.05, 4));
        PreparedScene prepared = new PreparedScene(scene);
        List<Tile> tiles = TileOrder.centreOut(80, 60, TileOrder.DEFAULT_TILE_SIZE);
        Framebuffer a = Renderer.render(scene, 1).framebuffer();
        Framebuffer b = Renderer.render(scene, 2).framebuffer();
        List<Tile> reversed = new ArrayList<>(tiles);
        Collections.reverse(reversed);
        RenderJob job = new RenderJob(prepared, reversed, 2, TileListener.NONE);
        job.start();
        Framebuffer c = job.await().framebuffer();
        for (int y = 0; y < 60; y++) {
            for (int x = 0; x < 80; x++) {
                for (int k = 0; k < 3; k++) {
                    assertEquals(a.get(x, y, k), b.get(x, y, k), 0.0);
                    assertEquals(a.get(x, y, k), c.get(x, y, k), 0.0);
                }
            }
        }
    }
}
