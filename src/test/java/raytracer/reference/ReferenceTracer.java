package raytracer.reference;

import java.util.ArrayList;
import java.util.List;
import raytracer.geometry.Plane;
import raytracer.geometry.Shape;
import raytracer.geometry.Sphere;
import raytracer.geometry.Triangle;
import raytracer.geometry.TriangleMesh;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.scene.Camera;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.AreaLight;
import raytracer.shading.Attenuation;
import raytracer.shading.DirectionalLight;
import raytracer.shading.Fresnel;
import raytracer.shading.Light;
import raytracer.shading.PointLight;
import raytracer.shading.SpotLight;
import raytracer.shading.WhittedMaterial;

/**
 * The image a scene should give, by a small raytracer written from docs/model.md alone. It reads
 * the scene's description (the camera's vectors, each shape's centre, radius, point, normal and
 * vertices, each light's and material's parameters) and shares no code with the renderer: its own
 * camera rays, its own intersections (the geometric sphere, the plane divided through, Möller and
 * Trumbore for triangles, a box test per mesh, no acceleration structure), its own recursive
 * Whitted shading with the lights' formulas, shadows through glass, refraction and Fresnel, no
 * cutoff. Secondary rays start 1e-9 of the point's magnitude off the surface (an epsilon, not the
 * renderer's error bound). The one thing it takes from the renderer is the interpolated normal of a
 * smooth mesh ({@code surfaceAt(...).shadingNormal()}), which the scene's description does not
 * hold; a jittered area light is taken at its cells' centres. Test code; not thread-safe.
 */
public final class ReferenceTracer {

    private static final int SPHERE = 0, PLANE = 1, TRIANGLE = 2;

    /** One primitive: its kind, its object, its numbers. */
    private record Prim(int kind, int object, double[] v, TriangleMesh mesh, int index) {
    }

    /** An object's primitives and, for a mesh, its bounding box. */
    private record Group(int from, int to, double[] box) {
    }

    private final Scene scene;
    private final List<Prim> prims = new ArrayList<>();
    private final List<Group> groups = new ArrayList<>();
    private final WhittedMaterial[] materials;
    private final int depth;
    private long rays;

    /**
     * @throws IllegalArgumentException for a shape, material or light it does not know
     */
    public ReferenceTracer(Scene scene) {
        this.scene = scene;
        this.depth = scene.settings().depth();
        List<SceneObject> objects = scene.objects();
        materials = new WhittedMaterial[objects.size()];
        for (int o = 0; o < objects.size(); o++) {
            if (!(objects.get(o).material() instanceof WhittedMaterial m)) {
                throw new IllegalArgumentException("unknown material " + objects.get(o).material());
            }
            materials[o] = m;
            Shape s = objects.get(o).shape();
            int from = prims.size();
            double[] box = null;
            if (s instanceof Sphere sp) {
                Vec3 c = sp.center();
                prims.add(new Prim(SPHERE, o, new double[] {c.x(), c.y(), c.z(), sp.radius()}, null, 0));
            } else if (s instanceof Plane pl) {
                Vec3 p = pl.point(), n = pl.normal();
                prims.add(new Prim(PLANE, o, new double[] {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()}, null, 0));
            } else if (s instanceof Triangle t) {
                prims.add(new Prim(TRIANGLE, o, triangle(t.v0(), t.v1(), t.v2()), null, 0));
            } else if (s instanceof TriangleMesh mesh) {
                double[] q = new double[9];
                box = new double[] {Double.MAX_VALUE, Double.MAX_VALUE, Double.MAX_VALUE, -Double.MAX_VALUE,
                    -Double.MAX_VALUE, -Double.MAX_VALUE};
                for (int i = 0; i < mesh.triangleCount(); i++) {
                    mesh.vertices(i, q, 0);
                    for (int k = 0; k < 9; k++) {
                        box[k % 3] = Math.min(box[k % 3], q[k]);
                        box[3 + k % 3] = Math.max(box[3 + k % 3], q[k]);
                    }
                    prims.add(new Prim(TRIANGLE, o, triangle(new Vec3(q[0], q[1], q[2]), new Vec3(q[3], q[4], q[5]),
                            new Vec3(q[6], q[7], q[8])), mesh.hasNormals() ? mesh : null, i));
                }
            } else {
                throw new IllegalArgumentException("the shape " + s.getClass().getSimpleName());
            }
            groups.add(new Group(from, prims.size(), box));
        }
        for (Light l : scene.lights()) {
            if (!(l instanceof DirectionalLight || l instanceof PointLight || l instanceof SpotLight
                    || l instanceof AreaLight)) {
                throw new IllegalArgumentException("unknown light " + l);
            }
        }
    }

