package raytracer.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.junit.jupiter.api.Test;
import raytracer.lang.SceneParser;
import raytracer.math.Vec3;
import raytracer.render.Framebuffer;
import raytracer.render.Renderer;
import raytracer.scene.Camera;
import raytracer.scene.Scene;

/** Scenes of scenes/ whose every pixel value the model fixes, checked pixel by pixel. */
class SceneImagesTest {

    private static Framebuffer render(String file, int w, int h) throws Exception {
        Scene s = SceneParser.parse(Path.of("scenes", file));
        return Renderer.render(s.withSettings(s.settings().withSize(w, h)), 2).framebuffer();
    }

    @Test
    void ambientSceneHasExactlyTheFourColoursItsCommentGives() throws Exception {
        Framebuffer fb = render("ambient.scene", 160, 120);
        Map<Integer, Integer> counts = new TreeMap<>();
        for (int y = 0; y < fb.height(); y++) {
            for (int x = 0; x < fb.width(); x++) {
                counts.merge(fb.rgb8(x, y), 1, Integer::sum);
            }
        }
        int black = 0, floor = 102 << 16 | 102 << 8 | 128, left = 102 << 16 | 51 << 8, right = 51 << 8 | 64;
        assertEquals(Map.of(black, counts.get(black), floor, counts.get(floor), left, counts.get(left), right,
                counts.get(right)), counts, "only the four colours of the scene's comment");
        // Where they must be: the centre of each sphere, the bottom row (floor), the top row (sky).
        assertEquals(floor, fb.rgb8(80, 119));
        assertEquals(black, fb.rgb8(80, 0));
        assertEquals(left, fb.rgb8(50, 60));
        assertEquals(right, fb.rgb8(110, 60));
    }

    @Test
    void shadowOnTheFloorHasOnlyTheAmbientTerm() throws Exception {
        // shadows.scene: floor kd 0.8, C 0.9, Ia 0.15: kd Ia C = 0.108 -> 28. The light comes from
        // <-1, 2, 1>, so the big sphere's shadow falls to its lower right, on the floor just below
        // and right of the sphere; lit floor is far brighter.
        Framebuffer fb = render("shadows.scene", 240, 180);
        int shadow = 28 << 16 | 28 << 8 | 28;
        int inShadow = 0;
        for (int y = 90; y < 180; y++) {
            for (int x = 0; x < 240; x++) {
                if (fb.rgb8(x, y) == shadow) {
                    inShadow++;
                }
            }
        }
        assertTrue(inShadow > 100, "shadow pixels with exactly the ambient value: " + inShadow);
        // A lit floor pixel at the bottom centre: ambient + kd (N.L) I C with N.L = 2 / sqrt(6).
        double lit = 0.8 * 0.15 * 0.9 + 0.8 * (2 / Math.sqrt(6)) * 0.9 * 0.9;
        assertEquals(Framebuffer.toByte(lit), fb.rgb8(120, 179) & 0xFF);
    }

    // ------------------------------------------------------------- the scenes of new objects

    /**
     * The scene with its lights taken away and no reflection: every pixel is then the ambient
     * term {@code kd Ia C} of the surface its ray meets first, whatever the view.
     */
    private static Framebuffer ambientOnly(String file, int w, int h) throws Exception {
        Scene s = SceneParser.parse(Path.of("scenes", file));
        Scene flat = new Scene(s.settings().withSize(w, h).withDepth(0), s.camera(), s.ambient(), s.background(),
                List.of(), s.objects());
        return Renderer.render(flat, 2).framebuffer();
    }

    /**
     * The pixel whose centre is nearest where the camera sees {@code p}: the pinhole projection of
     * docs/model.md, written here from the camera's position, look_at, up and horizontal field of
     * view (x grows along forward x up, y along the true up).
     */
    private static int[] pixelOf(Camera c, int w, int h, Vec3 p) {
        double[] f = unit(sub(c.lookAt(), c.position()));
        double[] u = {c.up().x(), c.up().y(), c.up().z()};
        double[] right = unit(cross(f, u)), up = unit(cross(right, f));
        double[] d = sub(p, c.position());
        double dist = Math.sqrt(dot(sub(c.lookAt(), c.position()), sub(c.lookAt(), c.position())));
        double l = 2 * dist * Math.tan(Math.toRadians(c.fovDegrees()) / 2);
        double x = dist * dot(d, right) / dot(d, f), y = dist * dot(d, up) / dot(d, f);
        return new int[] {(int) Math.floor((x + l / 2) * w / l), (int) Math.floor(h / 2.0 - y * w / l)};
    }

