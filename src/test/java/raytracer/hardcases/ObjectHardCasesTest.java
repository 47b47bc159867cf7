package raytracer.hardcases;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.math.BigDecimal;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import raytracer.geometry.Box;
import raytracer.geometry.Cone;
import raytracer.geometry.Csg;
import raytracer.geometry.Cylinder;
import raytracer.geometry.Disc;
import raytracer.geometry.Plane;
import raytracer.geometry.Ray;
import raytracer.geometry.Shape;
import raytracer.geometry.Sphere;
import raytracer.geometry.SurfacePoint;
import raytracer.geometry.Torus;
import raytracer.geometry.Transformed;
import raytracer.math.Rgb;
import raytracer.math.Transform;
import raytracer.math.Vec3;
import raytracer.render.PrimaryRays;
import raytracer.scene.Camera;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.DirectionalLight;
import raytracer.shading.Material;
import raytracer.shading.WhittedMaterial;

/**
 * Hard case 13: the edges of the new shapes. A ray along a box's edge and one starting exactly on
 * a face; rays parallel to a cylinder's axis, inside it and grazing its side; a cone's apex; a
 * disc seen edge-on; a shape scaled by 1e-3 and 1e3 on different axes; and a scene of every new
 * shape translated 1e6 from the origin, whose secondary rays must leave their surfaces through
 * the transforms as they do at the origin.
 */
class ObjectHardCasesTest {

    static final double INF = Double.POSITIVE_INFINITY;

    /** Directions with zero components (both signs), along axes and in coordinate planes, and random ones. */
    static Vec3 direction(SplittableRandom r) {
        double[] c = new double[3];
        int kind = r.nextInt(4);
        for (int i = 0; i < 3; i++) {
            c[i] = r.nextDouble(-1, 1);
        }
        if (kind == 0) { // along an axis
            int a = r.nextInt(3);
            for (int i = 0; i < 3; i++) {
                c[i] = i == a ? (r.nextBoolean() ? 1 : -1) : (r.nextBoolean() ? 0.0 : -0.0);
            }
        } else if (kind == 1) { // in a coordinate plane
            c[r.nextInt(3)] = r.nextBoolean() ? 0.0 : -0.0;
        }
        Vec3 d = new Vec3(c[0], c[1], c[2]);
        double l = d.length();
        return l > 0 ? new Vec3(c[0] / l, c[1] / l, c[2] / l) : Vec3.X;
    }

    /** Origins on the shapes' special places: corners, edges, faces, axes, rims, apexes, and anywhere. */
    static double coordinate(SplittableRandom r) {
        double[] special = {-1, -0.5, 0, -0.0, 0.5, 1, 0.25, 0.75, 1.25, -1.25, 2, -2, 1e-300, -1e-300};
        return r.nextInt(3) == 0 ? r.nextDouble(-3, 3) : special[r.nextInt(special.length)];
    }

    static final List<Shape> SHAPES = List.of(
            new Box(new Vec3(-1, -1, -1), new Vec3(1, 1, 1)),
            new Cylinder(new Vec3(0, -1, 0), new Vec3(0, 1, 0), 0.5, false),
            new Cylinder(new Vec3(0, -1, 0), new Vec3(0, 1, 0), 0.5, true),
            new Cone(new Vec3(0, -1, 0), 1, new Vec3(0, 1, 0), 0, false),
            new Cone(new Vec3(0, -1, 0), 1, new Vec3(0, 1, 0), 0.25, true),
            new Disc(Vec3.ZERO, Vec3.Y, 1, 0.25),
            new Torus(1, 0.25),
            new Transformed(new Sphere(Vec3.ZERO, 1), Transform.scale(1e3, 1e-3, 1)),
            new Csg(Csg.Operation.DIFFERENCE, List.of(new Box(new Vec3(-1, -1, -1), new Vec3(1, 1, 1)),
                    new Sphere(Vec3.ZERO, 1.25), new Cylinder(new Vec3(0, -2, 0), new Vec3(0, 2, 0), 0.5, false))));