    /** Vertices, then the edges e1 = b - a, e2 = c - a, then the unit normal e1 x e2. */
    private static double[] triangle(Vec3 a, Vec3 b, Vec3 c) {
        Vec3 e1 = b.minus(a), e2 = c.minus(a), n = e1.cross(e2);
        n = n.times(1 / n.length());
        return new double[] {a.x(), a.y(), a.z(), e1.x(), e1.y(), e1.z(), e2.x(), e2.y(), e2.z(), n.x(), n.y(), n.z()};
    }

    public long rays() {
        return rays;
    }

    /** The image at the scene's camera, {@code width x height}, one ray through each pixel's centre: linear RGB, row by row. */
    public double[] render(int width, int height) {
        Camera cam = scene.camera();
        Vec3 e = cam.position(), f = cam.lookAt().minus(e);
        double d = f.length();
        f = f.times(1 / d);
        Vec3 right = f.cross(cam.up());
        right = right.times(1 / right.length());
        Vec3 up = right.cross(f);
        up = up.times(1 / up.length());
        double l = 2 * d * Math.tan(Math.toRadians(cam.fovDegrees()) / 2);
        double[] out = new double[3 * width * height];
        for (int j = 0; j < height; j++) {
            for (int i = 0; i < width; i++) {
                double x = -l / 2 + (i + 0.5) * l / width, y = (height / 2.0 - (j + 0.5)) * l / width;
                Vec3 through = cam.lookAt().plus(right.times(x)).plus(up.times(y));
                Vec3 dir = through.minus(e);
                double[] c = color(e, dir.times(1 / dir.length()), 0);
                System.arraycopy(c, 0, out, 3 * (j * width + i), 3);
            }
        }
        return out;
    }

    // ------------------------------------------------------------------------ intersection

    /** The nearest hit: {t, primitive index}, or null. */
    private double[] closest(Vec3 o, Vec3 d, double tMax) {
        double best = tMax;
        int which = -1;
        for (Group g : groups) {
            if (g.box != null && !box(g.box, o, d, best)) {
                continue;
            }
            for (int k = g.from; k < g.to; k++) {
                double t = intersect(prims.get(k), o, d);
                if (t > 0 && t < best) {
                    best = t;
                    which = k;
                }
            }
        }
        return which < 0 ? null : new double[] {best, which};
    }

    private static boolean box(double[] b, Vec3 o, Vec3 d, double tMax) {
        double t0 = 0, t1 = tMax;
        double[] os = {o.x(), o.y(), o.z()}, ds = {d.x(), d.y(), d.z()};
        for (int a = 0; a < 3; a++) {
            double lo = (b[a] - os[a]) / ds[a], hi = (b[3 + a] - os[a]) / ds[a];
            if (lo > hi) {
                double t = lo;
                lo = hi;
                hi = t;
            }
            if (Double.isNaN(lo) || Double.isNaN(hi)) { // origin on the slab's face, parallel ray
                continue;
            }
            t0 = Math.max(t0, lo);
            t1 = Math.min(t1, hi * (1 + 1e-12));
            if (t0 > t1) {
                return false;
            }
        }
        return true;
    }

