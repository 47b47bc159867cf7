package raytracer.hardcases;

import java.nio.file.Path;
import java.util.List;
import raytracer.geometry.Plane;
import raytracer.geometry.Ray;
import raytracer.geometry.Shape;
import raytracer.lang.SceneParser;
import raytracer.math.Vec3;
import raytracer.render.PrimaryRays;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;

/**
 * Renders the pictures of {@code docs/accuracy.md} into {@code docs/images/hard-*.png}: each hard
 * scene by the project, and where the textbook methods fail, their picture beside it, with the
 * pixels that break the case's criterion painted red. Run from the repository root:
 * {@code mvn -B -q test-compile dependency:build-classpath -Dmdep.outputFile=target/cp.txt}, then
 * {@code java -cp target/classes:target/test-classes:$(cat target/cp.txt) raytracer.hardcases.HardCasePictures}.
 */
final class HardCasePictures {

    static final Path OUT = Path.of("docs", "images");

    private HardCasePictures() {
    }

    static Scene file(String name) throws Exception {
        return SceneParser.parse(Path.of("scenes", "hard", name + ".scene"));
    }

    static Scene sized(Scene s, int w, int h) {
        return s.withSettings(s.settings().withSize(w, h));
    }

    static void write(String name, Image img) throws Exception {
        img.writePng(OUT.resolve("hard-" + name + ".png"), 1);
    }

    static void write(String name, Image img, boolean[] marked) throws Exception {
        img.writePng(OUT.resolve("hard-" + name + ".png"), 1, marked);
    }

    /** Crossings per pixel over all the triangles: grey for 2, black for 0, red for anything else. */
    static Image crossings(Scene scene, List<Shape> shapes, boolean[] marked) {
        int w = scene.settings().width(), h = scene.settings().height();
        PrimaryRays rays = new PrimaryRays(scene.camera(), w, h);
        double[] rgb = new double[3 * w * h];
        for (int j = 0; j < h; j++) {
            for (int i = 0; i < w; i++) {
                Ray ray = rays.through(i + 0.5, j + 0.5);
                int n = ClosedMeshTest.crossings(shapes, ray);
                int k = j * w + i;
                double v = n == 2 ? 0.6 : 0;
                rgb[3 * k] = rgb[3 * k + 1] = rgb[3 * k + 2] = v;
                marked[k] = n != 0 && n != 2;
            }
        }
        return new Image(w, h, rgb);
    }

