package raytracer.render;

import java.util.ArrayList;
import java.util.List;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.shading.LightSample;
import raytracer.shading.Material;

/**
 * How the colour of one ray was made: the tree of rays that {@link Tracer#explain} followed, on
 * the same code path as the render, with every term of the formula at every hit. Adding the terms
 * up in the tracer's order ({@link #sum()}) gives {@link #color()} exactly, bit for bit. Immutable.
 *
 * @param bounces  the nodes of the tree in the order the tracer traced them: the primary ray's hit
 *                 first; each later node names its {@linkplain Bounce#parent() parent}. A node may be
 *                 a miss (its ray left the scene and saw the background). For the reference model
 *                 (no transparency) the tree is a path: the primary ray, then each mirror reflection
 * @param color    the colour the tracer returned for the ray (unclamped, linear)
 * @param settling what the tracer did after the cutoff to make the 8-bit value exact
 */
public record ShadingTrace(List<Bounce> bounces, Rgb color, Settling settling) {

    public ShadingTrace {
        bounces = List.copyOf(bounces);
    }

    public ShadingTrace(List<Bounce> bounces, Rgb color) {
        this(bounces, color, Settling.NONE);
    }

    /** What followed the first pass of the automatic cutoff. */
    public enum Settling {
        /** Nothing: the value was settled by the first pass (or the cutoff is not automatic). */
        NONE,
        /** Rays the cutoff skipped were traced after all (the nodes marked {@link Bounce#resumed()}). */
        RESUMED,
        /** The ray was traced again without any cutoff: the nodes are that trace's. */
        STRICT,
        /**
         * Rays the cutoff skipped were traced, but the settling budget ran out before the 8-bit
         * value was certain: the colour lies between the cutoff's and the model's.
         */
        UNSETTLED
    }

    /** Why a light sample did or did not add to a point. */
    public enum Visibility {
        /**
         * {@code N.L > 0} and the shadow ray reached the light, through transparent surfaces
         * only (see {@link LightTerm#transmittance()}): the light adds its terms.
         */
        VISIBLE,
        /** {@code N.L > 0} but something opaque lies between the point and the light. */
        SHADOWED,
        /** {@code N.L <= 0}: the light is behind the surface; no shadow ray is traced. */
        BEHIND,
        /**
         * A smooth mesh: {@code N.L > 0} for the interpolated normal, but the light is behind the
         * triangle's own face ({@code g.L <= 0}), so it counts as hidden.
         */
        BEHIND_FACE,
        /** The material is black or has no diffuse or specular response: no light can add anything. */
        NO_RESPONSE,
        /** The light sends nothing toward the point (outside a spot light's cone). */
        NOT_REACHED
    }

    /** What follows a node, for each of its two secondary rays. */
    public enum End {
        /** A reflected ray: a child node. */
        REFLECTED,
        /** A refracted ray: a child node. */
        REFRACTED,
        /** No secondary ray: the path has spawned as many as the depth allows. */
        DEPTH_BOUND,
        /** No reflected ray: its weight is black. */
        NOT_REFLECTIVE,
        /** No refracted ray: the material is opaque (or the weight is black). */
        NOT_TRANSPARENT,
        /**
         * No refracted ray: total internal reflection ({@code k < 0}); its weight is part of the
         * reflected ray's.
         */
        TOTAL_INTERNAL_REFLECTION,
        /** The ray's weight fell below the contribution cutoff: not traced (unless resumed later). */
        CUTOFF,
        /** The ray hit nothing. */
        MISSED
    }

    /** How a node's ray came about. */
    public enum Branch {
        PRIMARY, REFLECTION, REFRACTION
    }

    /**
     * One light sample's part at one hit point.
     *
     * @param light         index of the light in the scene's list
     * @param direction     {@code L}, unit, toward the light (null when not reached)
     * @param intensity     the intensity arriving before shadows: {@code I}, attenuated for a point
     *                      light, times the cone's factor for a spot, a cell's share for an area light
     * @param visibility    whether the sample counts
     * @param nDotL         {@code N.L}
     * @param nDotH         {@code N.H} (0 unless visible and the material has a specular lobe)
     * @param diffuse       {@code kd (N.L) I T C} (black unless visible)
     * @param specular      {@code ks (N.H)^n I T C} (black unless visible)
     * @param contribution  what the tracer added for this sample: {@code (kd N.L + ks (N.H)^n) I T C},
     *                      equal to {@code diffuse + specular} up to one rounding
     * @param sample        the sample of the light (0 for all but an area light)
     * @param distance      distance to the light (infinite for a directional light)
     * @param transmittance {@code T}: the product of {@code kt C} of the transparent surfaces the shadow
     *                      ray crossed (white when none)
     */
    public record LightTerm(int light, Vec3 direction, Rgb intensity, Visibility visibility, double nDotL,
                            double nDotH, Rgb diffuse, Rgb specular, Rgb contribution, int sample, double distance,
                            Rgb transmittance) {
    }