    /**
     * 30,000 rays per shape from its corners, edges, faces, axis, rim and apex, along axes (with
     * +0 and -0 components), in coordinate planes and anywhere: every answer is a t > 0 or no
     * hit, never NaN; every hit has a finite point and a unit normal.
     */
    @Test
    void noNaNFromAnyRayAtAnyEdge() {
        SplittableRandom r = new SplittableRandom(13);
        for (Shape s : SHAPES) {
            for (int i = 0; i < 30000; i++) {
                Vec3 o = new Vec3(coordinate(r), coordinate(r), coordinate(r));
                Ray ray = new Ray(o, direction(r));
                double t = s.intersect(ray, INF, 0);
                assertTrue(t == INF || (t > 0 && Double.isFinite(t)), () -> s + ": t = " + t + " for " + ray);
                if (t < INF) {
                    SurfacePoint p = s.surfaceAt(ray, t, 0);
                    assertTrue(p.point().isFinite(), () -> s + ": point " + p.point() + " for " + ray);
                    assertEquals(1, p.normal().length(), 1e-12, () -> s + ": normal " + p.normal() + " for " + ray);
                }
            }
        }
    }

    @Test
    void boxEdgesAndFaces() {
        Box box = new Box(new Vec3(-1, -1, -1), new Vec3(1, 1, 1));
        Box right = new Box(new Vec3(1, -1, -1), new Vec3(3, 1, 1));
        // A grid of rays lying exactly in the face x = 1 that the two boxes share, in every direction
        // of that plane: each belongs to exactly one box (the one whose low face it is).
        SplittableRandom r = new SplittableRandom(2);
        for (int i = 0; i < 2000; i++) {
            double a = r.nextDouble(0, 2 * Math.PI);
            Ray ray = new Ray(1, Math.cos(a) * -4, Math.sin(a) * -4, 0, Math.cos(a), Math.sin(a));
            boolean inLeft = box.intersect(ray, INF, 0) < INF, inRight = right.intersect(ray, INF, 0) < INF;
            assertTrue(!inLeft, "the high face of the left box is not in it: " + ray);
            boolean crossesSquare = Math.abs(Math.sin(a)) * 4 <= 1 || Math.abs(Math.cos(a)) * 4 <= 1
                    || true; // every such line through the centre's ring meets the face's square
            assertEquals(crossesSquare, inRight, "" + ray);
        }
        // A ray starting exactly on a face, at every angle: outward no hit; inward the far side.
        for (int i = 0; i < 2000; i++) {
            Vec3 d = direction(r);
            Ray ray = new Ray(1, r.nextDouble(-0.9, 0.9), r.nextDouble(-0.9, 0.9), d.x(), d.y(), d.z());
            double t = box.intersect(ray, INF, 0);
            if (d.x() > 0 || (d.x() == 0)) {
                // outward, or along the face (the high face is not in the box): nothing
                assertEquals(INF, t, "" + ray);
            } else {
                assertTrue(t > 0 && t < INF, "" + ray);
                Vec3 p = ray.at(t);
                assertTrue(Math.abs(p.x()) > 0.999 || Math.abs(p.y()) > 0.999 || Math.abs(p.z()) > 0.999);
            }
        }
    }

