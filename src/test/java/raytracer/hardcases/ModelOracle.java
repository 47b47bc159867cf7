package raytracer.hardcases;

import raytracer.geometry.Ray;
import raytracer.geometry.Shape;
import raytracer.geometry.SurfacePoint;
import raytracer.math.Vec3;
import raytracer.render.PrimaryRays;
import raytracer.scene.Scene;
import raytracer.shading.DirectionalLight;
import raytracer.shading.Material;
import raytracer.shading.WhittedMaterial;

/**
 * The value the reference model gives to each pixel of a scene in which every light above a
 * surface reaches it and every mirror ray sees the background: scenes of one convex object (or
 * a plane) alone, where nothing can shadow or reflect anything. Computed from the formula of
 * MODEL.md term by term, with the project's own first hit and normal, for comparison with a
 * render: a self-shadowed pixel lacks its light's term, a self-reflecting one sees itself
 * instead of the background.
 */
final class ModelOracle {

    /** How a render compares with the oracle. */
    record Comparison(int surfacePixels, int grazingPixels, int wrong, double worst) {
    }

    private ModelOracle() {
    }

    /**
     * @param grazingCos pixels whose light makes {@code N.L} in {@code (0, grazingCos]} are
     *                   counted as grazing
     */
    static Comparison compare(Scene scene, Image img, double tolerance, double grazingCos) {
        return compare(scene, img, tolerance, grazingCos, null);
    }

    /** The same, marking in {@code wrongPixels} (if not null) the pixels that differ. */
    static Comparison compare(Scene scene, Image img, double tolerance, double grazingCos, boolean[] wrongPixels) {
        int w = scene.settings().width(), h = scene.settings().height();
        PrimaryRays camera = new PrimaryRays(scene.camera(), w, h);
        Shape[] shapes = scene.objects().stream().map(o -> o.shape()).toArray(Shape[]::new);
        int surface = 0, grazing = 0, wrong = 0;
        double worst = 0;
        for (int j = 0; j < h; j++) {
            for (int i = 0; i < w; i++) {
                Ray ray = camera.through(i + 0.5, j + 0.5);
                double best = Double.POSITIVE_INFINITY;
                int s = -1;
                for (int k = 0; k < shapes.length; k++) {
                    double t = shapes[k].intersect(ray, best, 0);
                    if (t < best) {
                        best = t;
                        s = k;
                    }
                }
                double[] expected = new double[3];
                if (s < 0) {
                    expected = new double[] {scene.background().r(), scene.background().g(), scene.background().b()};
                } else {
                    surface++;
                    SurfacePoint sp = shapes[s].surfaceAt(ray, best, 0);
                    Vec3 n = sp.normal();
                    if (n.dot(ray.direction()) > 0) {
                        n = n.negate();
                    }
                    WhittedMaterial m = (WhittedMaterial) scene.objects().get(s).material();
                    boolean graze = local(scene, m, n, ray.direction(), expected, grazingCos);
                    if (graze) {
                        grazing++;
                    }
                    if (scene.settings().depth() > 0 && m.reflects()) { // ks C times the background
                        expected[0] += m.ks() * m.color().r() * scene.background().r();
                        expected[1] += m.ks() * m.color().g() * scene.background().g();
                        expected[2] += m.ks() * m.color().b() * scene.background().b();
                    }
                }
                double err = 0;
                for (int c = 0; c < 3; c++) {
                    err = Math.max(err, Math.abs(img.value(j * w + i, c) - expected[c]));
                }
                worst = Math.max(worst, err);
                if (!(err <= tolerance)) {
                    wrong++;
                    if (wrongPixels != null) {
                        wrongPixels[j * w + i] = true;
                    }
                }
            }
        }
        return new Comparison(surface, grazing, wrong, worst);
    }

    /** kd Ia C + sum over the lights with N.L > 0 of (kd N.L + ks (N.H)^n) I C; whether one grazes. */
    private static boolean local(Scene scene, WhittedMaterial m, Vec3 n, Vec3 d, double[] out, double grazingCos) {
        double kd = m.kd(), ks = m.ks();
        double r = kd * scene.ambient().r() * m.color().r();
        double g = kd * scene.ambient().g() * m.color().g();
        double b = kd * scene.ambient().b() * m.color().b();
        boolean graze = false;
        for (var any : scene.lights()) {
            DirectionalLight light = (DirectionalLight) any;
            Vec3 l = light.direction();
            double nl = n.dot(l);
            if (!(nl > 0)) {
                continue;
            }
            graze |= nl <= grazingCos;
            Vec3 hv = l.minus(d);
            double nh = n.dot(hv) / hv.length();
            double f = kd * nl + (nh > 0 ? ks * Math.pow(nh, m.n()) : 0);
            r += f * light.intensity().r() * m.color().r();
            g += f * light.intensity().g() * m.color().g();
            b += f * light.intensity().b() * m.color().b();
        }
        out[0] = r;
        out[1] = g;
        out[2] = b;
        return graze;
    }
}