    private static double intersect(Prim p, Vec3 o, Vec3 d) {
        double[] v = p.v;
        switch (p.kind) {
            case SPHERE -> {
                double fx = o.x() - v[0], fy = o.y() - v[1], fz = o.z() - v[2], r = v[3];
                double b = fx * d.x() + fy * d.y() + fz * d.z();
                // the squared distance from the centre to the line, computed from the foot of the perpendicular
                double hx = fx - b * d.x(), hy = fy - b * d.y(), hz = fz - b * d.z();
                double disc = r * r - (hx * hx + hy * hy + hz * hz);
                if (disc < 0) {
                    return -1;
                }
                double q = -b - Math.copySign(Math.sqrt(disc), b);
                double c = (Math.sqrt(fx * fx + fy * fy + fz * fz) - r) * (Math.sqrt(fx * fx + fy * fy + fz * fz) + r);
                double t1 = q, t2 = c / q;
                double lo = Math.min(t1, t2), hi = Math.max(t1, t2);
                return lo > 0 ? lo : hi;
            }
            case PLANE -> {
                double den = v[3] * d.x() + v[4] * d.y() + v[5] * d.z();
                if (den == 0) {
                    return -1;
                }
                return ((v[0] - o.x()) * v[3] + (v[1] - o.y()) * v[4] + (v[2] - o.z()) * v[5]) / den;
            }
            default -> {
                // Möller and Trumbore
                double e1x = v[3], e1y = v[4], e1z = v[5], e2x = v[6], e2y = v[7], e2z = v[8];
                double px = d.y() * e2z - d.z() * e2y, py = d.z() * e2x - d.x() * e2z, pz = d.x() * e2y - d.y() * e2x;
                double det = e1x * px + e1y * py + e1z * pz;
                if (det == 0) {
                    return -1;
                }
                double inv = 1 / det;
                double tx = o.x() - v[0], ty = o.y() - v[1], tz = o.z() - v[2];
                double u = (tx * px + ty * py + tz * pz) * inv;
                if (u < 0 || u > 1) {
                    return -1;
                }
                double qx = ty * e1z - tz * e1y, qy = tz * e1x - tx * e1z, qz = tx * e1y - ty * e1x;
                double w = (d.x() * qx + d.y() * qy + d.z() * qz) * inv;
                if (w < 0 || u + w > 1) {
                    return -1;
                }
                return (e2x * qx + e2y * qy + e2z * qz) * inv;
            }
        }
    }

    /** The hit point, put back on the surface, and the outward geometric normal. */
    private static Vec3[] surface(Prim p, Vec3 o, Vec3 d, double t) {
        double[] v = p.v;
        Vec3 x = o.plus(d.times(t));
        switch (p.kind) {
            case SPHERE -> {
                Vec3 c = new Vec3(v[0], v[1], v[2]), n = x.minus(c);
                n = n.times(1 / n.length());
                return new Vec3[] {c.plus(n.times(v[3])), n};
            }
            case PLANE -> {
                Vec3 n = new Vec3(v[3], v[4], v[5]);
                double h = x.minus(new Vec3(v[0], v[1], v[2])).dot(n);
                return new Vec3[] {x.minus(n.times(h)), n};
            }
            default -> {
                return new Vec3[] {x, new Vec3(v[9], v[10], v[11])};
            }
        }
    }

    /** A point 1e-9 of its magnitude off the surface, on the side {@code side} points to. */
    private static Vec3 off(Vec3 p, Vec3 side) {
        double m = Math.max(1, p.maxAbs());
        return p.plus(side.times(1e-9 * m));
    }

    // ------------------------------------------------------------------------------ shading