    @Test
    void cylinderAlongItsAxisInsideAndGrazing() {
        Cylinder c = new Cylinder(new Vec3(0, -1, 0), new Vec3(0, 1, 0), 0.5, false);
        // Parallel to the axis on a grid: hits the base exactly when x^2 + z^2 < 0.25.
        for (int i = -30; i <= 30; i++) {
            for (int k = -30; k <= 30; k++) {
                double x = i / 50.0, z = k / 50.0;
                double t = c.intersect(new Ray(x, -5, z, 0, 1, 0), INF, 0);
                boolean inside = x * x + z * z < 0.25;
                if (Math.abs(x * x + z * z - 0.25) > 1e-12) {
                    assertEquals(inside ? 4 : INF, t, 1e-15, "at " + x + ", " + z);
                }
            }
        }
        // From inside, in every direction: one hit, on the surface, with the normal pointing away
        // from the axis (side) or along it (ends).
        SplittableRandom r = new SplittableRandom(3);
        for (int i = 0; i < 5000; i++) {
            Vec3 o = new Vec3(r.nextDouble(-0.3, 0.3), r.nextDouble(-0.9, 0.9), r.nextDouble(-0.3, 0.3));
            Ray ray = new Ray(o, direction(r));
            double t = c.intersect(ray, INF, 0);
            assertTrue(t > 0 && t < INF, "from inside: " + ray);
            SurfacePoint p = c.surfaceAt(ray, t, 0);
            assertTrue(p.normal().dot(ray.direction()) >= 0, "the normal of an exit points out: " + ray);
        }
        // Grazing the side at 1e-3 to 1e-12 of the radius inside it: the exact chord.
        for (int e = 3; e <= 12; e++) {
            double x = 0.5 - Math.pow(10, -e);
            BigDecimal half = BigDecimal.valueOf(0.25).subtract(new BigDecimal(x).multiply(new BigDecimal(x)))
                    .sqrt(Exact.MC);
            double expected = new BigDecimal(5).subtract(half).doubleValue();
            double t = c.intersect(new Ray(x, 0, 5, 0, 0, -1), INF, 0);
            // The chord is ill-conditioned: an ulp of x moves it by ulp(x) x / half.
            double cond = Math.ulp(x) * x / half.doubleValue();
            assertEquals(expected, t, 4 * cond + 1e-15, "1e-" + e + " inside the side");
        }
    }

    @Test
    void coneApex() {
        Cone cone = new Cone(new Vec3(0, -1, 0), 1, new Vec3(0, 1, 0), 0, false);
        SplittableRandom r = new SplittableRandom(4);
        // Rays aimed exactly at the apex from every direction above the cone's side: a hit at the
        // apex (to rounding), or a touch missed; inside the cone's own angle from above, the apex.
        for (int i = 0; i < 5000; i++) {
            Vec3 from = new Vec3(r.nextDouble(-3, 3), r.nextDouble(1.01, 4), r.nextDouble(-3, 3));
            Vec3 apex = new Vec3(0, 1, 0);
            Ray ray = new Ray(from, apex.minus(from).normalized());
            double t = cone.intersect(ray, INF, 0);
            if (t < INF) {
                SurfacePoint p = cone.surfaceAt(ray, t, 0);
                assertTrue(p.point().isFinite() && Math.abs(p.normal().length() - 1) < 1e-12, "" + ray);
            }
            // The cone's half-angle at the apex is atan(1/2) from the axis: a ray within it from
            // above goes on into the cone, so it must hit it, at the apex.
            Vec3 d = ray.direction();
            // The line meets the quadric in a double root at the apex, which double precision gives
            // to sqrt(u) = 1e-8 of the distance; the normal there is the axis or, a rounding away
            // from the apex, one of the side's normals, all of which lie within the cone of normals
            // at the apex (at least 1 / sqrt 5 along the axis).
            if (-d.y() > Math.cos(Math.atan(0.5)) + 0.01) {
                double dist = from.minus(apex).length();
                assertEquals(dist, t, 4 * Math.sqrt(0x1p-53) * dist, "" + ray);
                assertTrue(cone.surfaceAt(ray, t, 0).normal().y() >= 1 / Math.sqrt(5) - 1e-12, "" + ray);
            }
        }
    }

