package raytracer.render;

import java.util.ArrayList;
import java.util.List;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.shading.Material;

/**
 * How the colour of one ray was made: every term of the reference formula, bounce by bounce, as
 * {@link Tracer#explain} computed it on the same code path as the render. Adding the terms up in
 * the tracer's order ({@link #sum()}) gives {@link #color()} exactly, bit for bit. Immutable.
 *
 * @param bounces the primary ray's hit first, then each mirror reflection in turn; the last one
 *                may be a miss (the ray left the scene and saw the background)
 * @param color   the colour the tracer returned for the ray (unclamped, linear)
 */
public record ShadingTrace(List<Bounce> bounces, Rgb color) {

    public ShadingTrace {
        bounces = List.copyOf(bounces);
    }

    /** Why a light did or did not add to a point. */
    public enum Visibility {
        /** {@code N.L > 0} and the shadow ray reached the light: the light adds its terms. */
        VISIBLE,
        /** {@code N.L > 0} but something lies between the point and the light. */
        SHADOWED,
        /** {@code N.L <= 0}: the light is behind the surface; no shadow ray is traced. */
        BEHIND,
        /**
         * A smooth mesh: {@code N.L > 0} for the interpolated normal, but the light is behind the
         * triangle's own face ({@code g.L <= 0}), so it counts as hidden.
         */
        BEHIND_FACE,
        /** The material is black or has {@code kd = ks = 0}: no light can add anything. */
        NO_RESPONSE
    }

    /** What follows a bounce. */
    public enum End {
        /** A reflected ray: the next bounce. */
        REFLECTED,
        /** No reflection: the path has made as many bounces as the depth allows. */
        DEPTH_BOUND,
        /** No reflection: {@code ks C} is black. */
        NOT_REFLECTIVE,
        /** No reflection: the path's weight fell below the contribution cutoff. */
        CUTOFF,
        /** The ray hit nothing. */
        MISSED
    }

    /**
     * One light's part at one hit point.
     *
     * @param light        index of the light in the scene's list
     * @param direction    {@code L_j}, unit, toward the light
     * @param intensity    {@code I_j}
     * @param visibility   whether the light counts
     * @param nDotL        {@code N.L_j}
     * @param nDotH        {@code N.H_j} (0 unless visible and {@code ks > 0})
     * @param diffuse      {@code kd (N.L_j) I_j C} (black unless visible)
     * @param specular     {@code ks (N.H_j)^n I_j C} (black unless visible)
     * @param contribution what the tracer added for this light: {@code (kd N.L_j + ks (N.H_j)^n) I_j C},
     *                     equal to {@code diffuse + specular} up to one rounding
     */
    public record LightTerm(int light, Vec3 direction, Rgb intensity, Visibility visibility, double nDotL,
                            double nDotH, Rgb diffuse, Rgb specular, Rgb contribution) {
    }

    /**
     * One ray of the path and what it found.
     *
     * @param level     0 for the primary ray, k for the k-th reflection
     * @param origin    where the ray starts
     * @param direction its unit direction
     * @param weight    the product of {@code ks C} of the surfaces before it: how much its colour
     *                  counts in the pixel ({@code 1} for the primary ray)
     * @param object    index of the object hit in the scene's list, or -1 for a miss
     * @param kind      the statement that made the object ({@code "sphere"}, ...), or null for a miss
     * @param t         distance along the ray to the hit (infinite for a miss)
     * @param point     the hit point (null for a miss)
     * @param normal    unit normal turned against the ray (null for a miss)
     * @param material  the object's material (null for a miss)
     * @param ambient   {@code kd I_a C}, or the background colour for a miss
     * @param lights    one term per light of non-zero intensity (empty for a miss)
     * @param local     what this hit adds before weighting: ambient plus the lights' contributions
     * @param end       what follows: a reflected ray (the next bounce), or why the path ends here
     */
    public record Bounce(int level, Vec3 origin, Vec3 direction, Rgb weight, int object, String kind, double t,
                         Vec3 point, Vec3 normal, Material material, Rgb ambient, List<LightTerm> lights,
                         Rgb local, End end) {

        public Bounce {
            lights = List.copyOf(lights);
        }

        public boolean missed() {
            return object < 0;
        }

        /** Whether a reflected ray follows (the next bounce). */
        public boolean reflected() {
            return end == End.REFLECTED;
        }

        /** What this bounce adds to the pixel: {@code weight * local}. */
        public Rgb contribution() {
            return new Rgb(weight.r() * local.r(), weight.g() * local.g(), weight.b() * local.b());
        }
    }