    /** The colour seen from {@code o} along the unit {@code d}, after {@code level} secondary rays. */
    private double[] color(Vec3 o, Vec3 d, int level) {
        rays++;
        double[] hit = closest(o, d, Double.POSITIVE_INFINITY);
        Rgb bg = scene.background();
        if (hit == null) {
            return new double[] {bg.r(), bg.g(), bg.b()};
        }
        Prim p = prims.get((int) hit[1]);
        WhittedMaterial m = materials[p.object];
        Vec3[] s = surface(p, o, d, hit[0]);
        Vec3 x = s[0], g = s[1];
        boolean entering = g.dot(d) <= 0;
        if (!entering) {
            g = g.negate();
        }
        Vec3 n = g;
        boolean smooth = false;
        if (p.mesh != null) {
            var sp = p.mesh.surfaceAt(new raytracer.geometry.Ray(o, d), hit[0], p.index);
            if (sp.isSmooth()) {
                smooth = true;
                n = sp.shadingNormal().dot(g) < 0 ? sp.shadingNormal().negate() : sp.shadingNormal();
            }
        }
        double[] c = {m.color().r(), m.color().g(), m.color().b()};
        Rgb ia = scene.ambient();
        double[] out = {m.kd() * ia.r() * c[0], m.kd() * ia.g() * c[1], m.kd() * ia.b() * c[2]};
        if ((m.kd() > 0 || m.ks() > 0) && !m.color().isBlack()) {
            for (Light light : scene.lights()) {
                for (double[] ls : samples(light, x)) {
                    Vec3 l = new Vec3(ls[0], ls[1], ls[2]);
                    double nl = n.dot(l);
                    if (!(nl > 0) || smooth && !(g.dot(l) > 0)) {
                        continue;
                    }
                    double[] pass = transmission(off(x, g), l, ls[3]);
                    if (pass == null) {
                        continue;
                    }
                    Vec3 h = l.minus(d);
                    h = h.times(1 / h.length());
                    double nh = n.dot(h);
                    double f = m.kd() * nl + (nh > 0 ? m.ks() * Math.pow(nh, m.n()) : 0);
                    for (int k = 0; k < 3; k++) {
                        out[k] += f * ls[4 + k] * pass[k] * c[k];
                    }
                }
            }
        }
        if (level >= depth || m.color().isBlack()) {
            return out;
        }
        double cosI = -n.dot(d);
        Vec3 about = n;
        if (smooth && !(cosI > 0)) {
            about = g;
            cosI = -g.dot(d);
        }
        double reflect = m.ks(), refract = 0, eta = 0, cosT = 0;
        if (m.kt() > 0) {
            eta = entering ? 1 / m.ior() : m.ior();
            double k = 1 - eta * eta * (1 - cosI * cosI);
            if (k < 0) {
                reflect = m.ks() + m.kt();
            } else {
                cosT = Math.sqrt(k);
                double fr = fresnel(m, cosI, cosT, eta);
                reflect = m.ks() + m.kt() * fr;
                refract = m.kt() * (1 - fr);
            }
        }
        if (reflect > 0) {
            Vec3 r = d.minus(n.times(2 * d.dot(n)));
            if (smooth && !(r.dot(g) > 0)) {
                r = d.minus(g.times(2 * d.dot(g)));
            }
            double[] rc = color(off(x, g), r.times(1 / r.length()), level + 1);
            for (int k = 0; k < 3; k++) {
                out[k] += reflect * c[k] * rc[k];
            }
        }
        if (refract > 0) {
            Vec3 t = d.times(eta).plus(about.times(eta * cosI - cosT));
            if (smooth && !(t.dot(g) < 0)) {
                double cg = -g.dot(d), kg = 1 - eta * eta * (1 - cg * cg);
                t = d.times(eta).plus(g.times(eta * cg - Math.sqrt(Math.max(kg, 0))));
            }
            double[] tc = color(off(x, g.negate()), t.times(1 / t.length()), level + 1);
            for (int k = 0; k < 3; k++) {
                out[k] += refract * c[k] * tc[k];
            }
        }
        return out;
    }