    @Test
    void discEdgeOn() {
        Disc disc = new Disc(Vec3.ZERO, Vec3.Y, 1, 0.25);
        SplittableRandom r = new SplittableRandom(5);
        for (int i = 0; i < 5000; i++) {
            double a = r.nextDouble(0, 2 * Math.PI);
            // In its plane: never.
            Ray in = new Ray(-3 * Math.cos(a), r.nextBoolean() ? 0.0 : -0.0, -3 * Math.sin(a), Math.cos(a),
                    r.nextBoolean() ? 0.0 : -0.0, Math.sin(a));
            assertEquals(INF, disc.intersect(in, INF, 0));
            // At 1e-15 to 1e-1 rad to it, through a chosen point: hit exactly where the point is on the annulus.
            double angle = Math.pow(10, r.nextDouble(-15, -1));
            double px = r.nextDouble(-1.2, 1.2), pz = r.nextDouble(-1.2, 1.2);
            double rr = Math.hypot(px, pz);
            Vec3 d = new Vec3(Math.cos(a) * Math.cos(angle), -Math.sin(angle), Math.sin(a) * Math.cos(angle));
            Vec3 o = new Vec3(px, 0, pz).minus(d.times(2));
            double t = disc.intersect(new Ray(o, d), INF, 0);
            if (Math.abs(rr - 1) > 1e-6 && Math.abs(rr - 0.25) > 1e-6) {
                assertEquals(rr <= 1 && rr >= 0.25, t < INF, "at " + angle + " rad through (" + px + ", " + pz + ")");
            }
        }
    }

    /**
     * An ellipsoid of semi-axes 1e3, 1e-3 and 1 (the unit sphere scaled): 20,000 rays from every
     * direction, aimed at points within 1% of its surface, hit it exactly when the exact quadratic
     * of the line and the ellipsoid has a root ahead (in BigDecimal; rays within 1e-9 of tangent
     * left out), and every hit point lies on it.
     */
    @Test
    void ellipsoidOfScales1e3And1eMinus3() {
        double[] s = {1e3, 1e-3, 1};
        Shape e = new Transformed(new Sphere(Vec3.ZERO, 1), Transform.scale(s[0], s[1], s[2]));
        SplittableRandom r = new SplittableRandom(6);
        int hits = 0, misses = 0;
        for (int i = 0; i < 20000; i++) {
            Vec3 u = direction(r);
            double k = 1 + r.nextDouble(-0.01, 0.01);
            Vec3 target = new Vec3(u.x() * s[0] * k, u.y() * s[1] * k, u.z() * s[2] * k);
            Vec3 from = target.plus(direction(r).times(Math.pow(10, r.nextDouble(-3, 4))));
            Vec3 d = target.minus(from).normalized();
            if (!d.isFinite()) {
                continue;
            }
            Ray ray = new Ray(from, d);
            int exact = exactHit(ray, s);
            double t = e.intersect(ray, INF, 0);
            if (exact != 0) {
                assertEquals(exact > 0, t < INF, "" + ray);
            }
            if (t < INF) {
                hits++;
                Vec3 q = e.surfaceAt(ray, t, 0).point();
                double f = q.x() * q.x() / 1e6 + q.y() * q.y() * 1e6 + q.z() * q.z() - 1;
                assertEquals(0, f, 1e-12, "the hit point lies on the ellipsoid");
            } else {
                misses++;
            }
        }
        assertTrue(hits > 5000 && misses > 2000, hits + " hits, " + misses + " misses");
    }

    /**
     * Whether the ray (t > 0) meets {@code sum ((o_i + t d_i) / s_i)^2 = 1}, in exact arithmetic:
     * 1 if it does, -1 if not, 0 when the line is within 1e-9 (relative) of tangent or the origin
     * within 1e-9 of the surface. With {@code a t^2 + 2 b t + c}: real roots when {@code b^2 - ac
     * >= 0}, and then one ahead when {@code b < 0} or {@code c < 0} (the origin inside).
     */
    static int exactHit(Ray r, double[] s) {
        BigDecimal a = BigDecimal.ZERO, b = BigDecimal.ZERO, c = BigDecimal.ONE.negate();
        double[] o = {r.ox, r.oy, r.oz}, d = {r.dx, r.dy, r.dz};
        BigDecimal scale = BigDecimal.ZERO;
        for (int i = 0; i < 3; i++) {
            BigDecimal oi = new BigDecimal(o[i]).divide(new BigDecimal(s[i]), Exact.MC);
            BigDecimal di = new BigDecimal(d[i]).divide(new BigDecimal(s[i]), Exact.MC);
            a = a.add(di.multiply(di));
            b = b.add(oi.multiply(di));
            c = c.add(oi.multiply(oi));
            scale = scale.add(oi.multiply(oi));
        }
        double disc = b.multiply(b).subtract(a.multiply(c)).divide(a.multiply(scale.add(BigDecimal.ONE)), Exact.MC)
                .doubleValue();
        if (Math.abs(disc) <= 1e-9 || Math.abs(c.doubleValue()) <= 1e-9 * (scale.doubleValue() + 1)) {
            return 0;
        }
        return disc > 0 && (b.signum() < 0 || c.signum() < 0) ? 1 : -1;
    }