    /**
     * One node of the tree: a ray and what it found.
     *
     * @param level      0 for the primary ray, k for a ray after k secondary rays
     * @param origin     where the ray starts
     * @param direction  its unit direction
     * @param weight     the product of the factors along its path ({@code ks C} per reflection,
     *                   {@code kt C} per refraction): how much its colour counts in the pixel
     *                   ({@code 1} for the primary ray)
     * @param object     index of the object hit in the scene's list, or -1 for a miss
     * @param kind       the statement that made the object ({@code "sphere"}, ...), or null for a miss
     * @param t          distance along the ray to the hit (infinite for a miss)
     * @param point      the hit point (null for a miss)
     * @param normal     unit normal turned against the ray (null for a miss)
     * @param material   the object's material (null for a miss)
     * @param ambient    {@code kd I_a C}, or the background colour for a miss
     * @param lights     one term per sample of each light of non-zero intensity (empty for a miss)
     * @param local      what this hit adds before weighting: ambient plus the lights' contributions
     * @param end        what follows for the reflected ray
     * @param parent     index in {@link ShadingTrace#bounces()} of the node whose hit spawned this ray
     *                   (-1 for the primary ray)
     * @param branch     how the ray came about
     * @param reflection the factor of the reflected ray's weight ({@code ks C}; null when not computed)
     * @param refraction what follows for the refracted ray
     * @param refractionFactor the factor of the refracted ray's weight ({@code kt C}; null for an opaque material)
     * @param entering   whether the ray enters the object (its outward normal faces the ray)
     * @param eta        the ratio of indices {@code η} for the refraction (0 for an opaque material)
     * @param resumed    whether the ray was first skipped by the cutoff and traced afterwards, to settle
     *                   the pixel's 8-bit value
     */
    public record Bounce(int level, Vec3 origin, Vec3 direction, Rgb weight, int object, String kind, double t,
                         Vec3 point, Vec3 normal, Material material, Rgb ambient, List<LightTerm> lights,
                         Rgb local, End end, int parent, Branch branch, Rgb reflection, End refraction,
                         Rgb refractionFactor, boolean entering, double eta, boolean resumed) {

        public Bounce {
            lights = List.copyOf(lights);
        }

        public boolean missed() {
            return object < 0;
        }

        /** Whether a reflected ray follows (a child node). */
        public boolean reflected() {
            return end == End.REFLECTED;
        }

        /** Whether a refracted ray follows (a child node). */
        public boolean refracted() {
            return refraction == End.REFRACTED;
        }

        /** What this node adds to the pixel: {@code weight * local}. */
        public Rgb contribution() {
            return new Rgb(weight.r() * local.r(), weight.g() * local.g(), weight.b() * local.b());
        }
    }

    /**
     * The terms added up in the order the tracer adds them: node by node, the ambient term, then
     * each visible light sample's contribution, the result weighted and added to the colour so far.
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

    /** The children of node {@code i}, in the order they were traced. */
    public List<Integer> children(int i) {
        List<Integer> out = new ArrayList<>();
        for (int k = i + 1; k < bounces.size(); k++) {
            if (bounces.get(k).parent() == i) {
                out.add(k);
            }
        }
        return out;
    }

    /**
     * Collects the terms while {@link Tracer} traces one ray. Its methods take the tracer's own
     * values, so that nothing of the formula is computed twice. Not thread-safe (one per call).
     */
    static final class Recorder {

        private final PreparedScene scene;
        private final List<Bounce> bounces = new ArrayList<>();
        private Settling settling = Settling.NONE;
        // the node being recorded
        private int level, parent;
        private Branch branch;
        private Vec3 origin, direction;
        private Rgb weight;
        private int object;
        private double t;
        private Vec3 point, normal;
        private Material material;
        private boolean entering;
        private Rgb ambient;
        private final List<LightTerm> lights = new ArrayList<>();

        Recorder(PreparedScene scene) {
            this.scene = scene;
        }

        /** A node begins; returns the index it will have. */
        int ray(int level, int parent, byte via, raytracer.geometry.Ray ray, double wr, double wg, double wb) {
            this.level = level;
            this.parent = parent;
            this.branch = Branch.values()[via];
            this.origin = ray.origin();
            this.direction = ray.direction();
            this.weight = new Rgb(wr, wg, wb);
            this.lights.clear();
            return bounces.size();
        }