    private static double[] sub(Vec3 a, Vec3 b) {
        return new double[] {a.x() - b.x(), a.y() - b.y(), a.z() - b.z()};
    }

    private static double dot(double[] a, double[] b) {
        return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    }

    private static double[] cross(double[] a, double[] b) {
        return new double[] {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    }

    private static double[] unit(double[] a) {
        double l = Math.sqrt(dot(a, a));
        return new double[] {a[0] / l, a[1] / l, a[2] / l};
    }

    /** {@code kd Ia C} in 8 bits, packed as rgb8 packs it. */
    private static int ambient(double kd, double ia, double r, double g, double b) {
        return Framebuffer.toByte(kd * ia * r) << 16 | Framebuffer.toByte(kd * ia * g) << 8 | Framebuffer.toByte(kd * ia * b);
    }

    private static void assertSees(Framebuffer fb, Camera c, Vec3 p, int expected, String what) {
        int[] px = pixelOf(c, fb.width(), fb.height(), p);
        assertEquals(Integer.toHexString(expected), Integer.toHexString(fb.rgb8(px[0], px[1])),
                what + " at pixel " + px[0] + ", " + px[1]);
    }

    @Test
    void theTableOfShapesShowsEachShapeInItsCell() throws Exception {
        // Ambient 0.15; every material has kd 0.8 (values from the scene file).
        Framebuffer fb = ambientOnly("shapes.scene", 640, 480);
        Camera c = SceneParser.parse(Path.of("scenes", "shapes.scene")).camera();
        double ia = 0.15, kd = 0.8;
        Vec3 eye = c.position();
        Vec3 red = new Vec3(-3, 0.7, -2);
        assertSees(fb, c, red.plus(eye.minus(red).normalized().times(0.7)), ambient(kd, ia, 0.9, 0.25, 0.2), "sphere");
        // On the ellipsoid of semi-axes (0.9, 0.45, 0.6) about (-1, 0.45, -2): (0, 0.6, 0.8) of them.
        assertSees(fb, c, new Vec3(-1, 0.45 + 0.27, -2 + 0.48), ambient(kd, ia, 0.95, 0.55, 0.15), "ellipsoid");
        assertSees(fb, c, new Vec3(1, 0.55, -1.45), ambient(kd, ia, 0.9, 0.8, 0.2), "box, front face");
        assertSees(fb, c, new Vec3(3, 0.65, -2), ambient(kd, ia, 0.25, 0.7, 0.3), "turned box");
        assertSees(fb, c, new Vec3(-3, 0.55, 0), ambient(kd, ia, 0.15, 0.65, 0.65), "cylinder");
        assertSees(fb, c, new Vec3(-1, 0.4, 0.55), ambient(kd, ia, 0.25, 0.4, 0.9), "open cylinder, outside");
        assertSees(fb, c, new Vec3(1, 0.4, 0), ambient(kd, ia, 0.6, 0.35, 0.85), "cone");
        assertSees(fb, c, new Vec3(3, 0.45, 0), ambient(kd, ia, 0.95, 0.5, 0.7), "frustum");
        // The disc (radius 0.65, hole 0.25, turned about x): white on its ring, the floor through its hole.
        assertSees(fb, c, new Vec3(-3 + 0.45, 0.7, 2), ambient(kd, ia, 0.9, 0.9, 0.9), "disc");
        assertSees(fb, c, new Vec3(-3, 0.7, 2), ambient(kd, ia, 0.8, 0.8, 0.75), "the floor through the disc's hole");
        // The top of the torus's tube at the front of its ring, (0, 0.17, 0.5) turned 50 degrees about x.
        double a = Math.toRadians(50);
        Vec3 top = new Vec3(-1, 0.55 + 0.17 * Math.cos(a) - 0.5 * Math.sin(a), 2 + 0.17 * Math.sin(a) + 0.5 * Math.cos(a));
        assertSees(fb, c, top, ambient(0.7, ia, 0.9, 0.7, 0.3), "torus");
        assertSees(fb, c, new Vec3(1, 1.3 / 3, 6.7 / 3), ambient(kd, ia, 0.5, 0.5, 0.55), "triangle, at its centroid");
        assertSees(fb, c, new Vec3(3, 0.6, 2), ambient(kd, ia, 0.6, 0.4, 0.25), "mesh");
        assertSees(fb, c, new Vec3(0, 0, 3.2), ambient(kd, ia, 0.8, 0.8, 0.75), "floor");
    }

    @Test
    void theCsgShowcaseShowsItsCutsInTheirMaterials() throws Exception {
        Framebuffer fb = ambientOnly("csg.scene", 640, 400);
        Camera c = SceneParser.parse(Path.of("scenes", "csg.scene")).camera();
        double ia = 0.15;
        // The die: side 2 scaled by 0.6 at (-2.85, 0.6, 0.25), turned 25 degrees about y. Its top
        // pip is the sphere of radius 0.2 at (0, 1.08, 0); the far side of its dent, the point
        // 0.2 from that centre along (0, -1, -0.6), faces the camera: there the pip's own
        // material. At (0.7, 1, 0) of the die, away from the pip, its top: ivory.
        double a = Math.toRadians(25);
        double k = 0.2 / Math.sqrt(1.36), pz = -0.6 * k;
        Vec3 dent = new Vec3(-2.85 + 0.6 * pz * Math.sin(a), 0.6 + 0.6 * (1.08 - k), 0.25 + 0.6 * pz * Math.cos(a));
        assertSees(fb, c, dent, ambient(0.9, ia, 0.06, 0.06, 0.08), "pip");
        Vec3 topFace = new Vec3(-2.85 + 0.6 * 0.7 * Math.cos(a), 1.2, 0.25 - 0.6 * 0.7 * Math.sin(a));
        assertSees(fb, c, topFace, ambient(0.85, ia, 0.95, 0.93, 0.88), "the die's top");
        assertSees(fb, c, new Vec3(-0.95, 0.62, 0), ambient(0.1, ia, 0.85, 0.88, 0.95), "lens");
        // The tube's inner surface (radius 0.4) at its bottom, seen through the cut: the group's copper.
        assertSees(fb, c, new Vec3(0.95, 0.55 - 0.4, 0.2), ambient(0.7, ia, 0.85, 0.5, 0.3), "inside the tube");
        // The pit's back wall, the subtracted box's face z = -0.3 (turned -20 degrees about y): moss,
        // seen through the opening, where the shared top face is no surface.
        double b = Math.toRadians(-20);
        Vec3 wall = new Vec3(2.9 - 0.3 * Math.sin(b), 0.4, -0.3 * Math.cos(b));
        assertSees(fb, c, wall, ambient(0.85, ia, 0.35, 0.6, 0.3), "the pit's wall");
        assertSees(fb, c, new Vec3(0, 0, 2), ambient(0.8, ia, 0.75, 0.72, 0.68), "floor");
    }

    @Test
    void theChessboardHasItsSquaresAndPiecesInPlace() throws Exception {
        Framebuffer fb = ambientOnly("chessboard.scene", 640, 480);
        Camera c = SceneParser.parse(Path.of("scenes", "chessboard.scene")).camera();
        double ia = 0.18;
        int pale = ambient(0.85, ia, 0.88, 0.82, 0.68), dark = ambient(0.85, ia, 0.42, 0.27, 0.16);
        // File f (a = 0) lies at x = 7.5 - f, rank r (1 = 0) at z = r + 0.5; a1 is dark, so a square
        // is dark when f + r is even. The middle of the board is empty in the opening position.
        for (int f = 0; f < 8; f++) {
            for (int r = 2; r < 6; r++) {
                assertSees(fb, c, new Vec3(7.5 - f, 0, r + 0.5), (f + r) % 2 == 0 ? dark : pale,
                        "square " + (char) ('a' + f) + (r + 1));
            }
        }
        // The top of a pawn's head, (0, 0.77, 0) of it: ivory on rank 2, ebony on rank 7.
        assertSees(fb, c, new Vec3(7.5 - 4, 0.77, 1.5), ambient(0.8, ia, 0.93, 0.9, 0.82), "white pawn, e2");
        assertSees(fb, c, new Vec3(7.5 - 3, 0.77, 6.5), ambient(0.8, ia, 0.13, 0.11, 0.1), "black pawn, d7");
        assertSees(fb, c, new Vec3(-0.2, -0.1, 4), ambient(0.8, ia, 0.3, 0.18, 0.1), "the board's frame");
    }
}