    /**
     * The terms added up in the order the tracer adds them: per bounce the ambient term, then each
     * visible light's contribution, the result weighted and added to the colour so far.
     */
    public Rgb sum() {
        double cr = 0, cg = 0, cb = 0;
        for (Bounce b : bounces) {
            double lr = b.ambient.r(), lg = b.ambient.g(), lb = b.ambient.b();
            for (LightTerm l : b.lights) {
                if (l.visibility == Visibility.VISIBLE) {
                    lr += l.contribution.r();
                    lg += l.contribution.g();
                    lb += l.contribution.b();
                }
            }
            cr += b.weight.r() * lr;
            cg += b.weight.g() * lg;
            cb += b.weight.b() * lb;
        }
        return new Rgb(cr, cg, cb);
    }

    /**
     * Collects the terms while {@link Tracer} traces one ray. Its methods take the tracer's own
     * values, so that nothing of the formula is computed twice. Not thread-safe (one per call).
     */
    static final class Recorder {

        private final PreparedScene scene;
        private final List<Bounce> bounces = new ArrayList<>();
        // the bounce being recorded
        private int level;
        private Vec3 origin, direction;
        private Rgb weight;
        private int object;
        private double t;
        private Vec3 point, normal;
        private Material material;
        private Rgb ambient;
        private final List<LightTerm> lights = new ArrayList<>();

        Recorder(PreparedScene scene) {
            this.scene = scene;
        }

        void ray(int level, raytracer.geometry.Ray ray, double wr, double wg, double wb) {
            this.level = level;
            this.origin = ray.origin();
            this.direction = ray.direction();
            this.weight = new Rgb(wr, wg, wb);
            this.lights.clear();
        }

        void miss(double r, double g, double b) {
            Rgb bg = new Rgb(r, g, b);
            bounces.add(new Bounce(level, origin, direction, weight, -1, null, Double.POSITIVE_INFINITY, null, null,
                    null, bg, List.of(), bg, End.MISSED));
        }

        void hit(int object, double t, Vec3 point, Vec3 normal, Material material, double ar, double ag, double ab) {
            this.object = object;
            this.t = t;
            this.point = point;
            this.normal = normal;
            this.material = material;
            this.ambient = new Rgb(ar, ag, ab);
        }

        /** Light {@code j} of the prepared scene adds nothing, for {@code why}. */
        void light(int j, Visibility why, double nl) {
            lights.add(new LightTerm(scene.lightIndex[j], lightDirection(j), lightIntensity(j), why, nl, 0,
                    Rgb.BLACK, Rgb.BLACK, Rgb.BLACK));
        }

        /**
         * Light {@code j} is visible; {@code diffuse} is {@code kd N.L}, {@code specular} is
         * {@code ks (N.H)^n}, {@code f} their sum as the tracer uses it.
         */
        void visible(int j, double nl, double nh, double diffuse, double specular, double f) {
            Rgb c = material.color();
            double ir = scene.lr[j], ig = scene.lg[j], ib = scene.lb[j];
            // the same products, in the same order, as the tracer's accumulation
            lights.add(new LightTerm(scene.lightIndex[j], lightDirection(j), lightIntensity(j), Visibility.VISIBLE,
                    nl, nh, new Rgb(diffuse * ir * c.r(), diffuse * ig * c.g(), diffuse * ib * c.b()),
                    new Rgb(specular * ir * c.r(), specular * ig * c.g(), specular * ib * c.b()),
                    new Rgb(f * ir * c.r(), f * ig * c.g(), f * ib * c.b())));
        }

        void endHit(double lr, double lg, double lb, End end) {
            bounces.add(new Bounce(level, origin, direction, weight, object, scene.kinds[object], t, point, normal,
                    material, ambient, lights, new Rgb(lr, lg, lb), end));
        }

        ShadingTrace result(double r, double g, double b) {
            return new ShadingTrace(bounces, new Rgb(r, g, b));
        }

        private Vec3 lightDirection(int j) {
            return new Vec3(scene.lx[j], scene.ly[j], scene.lz[j]);
        }

        private Rgb lightIntensity(int j) {
            return new Rgb(scene.lr[j], scene.lg[j], scene.lb[j]);
        }
    }
}