    // ------------------------------------------------------------------ coincident faces

    /**
     * The CSG of a textbook: the children's crossings merged one at a time (ties by the child's
     * order) rather than all crossings at one t together, each child under its own composed
     * transform rather than the group's transform applied once. Test code only.
     */
    static final class TextbookCsg implements Shape {
        final Csg.Operation op;
        final List<Shape> children;

        TextbookCsg(Csg.Operation op, List<Shape> children) {
            this.op = op;
            this.children = children;
        }

        @Override
        public double intersect(Ray ray, double tMax, int primitive) {
            return first(ray, tMax)[0];
        }

        /** The first change of the combined state ahead: its t and the child that made it. */
        private double[] first(Ray ray, double tMax) {
            int n = children.size();
            List<double[]> lists = new ArrayList<>();
            boolean[] inside = new boolean[n];
            for (int i = 0; i < n; i++) {
                raytracer.geometry.Crossings c = new raytracer.geometry.Crossings();
                inside[i] = children.get(i).crossings(ray, c);
                double[] t = new double[c.size()];
                for (int k = 0; k < t.length; k++) {
                    t[k] = c.t(k);
                }
                lists.add(t);
            }
            int[] next = new int[n];
            boolean state = combine(inside);
            while (true) {
                int best = -1;
                for (int i = 0; i < n; i++) {
                    if (next[i] < lists.get(i).length && (best < 0 || lists.get(i)[next[i]] < lists.get(best)[next[best]])) {
                        best = i;
                    }
                }
                if (best < 0) {
                    return new double[] {Double.POSITIVE_INFINITY, -1};
                }
                double t = lists.get(best)[next[best]++];
                inside[best] = !inside[best];
                boolean now = combine(inside);
                if (now != state && t > 0) {
                    return new double[] {t < tMax ? t : Double.POSITIVE_INFINITY, best};
                }
                state = now;
            }
        }

        private boolean combine(boolean[] in) {
            boolean any = false, all = true, others = false;
            for (int i = 0; i < in.length; i++) {
                any |= in[i];
                all &= in[i];
                others |= i > 0 && in[i];
            }
            return op == Csg.Operation.UNION ? any : op == Csg.Operation.INTERSECTION ? all : in[0] && !others;
        }

        @Override
        public SurfacePoint surfaceAt(Ray ray, double t, int primitive) {
            int child = (int) first(ray, Double.POSITIVE_INFINITY)[1];
            SurfacePoint p = children.get(child).surfaceAt(ray, t, 0);
            return op == Csg.Operation.DIFFERENCE && child > 0
                    ? new SurfacePoint(p.point(), p.normal().negate(), p.magnitude()) : p;
        }

        @Override
        public raytracer.geometry.Aabb bounds(int primitive) {
            return raytracer.geometry.Aabb.UNBOUNDED;
        }
    }

    /** The group's transform of the pit scene: turned and moved, so that no coordinate stays simple. */
    static final Transform PIT_TURN = Transform.of(new Vec3(1, 1, 1), new Vec3(-35, 25, 10), new Vec3(0.3, -0.2, 0.1));

