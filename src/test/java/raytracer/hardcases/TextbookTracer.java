package raytracer.hardcases;

import java.util.List;
import raytracer.geometry.Ray;
import raytracer.geometry.Shape;
import raytracer.geometry.SurfacePoint;
import raytracer.math.Vec3;
import raytracer.render.PrimaryRays;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.DirectionalLight;
import raytracer.shading.Material;
import raytracer.shading.WhittedMaterial;

/**
 * A textbook tracer of the reference model, for comparison only: same camera rays, same formula,
 * but secondary rays (shadow and mirror) start at the hit point itself and rely on the shapes'
 * fixed {@code t > T_MIN} (see {@link Textbook}) to skip the surface they leave; with
 * {@code T_MIN = 0} it shows raw self-intersection. Single-threaded; not thread-safe.
 */
final class TextbookTracer {

    private final Scene scene;
    private final Shape[] shapes;
    private final Material[] materials;

    TextbookTracer(Scene scene) {
        this.scene = scene;
        List<SceneObject> objects = scene.objects();
        this.shapes = objects.stream().map(SceneObject::shape).toArray(Shape[]::new);
        this.materials = objects.stream().map(SceneObject::material).toArray(Material[]::new);
    }

    static Image render(Scene scene) {
        return new TextbookTracer(scene).render();
    }

    Image render() {
        int w = scene.settings().width(), h = scene.settings().height();
        PrimaryRays camera = new PrimaryRays(scene.camera(), w, h);
        double[] out = new double[3 * w * h];
        double[] px = new double[3];
        for (int j = 0; j < h; j++) {
            for (int i = 0; i < w; i++) {
                trace(camera.through(i + 0.5, j + 0.5), scene.settings().depth(), px);
                System.arraycopy(px, 0, out, 3 * (j * w + i), 3);
            }
        }
        return new Image(w, h, out);
    }

    private int closest(Ray ray, double[] t) {
        int best = -1;
        double bt = Double.POSITIVE_INFINITY;
        for (int s = 0; s < shapes.length; s++) {
            double ts = shapes[s].intersect(ray, bt, 0);
            if (ts < bt) {
                bt = ts;
                best = s;
            }
        }
        t[0] = bt;
        return best;
    }

    /** The model's colour along {@code ray}, recursively, as a textbook writes it. */
    void trace(Ray ray, int depth, double[] out) {
        double[] t = new double[1];
        int s = closest(ray, t);
        if (s < 0) {
            out[0] = scene.background().r();
            out[1] = scene.background().g();
            out[2] = scene.background().b();
            return;
        }
        WhittedMaterial m = (WhittedMaterial) materials[s];
        SurfacePoint sp = shapes[s].surfaceAt(ray, t[0], 0);
        Vec3 p = sp.point(), n = sp.normal();
        Vec3 d = ray.direction();
        if (n.dot(d) > 0) {
            n = n.negate();
        }
        double kd = m.kd(), ks = m.ks();
        double r = kd * scene.ambient().r() * m.color().r();
        double g = kd * scene.ambient().g() * m.color().g();
        double b = kd * scene.ambient().b() * m.color().b();
        for (var any : scene.lights()) {
            DirectionalLight light = (DirectionalLight) any;
            Vec3 l = light.direction();
            double nl = n.dot(l);
            if (!(nl > 0)) {
                continue;
            }
            Ray shadow = new Ray(p, l);
            double[] ts = new double[1];
            if (closest(shadow, ts) >= 0) {
                continue;
            }
            Vec3 hv = l.minus(d).normalized();
            double nh = n.dot(hv);
            double f = kd * nl + (nh > 0 ? ks * Math.pow(nh, m.n()) : 0);
            r += f * light.intensity().r() * m.color().r();
            g += f * light.intensity().g() * m.color().g();
            b += f * light.intensity().b() * m.color().b();
        }
        if (depth > 0 && m.reflects()) {
            Vec3 rd = d.minus(n.times(2 * d.dot(n))).normalized();
            double[] refl = new double[3];
            trace(new Ray(p, rd), depth - 1, refl);
            r += ks * m.color().r() * refl[0];
            g += ks * m.color().g() * refl[1];
            b += ks * m.color().b() * refl[2];
        }
        out[0] = r;
        out[1] = g;
        out[2] = b;
    }
}