        void miss(double r, double g, double b) {
            Rgb bg = new Rgb(r, g, b);
            bounces.add(new Bounce(level, origin, direction, weight, -1, null, Double.POSITIVE_INFINITY, null, null,
                    null, bg, List.of(), bg, End.MISSED, parent, branch, null, End.MISSED, null, false, 0, resumed()));
        }

        void hit(int object, double t, Vec3 point, Vec3 normal, Material material, boolean entering, double ar,
                 double ag, double ab) {
            this.object = object;
            this.t = t;
            this.point = point;
            this.normal = normal;
            this.material = material;
            this.entering = entering;
            this.ambient = new Rgb(ar, ag, ab);
        }

        /** Sample {@code smp} of light {@code j} of the prepared scene adds nothing, for {@code why}. */
        void light(int j, int smp, LightSample l, Visibility why, double nl) {
            lights.add(new LightTerm(scene.lightIndex[j], new Vec3(l.dx, l.dy, l.dz), new Rgb(l.r, l.g, l.b), why, nl,
                    0, Rgb.BLACK, Rgb.BLACK, Rgb.BLACK, smp, l.distance, Rgb.WHITE));
        }

        /** Sample {@code smp} of light {@code j} sends nothing toward the point. */
        void unreached(int j, int smp) {
            lights.add(new LightTerm(scene.lightIndex[j], null, Rgb.BLACK, Visibility.NOT_REACHED, 0, 0, Rgb.BLACK,
                    Rgb.BLACK, Rgb.BLACK, smp, Double.NaN, Rgb.WHITE));
        }

        /** Light {@code j} cannot add anything to a material without response ({@code l} null: not reached). */
        void noResponse(int j, LightSample l, double nl) {
            if (l == null) {
                unreached(j, 0);
                lights.set(lights.size() - 1, withVisibility(lights.get(lights.size() - 1), Visibility.NO_RESPONSE));
            } else {
                light(j, 0, l, Visibility.NO_RESPONSE, nl);
            }
        }

        private static LightTerm withVisibility(LightTerm l, Visibility v) {
            return new LightTerm(l.light, l.direction, l.intensity, v, l.nDotL, l.nDotH, l.diffuse, l.specular,
                    l.contribution, l.sample, l.distance, l.transmittance);
        }

        /**
         * Sample {@code smp} of light {@code j} is visible: {@code (tr, tg, tb)} is what its shadow
         * ray kept, {@code (ir, ig, ib)} the intensity the tracer used (arriving times kept),
         * {@code diffuse} is {@code kd N.L}, {@code specular} is {@code ks (N.H)^n}, {@code f} their sum.
         */
        void visible(int j, int smp, LightSample l, double tr, double tg, double tb, double ir, double ig, double ib,
                     double nl, double nh, double diffuse, double specular, double f) {
            Rgb c = material.color();
            // the same products, in the same order, as the tracer's accumulation
            lights.add(new LightTerm(scene.lightIndex[j], new Vec3(l.dx, l.dy, l.dz), new Rgb(l.r, l.g, l.b),
                    Visibility.VISIBLE, nl, nh, new Rgb(diffuse * ir * c.r(), diffuse * ig * c.g(), diffuse * ib * c.b()),
                    new Rgb(specular * ir * c.r(), specular * ig * c.g(), specular * ib * c.b()),
                    new Rgb(f * ir * c.r(), f * ig * c.g(), f * ib * c.b()), smp, l.distance, new Rgb(tr, tg, tb)));
        }

        void endHit(double lr, double lg, double lb, End reflectionEnd, Rgb reflection, End refractionEnd,
                    Rgb refraction, double eta) {
            bounces.add(new Bounce(level, origin, direction, weight, object, scene.kinds[object], t, point, normal,
                    material, ambient, lights, new Rgb(lr, lg, lb), reflectionEnd, parent, branch, reflection,
                    refractionEnd, refraction, entering, eta, resumed()));
        }

        /** The nodes that follow trace rays the cutoff had skipped. */
        void resuming() {
            settling = Settling.RESUMED;
        }

        private boolean resumed() {
            return settling == Settling.RESUMED;
        }

        /** The settling budget ran out. */
        void unsettled() {
            settling = Settling.UNSETTLED;
        }

        /** Forgets everything: the ray is traced again without cutoff. */
        void restart() {
            bounces.clear();
            settling = Settling.STRICT;
        }

        ShadingTrace result(double r, double g, double b) {
            return new ShadingTrace(bounces, new Rgb(r, g, b), settling);
        }
    }
}