    /**
     * A box with a square pit cut into its top: the cube minus a box of the same top face, the
     * whole turned. The program: the group's transform once, the children in its frame (the pit's
     * top face is the cube's top face, the same number). The textbook: each child under its own
     * composed transform, crossings merged one at a time.
     */
    static Shape pit(boolean textbook) {
        Box cube = new Box(new Vec3(-1, -1, -1), new Vec3(1, 1, 1));
        Box hole = new Box(new Vec3(-0.5, -0.5, 0), new Vec3(0.5, 0.5, 1));
        if (!textbook) {
            return new Transformed(new Csg(Csg.Operation.DIFFERENCE, List.of(cube, hole)), PIT_TURN);
        }
        // The hole as a unit cube moved into place by its own transform, then the group's.
        Transform holeOwn = Transform.of(new Vec3(0.5, 0.5, 0.5), Vec3.ZERO, new Vec3(0, 0, 0.5));
        return new TextbookCsg(Csg.Operation.DIFFERENCE, List.of(new Transformed(cube, PIT_TURN),
                new Transformed(new Box(new Vec3(-1, -1, -1), new Vec3(1, 1, 1)), holeOwn.then(PIT_TURN))));
    }

    /** The pit seen from above and aside, lit from above: the scene of the pictures in docs/accuracy.md. */
    static Scene pitScene(boolean textbook) {
        Vec3 eye = PIT_TURN.point(new Vec3(0.6, -1.6, 4)), at = PIT_TURN.point(new Vec3(0, 0, 0.4));
        return new Scene(RenderSettings.DEFAULT.withSize(128, 128), new Camera(eye, at, PIT_TURN.direction(Vec3.Y), 36),
                Rgb.gray(0.25), Rgb.BLACK, List.of(new DirectionalLight(PIT_TURN.direction(new Vec3(0.3, -0.4, 1)),
                        Rgb.gray(0.75))), List.of(new SceneObject("difference", pit(textbook), HardScenes.WHITE)));
    }

    /** Rays straight down into the pit (in the group's frame), over its opening: what each first meets. */
    static int[] pitRays(Shape shape, boolean[] marks, int size) {
        int film = 0, floor = 0;
        for (int j = 0; j < size; j++) {
            for (int i = 0; i < size; i++) {
                double x = -0.49 + 0.98 * (i + 0.5) / size, y = 0.49 - 0.98 * (j + 0.5) / size;
                Vec3 o = PIT_TURN.point(new Vec3(x, y, 5)), d = PIT_TURN.direction(new Vec3(0, 0, -1)).normalized();
                double t = shape.intersect(new Ray(o, d), INF, 0);
                boolean onFilm = Math.abs(t - 4) < 1e-6, onFloor = Math.abs(t - 5) < 1e-6;
                film += onFilm ? 1 : 0;
                floor += onFloor ? 1 : 0;
                if (marks != null) {
                    marks[j * size + i] = !onFloor;
                }
            }
        }
        return new int[] {film, floor};
    }

    /**
     * Coincident faces: a box minus a box that shares its top face. The program sees the pit's
     * floor through the whole opening, no film across it; the textbook CSG shows a film of the
     * shared face wherever rounding made the two faces' t equal or put the cube's first.
     */
    @Test
    void coincidentFacesLeaveNoFilmThroughATransform() {
        int n = 64;
        int[] ours = pitRays(pit(false), null, n), textbook = pitRays(pit(true), null, n);
        assertEquals(0, ours[0], "film pixels, program");
        assertEquals(n * n, ours[1], "floor pixels, program");
        assertTrue(textbook[0] > n * n / 10, "film pixels, textbook: " + textbook[0]);
    }

    // ------------------------------------------------------------------ far from the origin

    static final Material FLOOR = new WhittedMaterial(new Rgb(0.8, 0.8, 0.75), 0.9, 0.1, 5);
    static final Material CHROME = new WhittedMaterial(new Rgb(0.9, 0.9, 0.95), 0.1, 0.85, 200);
    static final Material RED = new WhittedMaterial(new Rgb(0.9, 0.25, 0.2), 0.8, 0.2, 30);
    static final Material BLUE = new WhittedMaterial(new Rgb(0.2, 0.35, 0.9), 0.8, 0.3, 60);