    private static double fresnel(WhittedMaterial m, double cosI, double cosT, double eta) {
        if (m.fresnel() == Fresnel.OFF) {
            return 0;
        }
        if (m.fresnel() == Fresnel.SCHLICK) {
            double r0 = Math.pow((m.ior() - 1) / (m.ior() + 1), 2);
            return r0 + (1 - r0) * Math.pow(1 - (eta > 1 ? cosT : cosI), 5);
        }
        double rs = (eta * cosI - cosT) / (eta * cosI + cosT), rp = (cosI - eta * cosT) / (cosI + eta * cosT);
        return (rs * rs + rp * rp) / 2;
    }

    /**
     * What a shadow ray from {@code o} toward {@code l}, up to {@code dist}, keeps of its light
     * per channel: the product of {@code kt C} of the surfaces it crosses; null when one is opaque.
     */
    private double[] transmission(Vec3 o, Vec3 l, double dist) {
        double[] pass = {1, 1, 1};
        double left = dist;
        while (true) {
            rays++;
            double[] hit = closest(o, l, left);
            if (hit == null) {
                return pass;
            }
            Prim p = prims.get((int) hit[1]);
            WhittedMaterial m = materials[p.object];
            if (!(m.kt() > 0) || m.color().isBlack()) {
                return null;
            }
            pass[0] *= m.kt() * m.color().r();
            pass[1] *= m.kt() * m.color().g();
            pass[2] *= m.kt() * m.color().b();
            Vec3[] s = surface(p, o, l, hit[0]);
            Vec3 side = s[1].dot(l) > 0 ? s[1] : s[1].negate();
            o = off(s[0], side);
            left -= hit[0];
        }
    }

    /** The samples of a light seen from {@code x}: {L (unit, toward it), distance, I arriving (rgb)} each. */
    private static List<double[]> samples(Light light, Vec3 x) {
        List<double[]> out = new ArrayList<>();
        if (light instanceof DirectionalLight dl) {
            Vec3 l = dl.direction();
            out.add(new double[] {l.x(), l.y(), l.z(), Double.POSITIVE_INFINITY, dl.intensity().r(),
                dl.intensity().g(), dl.intensity().b()});
        } else if (light instanceof PointLight pl) {
            point(out, pl.position(), x, pl.intensity(), pl.attenuation(), 1);
        } else if (light instanceof SpotLight sl) {
            Vec3 toward = x.minus(sl.position());
            double cos = toward.dot(sl.axis()) / toward.length();
            double cr = Math.cos(Math.toRadians(sl.radius())), cf = Math.cos(Math.toRadians(sl.falloff()));
            double factor;
            if (cos >= cr) {
                factor = 1;
            } else if (cos <= cf) {
                factor = 0;
            } else {
                double s = (cos - cf) / (cr - cf);
                factor = s * s * (3 - 2 * s);
            }
            if (factor > 0) {
                point(out, sl.position(), x, sl.intensity(), sl.attenuation(), factor);
            }
        } else if (light instanceof AreaLight al) {
            double share = 1.0 / (al.nu() * al.nv());
            for (int b = 0; b < al.nv(); b++) {
                for (int a = 0; a < al.nu(); a++) {
                    Vec3 at = al.position().plus(al.u().times((a + 0.5) / al.nu() - 0.5))
                            .plus(al.v().times((b + 0.5) / al.nv() - 0.5));
                    point(out, at, x, al.intensity(), al.attenuation(), share);
                }
            }
        }
        return out;
    }

    private static void point(List<double[]> out, Vec3 at, Vec3 x, Rgb i, Attenuation a, double factor) {
        Vec3 l = at.minus(x);
        double r = l.length();
        if (!(r > 0)) {
            return;
        }
        double k = factor / (a.constant() + a.linear() * r + a.quadratic() * r * r);
        out.add(new double[] {l.x() / r, l.y() / r, l.z() / r, r, i.r() * k, i.g() * k, i.b() * k});
    }
}