    public static void main(String[] args) throws Exception {
        // 1. Tiny distant sphere.
        Scene tiny = sized(file("tiny-distant-sphere"), 160, 160);
        write("tiny-sphere", Renders.project(tiny));
        write("tiny-sphere-textbook", Renders.textbookShapes(tiny));

        // 2. Huge ground sphere against the plane, and the textbook at radius 1e9 (narrow view).
        Scene ground = sized(file("huge-ground-sphere"), 200, 200), plane = sized(file("huge-ground-plane"), 200, 200);
        Image groundImg = Renders.project(ground), planeImg = Renders.project(plane);
        write("huge-ground", groundImg);
        write("huge-ground-plane", planeImg);
        Scene narrow = sized(HugeGroundSphereTest.scene(HugeGroundSphereTest.ground(1e9), 0.5), 200, 200);
        Scene narrowPlane = sized(HugeGroundSphereTest.scene(new Plane(Vec3.ZERO, Vec3.Y), 0.5), 200, 200);
        Image narrowPlaneImg = Renders.project(narrowPlane);
        Image ours = Renders.project(narrow), textbook = Renders.textbook(narrow);
        boolean[] om = new boolean[200 * 200], tm = new boolean[200 * 200];
        HugeGroundSphereTest.compare(narrowPlaneImg, ours, narrow, 1e9, om);
        HugeGroundSphereTest.compare(narrowPlaneImg, textbook, narrow, 1e9, tm);
        write("huge-ground-1e9", ours, om);
        write("huge-ground-1e9-textbook", textbook, tm);

        // 3. Camera on the surface of a tiny mirror sphere.
        Scene surface = sized(file("sphere-surface-camera"), 100, 100);
        write("sphere-surface-camera", Renders.project(surface));

        // 4. Closed mesh: the render, and the crossings per pixel, ours and Moller-Trumbore's,
        // seen with the pole at the centre of the image.
        Scene mesh = sized(file("closed-mesh"), 200, 200);
        write("closed-mesh", Renders.project(mesh));
        Scene pole = sized(ClosedMeshTest.sphereScene(new Vec3(0, 0, 4), ClosedMeshTest.RENDERED), 201, 201);
        List<Shape> tris = pole.objects().stream().map(SceneObject::shape).toList();
        boolean[] oursOdd = new boolean[201 * 201], mtOdd = new boolean[201 * 201];
        write("closed-mesh-crossings", crossings(pole, tris, oursOdd), oursOdd);
        write("closed-mesh-crossings-textbook", crossings(pole, ClosedMeshTest.textbook(ClosedMeshTest.RENDERED), mtOdd),
                mtOdd);

        // 5. Rays in the planes.
        write("parallel-rays", Renders.project(sized(file("parallel-rays"), 99, 99)));

        // 6. Needle and tiny triangle.
        write("needle", Renders.project(file("needles")));
        Scene tinyTri = file("tiny-triangle");
        write("tiny-triangle", Renders.project(tinyTri));
        write("tiny-triangle-textbook", Renders.textbookShapes(tinyTri));

        // 7. Grazing light: the files, and the scenes at 1e10 with the textbook's wrong pixels.
        for (String kind : new String[] {"plane", "sphere", "mesh"}) {
            Scene g = sized(file("grazing-" + kind), 160, 160);
            boolean[] wrong = new boolean[160 * 160];
            Image gi = Renders.project(g);
            ModelOracle.compare(g, gi, GrazingLightTest.TOLERANCE, GrazingLightTest.COS_85, wrong);
            write("grazing-" + kind, gi, wrong);
            Scene big = sized(GrazingLightTest.scene(kind, kind.equals("plane") ? 89.9 : 89, 1e10), 160, 160);
            boolean[] tw = new boolean[160 * 160];
            Image ti = Renders.textbook(big);
            ModelOracle.compare(big, ti, GrazingLightTest.TOLERANCE, GrazingLightTest.COS_85, tw);
            write("grazing-" + kind + "-1e10-textbook", ti, tw);
            Scene unit = sized(GrazingLightTest.scene(kind, kind.equals("plane") ? 89.9 : 89, 1), 160, 160);
            boolean[] rw = new boolean[160 * 160];
            Image ri = Renders.textbookWithoutEpsilon(unit);
            ModelOracle.compare(unit, ri, GrazingLightTest.TOLERANCE, GrazingLightTest.COS_85, rw);
            write("grazing-" + kind + "-no-epsilon", ri, rw);
        }

        // 8. Far from the origin.
        Scene base = sized(file("far-from-origin"), 256, 192);
        Image at0 = Renders.project(base), tb0 = Renders.textbook(base);
        write("far-from-origin", at0);
        Scene far = FarFromOriginTest.translate(base, FarFromOriginTest.by(1e12));
        Image farOurs = Renders.project(far), farTextbook = Renders.textbook(far);
        write("far-from-origin-1e12", farOurs, farOurs.differences(at0, 1));
        write("far-from-origin-1e12-textbook", farTextbook, farTextbook.differences(tb0, 1));

        // 12. The torus: edge-on (a row of holes for the textbook), far from the eye (noise).
        for (String[] c : new String[][] {{"torus-edge-on", "1, 0.01, 0, 2, 0.005, false"},
            {"torus-far", "1, 0.25, 0, 1e4, 0.3, true"}, {"torus-thin-ring", "1, 0.01, 0, 3, 0.08, true"}}) {
            Scene s = ThinTorusTest.sceneOf(c[1]);
            boolean[] ours12 = new boolean[ThinTorusTest.W * ThinTorusTest.H], textbook12 = new boolean[ours12.length];
            ThinTorusTest.run(c[1], false, ours12);
            ThinTorusTest.run(c[1], true, textbook12);
            write(c[0], Renders.project(s), ours12);
            write(c[0] + "-textbook", Renders.textbookShapes(s), textbook12);
        }

        // 13. Coincident faces: the pit, and the textbook's film across it.
        Image pitOurs = Renders.project(ObjectHardCasesTest.pitScene(false));
        Image pitTextbook = Renders.project(ObjectHardCasesTest.pitScene(true));
        write("pit", pitOurs);
        write("pit-textbook", pitTextbook, pitTextbook.differences(pitOurs, 1));

        // 9, 10.
        write("coplanar", Renders.project(sized(file("coplanar"), 192, 144)));
        write("facing-mirrors", Renders.project(sized(file("facing-mirrors"), 192, 144)));
    }
}