    /** Every new shape, each under its own transform, then all moved by {@code by}. */
    static Scene objects(Vec3 by) {
        Transform move = Transform.translate(by);
        List<SceneObject> o = new ArrayList<>();
        o.add(new SceneObject("plane", new Plane(by, Vec3.Y), FLOOR));
        o.add(new SceneObject("box", Box.of(new Vec3(-0.5, 0, -0.5), new Vec3(0.5, 1, 0.5),
                Transform.rotateDegrees(new Vec3(0, 30, 0)).then(Transform.translate(new Vec3(-2, 0, -1))).then(move)), RED));
        o.add(new SceneObject("cylinder", Cylinder.of(new Vec3(0, 0, 0), new Vec3(0, 1.2, 0), 0.4, false,
                Transform.translate(new Vec3(-0.6, 0, 0.6)).then(move)), BLUE));
        o.add(new SceneObject("cone", Cone.of(new Vec3(0, 0, 0), 0.5, new Vec3(0, 1.4, 0), 0, false,
                Transform.translate(new Vec3(0.7, 0, 0.8)).then(move)), RED));
        o.add(new SceneObject("disc", Disc.of(Vec3.ZERO, Vec3.Z, 0.6, 0.2,
                Transform.of(new Vec3(1, 1, 1), new Vec3(0, -40, 0), new Vec3(2, 0.7, -1.2)).then(move)), BLUE));
        o.add(new SceneObject("torus", Transformed.of(new Torus(0.5, 0.15),
                Transform.of(new Vec3(1, 1, 1), new Vec3(70, 0, 20), new Vec3(1.6, 0.65, 0.4)).then(move)), CHROME));
        o.add(new SceneObject("sphere", Transformed.of(new Sphere(Vec3.ZERO, 1),
                Transform.of(new Vec3(0.9, 0.45, 0.6), new Vec3(0, 20, 0), new Vec3(0, 0.45, -1.4)).then(move)), CHROME));
        o.add(new SceneObject("difference", Transformed.of(new Csg(Csg.Operation.DIFFERENCE,
                List.of(new Box(new Vec3(-0.4, -0.4, -0.4), new Vec3(0.4, 0.4, 0.4)), new Sphere(Vec3.ZERO, 0.52))),
                Transform.of(new Vec3(1, 1, 1), new Vec3(0, 45, 0), new Vec3(-1.3, 0.4, 1.1)).then(move)), BLUE));
        Camera c = new Camera(new Vec3(2.5, 1.8, 6).plus(by), new Vec3(0, 0.5, -0.5).plus(by), Vec3.Y, 50);
        return new Scene(RenderSettings.DEFAULT.withSize(128, 96).withDepth(4), c, Rgb.gray(0.1),
                new Rgb(0.15, 0.2, 0.3), List.of(new DirectionalLight(new Vec3(-1, 0.002035, 0.6), new Rgb(0.9, 0.85, 0.7)),
                        new DirectionalLight(new Vec3(0.6, 1, 0.4), Rgb.gray(0.3))), o);
    }

    /**
     * The scene of every new shape (each with its own rotation and scale, so that each is seen
     * through a transform), translated by T (1, -1, 1): at least 99.9% of the pixels within 1/255
     * of the picture at the origin, up to 1e10; a light 89.9 degrees from the floor, mirrors,
     * depth 4, so that shadow and mirror rays leave every surface through its transform.
     */
    @ParameterizedTest(name = "translated by {0}")
    @CsvSource({"1e6", "16777216", "1e10"})
    void theSceneOfNewShapesFarFromTheOrigin(double t) {
        Image reference = Renders.project(objects(Vec3.ZERO));
        Image far = Renders.project(objects(new Vec3(t, -t, t)));
        double agreement = far.agreement(reference, 1);
        assertTrue(agreement >= 0.999, "agreement " + agreement);
    }
}
