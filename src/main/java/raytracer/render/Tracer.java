package raytracer.render;

import raytracer.geometry.Hit;
import raytracer.geometry.Ray;
import raytracer.geometry.RayOffset;
import raytracer.geometry.SurfacePoint;
import raytracer.math.Rgb;
import raytracer.math.Vec3;
import raytracer.shading.Light;
import raytracer.shading.LightSample;
import raytracer.shading.Material;
import raytracer.shading.Scatter;

/**
 * The Whitted integrator, and the one place in the code where the shading formula is written.
 * For a ray {@code r} of unit direction {@code d} whose first hit is object {@code o}, with
 * material colour {@code C} and unit normal {@code N} turned against the ray:
 *
 * <pre>
 *   C_r = a Ia C                                   ambient (a = kd for the model's material)
 *       + sum_j sum_s (diffuse_m(N.L_js)           diffuse and specular lobes of the material,
 *                      + specular_m(N.H_js)) I_js C   for each sample s of each light j that reaches
 *                                                  the point: kd N.L and ks (N.H)^n for the model's
 *       + w_refl C_refl(r, o)                      the mirror ray, direction d - 2 (d.N) N
 *       + w_refr C_refr(r, o)                      the refracted ray, direction η d + (η cos_i - sqrt(k)) N
 * </pre>
 *
 * <p>per RGB channel, with {@code H_js = normalize(L_js - d)}. A light sample is seen when
 * {@code N.L > 0} and its shadow ray, up to the light's distance, meets nothing opaque;
 * {@code I_js} is the intensity the light says arrives ({@link Light#illuminate}), times the
 * {@code kt C} of each transparent surface the shadow ray crosses. The weights {@code w} of the
 * secondary rays are the material's ({@link Material#scatter}: {@code ks C} and {@code kt C} for the
 * model's material). A ray that hits nothing sees the background (black by default). Nothing is
 * clamped here.
 *
 * <h2>The tree of rays</h2>
 * Each hit may spawn two rays, so a pixel's rays form a tree. It is walked depth first with an
 * explicit stack of pending rays, each carrying its own weight (the product of the factors along
 * its path) and its level (the number of secondary rays along its path): a ray at level
 * {@code depth} spawns none. The reflected subtree is traced before the refracted one. The stack
 * holds at most {@code depth + 2} rays, so even the deepest bound costs no Java stack.
 *
 * <p>Only work that can change the result is done: no shadow ray where {@code N.L <= 0} or the
 * material does not respond to light, no secondary ray of black weight. The contribution cutoff
 * (off, fixed or automatic: {@link ContributionCutoff}) also skips a ray whose weight is too small
 * to matter. When a scene has no transparent material, a shadow ray is one {@code occluded} query;
 * otherwise it is walked with {@code closestHit} from just beyond each transparent surface it
 * crosses (offset by {@link RayOffset}), multiplying its light by their {@code kt C}, until it
 * meets an opaque surface (shadow) or reaches the light.
 *
 * <h2>The automatic cutoff, exactly</h2>
 * With the automatic cutoff the tracer adds up, per channel, the bound of what each skipped ray
 * could have brought ({@code w R}, see {@link ContributionCutoff}). A pixel's exact value then lies
 * in {@code [v, v + lost]}. When that interval (widened by a margin for the rounding of the sums,
 * {@link #settled}) contains no 8-bit rounding boundary, the 8-bit value is the exact one. When it
 * does, the skipped rays are traced, with thresholds 256 times smaller at each round, until the
 * interval is clear of the boundary; only when it cannot be (nothing is skipped any more, and the
 * value lies within the margin of the boundary itself) is the pixel traced again from its camera
 * rays without cutoff. So the default render's 8-bit image is the model's, bit for bit, at nearly the
 * cost of the cutoff (docs/speed-vs-error.md).
 *
 * <p>Each trace also leaves a {@linkplain #pathKey() key} of what its tree met (the objects hit and
 * the light samples found in shadow), with which adaptive sampling tells edges from flat regions.
 *
 * <p>{@link #explain} runs the same code with a {@link ShadingTrace.Recorder} that notes each term
 * as it is computed (the pixel inspector shows them); on the render path the recorder is null and
 * each note costs one test of a local variable.
 *
 * <p>Smooth normals (meshes with vertex normals): {@code N} above is the interpolated shading
 * normal, turned to the side of the geometric normal {@code g} that faces the ray. Secondary rays
 * start on the side of the true surface they leave by (offset along {@code g} or {@code -g}); a
 * light that lies behind the triangle itself ({@code g.L <= 0}) counts as hidden even where
 * {@code N.L > 0}; a mirror direction about {@code N} that would enter the surface is replaced by
 * the one about {@code g}, and a refracted direction that would not enter it by the one about
 * {@code g}. Without smooth normals {@code N = g} and these rules change nothing.
 *
 * <p>Not thread-safe: each render worker owns one (it counts the rays it traces).
 */
public final class Tracer {

    /** How the ray that made a node of the tree came about. */
    static final byte PRIMARY = 0, REFLECTION = 1, REFRACTION = 2;

    private final PreparedScene s;
    /** Per light with a fixed direction, a ray from the world's origin along it, whose direction terms shadow rays copy. */
    private final Ray[] toLight;
    /** Per shape, {@code kt C} of its material: what a shadow ray crossing it keeps. */
    private final double[] passR, passG, passB;
    private final LightSample light = new LightSample();
    private final Scatter scatter = new Scatter();
    private long rays;
    /** Of {@link #rays}, those traced to settle pixels; the pixels left unsettled; where the pixel began. */
    private long settleRays, unsettledPixels, pixelStart;
    /** While settling, the value of {@link #rays} at which the budget is spent. */
    private long settleLimit = Long.MAX_VALUE;
    private long pathKey;
    private long key;
    /** Where the secondary rays of the current hit start, on the side of the ray and beyond the surface. */
    private final double[] origin = new double[3];
    private final double[] inside = new double[3];
    /** What a shadow ray kept of its light while crossing transparent surfaces. */
    private double passedR, passedG, passedB;

    /** The colour added up by {@link #run}. */
    private double cr, cg, cb;
    /** The rays still to trace. */
    private final Branches stack = new Branches();
    /** With the automatic cutoff: the rays skipped since {@link #beginPixel}, and the bound of what they could add. */
    private Branches skipped = new Branches(), resumed = new Branches();
    private double lostR, lostG, lostB;

    public Tracer(PreparedScene scene) {
        this.s = scene;
        this.toLight = new Ray[scene.lights.length];
        for (int j = 0; j < toLight.length; j++) {
            Light l = scene.lights[j];
            if (l.fixedDirection() && l.samples() == 1 && l.illuminate(0, 0, 0, 0, 0, light)) {
                toLight[j] = new Ray(0, 0, 0, light.dx, light.dy, light.dz);
            }
        }
        int n = scene.materials.length;
        passR = new double[n];
        passG = new double[n];
        passB = new double[n];
        for (int i = 0; i < n; i++) {
            Material m = scene.materials[i];
            if (m.transparent()) {
                Rgb t = m.transmittance();
                passR[i] = t.r();
                passG[i] = t.g();
                passB[i] = t.b();
            }
        }
    }

    /** Rays traced so far by this tracer: camera, shadow (each segment of a walk through glass) and secondary rays. */
    public long rays() {
        return rays;
    }

    /** Of {@link #rays()}, those traced after the first pass to settle pixels ({@link #settle}). */
    long settleRays() {
        return settleRays;
    }

    /** Pixels whose settling ran out of budget ({@link #settle}), whose 8-bit value may not be the model's. */
    public long unsettledPixels() {
        return unsettledPixels;
    }

    /**
     * A key of what the last {@link #trace} met: which object each ray of the tree hit (or that it
     * hit nothing) and which light samples were in shadow at each hit. Two samples with different
     * keys see different surfaces or shadows; equal keys (up to a rare hash collision) see the
     * same ones.
     */
    public long pathKey() {
        return pathKey;
    }

    private static long mix(long key, long value) {
        return (key ^ value) * 0x9E3779B97F4A7C15L;
    }

    /**
     * The colour seen along {@code ray}, written to {@code out[0..2]}: with the automatic cutoff,
     * settled so that its 8-bit value is the one without cutoff.
     */
    public void trace(Ray ray, double[] out) {
        trace(ray, out, null);
    }

    /**
     * The colour seen along {@code ray} with every term that made it: the same computation as
     * {@link #trace(Ray, double[])}, whose result it returns as {@link ShadingTrace#color()}.
     */
    public ShadingTrace explain(Ray ray) {
        ShadingTrace.Recorder recorder = new ShadingTrace.Recorder(s);
        double[] out = new double[3];
        trace(ray, out, recorder);
        return recorder.result(out[0], out[1], out[2]);
    }

    private void trace(Ray ray, double[] out, ShadingTrace.Recorder rec) {
        beginPixel();
        traceSample(ray, out, rec);
        if (s.settles && settle(out, 1, rec) == STRICT) {
            if (rec != null) {
                rec.restart();
            }
            traceStrict(ray, out, rec);
        }
    }

    /** Starts a pixel: forgets the rays skipped so far. */
    void beginPixel() {
        skipped.clear();
        lostR = lostG = lostB = 0;
        pixelStart = rays;
    }

    /** Whether pixels must be settled after their samples ({@link #settle}): the automatic cutoff. */
    boolean settles() {
        return s.settles;
    }

    /**
     * One camera sample with the cutoff, into {@code out[0..2]}; the rays it skips are kept for
     * {@link #settle} until the next {@link #beginPixel}.
     */
    void traceSample(Ray ray, double[] out, ShadingTrace.Recorder rec) {
        traceTree(ray, 1, out, rec);
    }

    /** One camera sample without any cutoff: the model's value. */
    void traceStrict(Ray ray, double[] out, ShadingTrace.Recorder rec) {
        traceTree(ray, 0, out, rec);
    }

    /** The tree of rays of one camera sample, with the cutoff's thresholds times {@code scale} (see {@link #run}). */
    private void traceTree(Ray ray, double scale, double[] out, ShadingTrace.Recorder rec) {
        key = 1;
        cr = cg = cb = 0;
        stack.push(ray, 1, 1, 1, 0, -1, PRIMARY);
        run(scale, rec);
        out[0] = cr;
        out[1] = cg;
        out[2] = cb;
        pathKey = key;
    }

    /** What {@link #settle} reached. */
    static final int SETTLED = 0, STRICT = 1, UNSETTLED = 2;

    /**
     * How many times the rays of a pixel's first pass {@link #settle} may trace at most, besides
     * {@link #SETTLE_FLOOR} rays. Enough for every pixel of ordinary scenes, whose first pass skips
     * little (ExactCutoffTest); a tree whose skipped rays carry much of the light (deep, lossless
     * glass, where the strict tree is exponential in the depth) stops there, so that the render
     * stays within about five times the cost of the cutoff alone.
     */
    static final int SETTLE_BUDGET = 4;
    /** Rays that {@link #settle} may trace for any pixel, however cheap its first pass. */
    static final int SETTLE_FLOOR = 4096;

    /**
     * Settles a pixel whose samples were traced with {@link #traceSample} since
     * {@link #beginPixel}: {@code out[0..2]} holds their mean, {@code inv} is one over their
     * number. Traces the skipped rays, each round with thresholds 256 times smaller than the
     * last, adding {@code inv} times what they bring to {@code out}, until no 8-bit rounding
     * boundary lies within what is still skipped, or {@link #SETTLE_BUDGET} times the pixel's rays
     * (and {@link #SETTLE_FLOOR} more) have been traced.
     *
     * @return {@link #SETTLED}: {@code out} has the 8-bit value of the strict model;
     *         {@link #STRICT}: it lies within rounding of a boundary, the pixel must be traced again
     *         without cutoff; {@link #UNSETTLED}: the budget ran out, {@code out} lies between the
     *         first pass and the strict value
     */
    int settle(double[] out, double inv, ShadingTrace.Recorder rec) {
        if (skipped.size == 0) {
            return SETTLED; // nothing was skipped: the first pass is the strict computation itself
        }
        long before = rays;
        settleLimit = rays + SETTLE_BUDGET * (rays - pixelStart) + SETTLE_FLOOR;
        int result = settleRounds(out, inv, rec);
        settleLimit = Long.MAX_VALUE;
        settleRays += rays - before;
        unsettledPixels += result == UNSETTLED ? 1 : 0;
        if (result == UNSETTLED && rec != null) {
            rec.unsettled();
        }
        return result;
    }

    private int settleRounds(double[] out, double inv, ShadingTrace.Recorder rec) {
        double scale = 1;
        while (true) {
            if (settled(out[0], lostR * inv) && settled(out[1], lostG * inv) && settled(out[2], lostB * inv)) {
                return SETTLED;
            }
            if (skipped.size == 0) {
                return STRICT;
            }
            if (rays >= settleLimit) {
                return UNSETTLED;
            }
            scale = scale > 0x1p-900 ? scale / 256 : 0;
            Branches todo = skipped;
            skipped = resumed;
            resumed = todo;
            skipped.clear();
            lostR = lostG = lostB = 0;
            if (rec != null) {
                rec.resuming();
            }
            // Added to the running value in the tracer's order, so that a breakdown sums to it exactly.
            boolean direct = inv == 1;
            cr = direct ? out[0] : 0;
            cg = direct ? out[1] : 0;
            cb = direct ? out[2] : 0;
            boolean exhausted = false;
            for (int i = 0; i < todo.size && !exhausted; i++) {
                stack.push(todo, i);
                exhausted = !run(scale, rec);
            }
            if (direct) {
                out[0] = cr;
                out[1] = cg;
                out[2] = cb;
            } else {
                out[0] += cr * inv;
                out[1] += cg * inv;
                out[2] += cb * inv;
            }
            if (exhausted) {
                return UNSETTLED;
            }
        }
    }

    /**
     * Whether every value in {@code [v, v + lost]}, widened on both sides by a margin far above
     * the rounding error of the sums that made {@code v} ({@code 1e-9} relative: the terms are
     * non-negative, and a sum of {@code n} of them is off by at most {@code n u} of its value), has
     * the same 8-bit value as {@code v}.
     */
    static boolean settled(double v, double lost) {
        double margin = 1e-9 * (1 + Math.abs(v) + lost);
        return Framebuffer.toByte(v - margin) == Framebuffer.toByte(v + lost + margin);
    }

    /**
     * Traces the rays of the stack and all they spawn, adding their colour to {@code cr, cg, cb}.
     *
     * @param scale the factor of the cutoff's thresholds (1: the scene's; 0: no cutoff)
     * @return false when it stopped because the settling budget was spent
     */
    private boolean run(double scale, ShadingTrace.Recorder rec) {
        Branches st = stack;
        while (st.size > 0) {
            if (rays >= settleLimit) {
                st.clear(); // the settling budget is spent
                return false;
            }
            int i = --st.size;
            Ray ray = st.ray[i];
            st.ray[i] = null;
            shade(ray, st.w[3 * i], st.w[3 * i + 1], st.w[3 * i + 2], st.level[i], st.parent[i], st.kind[i], scale, rec);
        }
        return true;
    }

    /** One node of the tree: the ray's hit, its local terms, and the secondary rays it pushes. */
    private void shade(Ray ray, double wr, double wg, double wb, int level, int parent, byte via, double scale,
                       ShadingTrace.Recorder rec) {
        rays++;
        int node = -1;
        if (rec != null) {
            node = rec.ray(level, parent, via, ray, wr, wg, wb);
        }
        Hit hit = s.world.closestHit(ray, Double.POSITIVE_INFINITY);
        key = mix(key, hit == null ? 0 : hit.shape() + 1L);
        if (hit == null) {
            cr += wr * s.bgr;
            cg += wg * s.bgg;
            cb += wb * s.bgb;
            if (rec != null) {
                rec.miss(s.bgr, s.bgg, s.bgb);
            }
            return;
        }
        Material m = s.material(hit);
        SurfacePoint sp = s.surfaceAt(ray, hit);
        double dx = ray.dx, dy = ray.dy, dz = ray.dz;
        Vec3 gn = sp.normal();
        double nx = gn.x(), ny = gn.y(), nz = gn.z();
        double nd = nx * dx + ny * dy + nz * dz;
        // The geometric normal is outward: the ray enters the object where it faces the ray.
        boolean entering = !(nd > 0);
        if (nd > 0) { // orient N against the ray
            nx = -nx;
            ny = -ny;
            nz = -nz;
            nd = -nd;
        }
        // g: the geometric normal turned against the ray; secondary rays leave by its side.
        double gx = nx, gy = ny, gz = nz, gd = nd;
        boolean smooth = sp.isSmooth();
        if (smooth) {
            // N becomes the interpolated shading normal, turned to the side of g.
            Vec3 sn = sp.shadingNormal();
            double sgn = sn.x() * gx + sn.y() * gy + sn.z() * gz < 0 ? -1 : 1;
            nx = sgn * sn.x();
            ny = sgn * sn.y();
            nz = sgn * sn.z();
            nd = nx * dx + ny * dy + nz * dz;
        }
        Rgb color = m.color();
        double kr = color.r(), kg = color.g(), kb = color.b();
        double ka = m.ambientFactor();

        // kd Ia C
        double lr = ka * s.ar * kr, lg = ka * s.ag * kg, lb = ka * s.ab * kb;
        if (rec != null) {
            rec.hit(hit.shape(), hit.t(), sp.point(), new Vec3(nx, ny, nz), m, entering, lr, lg, lb);
        }

        // Where secondary rays start (the point offset along g), computed once if needed.
        boolean haveOrigin = false;
        Light[] lights = s.lights;
        if (m.respondsToLight()) {
            Vec3 p = sp.point();
            double px = p.x(), py = p.y(), pz = p.z();
            long seed = s.seeded ? pointSeed(px, py, pz) : 0;
            boolean specular = m.hasSpecular();
            for (int j = 0; j < lights.length; j++) {
                Light lj = lights[j];
                int samples = lj.samples();
                for (int smp = 0; smp < samples; smp++) {
                    if (!lj.illuminate(px, py, pz, smp, seed, light)) {
                        if (rec != null) {
                            rec.unreached(j, smp);
                        }
                        continue; // no light arrives from this sample (outside a spot's cone)
                    }
                    double ljx = light.dx, ljy = light.dy, ljz = light.dz;
                    double nl = nx * ljx + ny * ljy + nz * ljz;
                    if (!(nl > 0)) {
                        if (rec != null) {
                            rec.light(j, smp, light, ShadingTrace.Visibility.BEHIND, nl);
                        }
                        continue; // the light is behind the surface: no shadow ray
                    }
                    if (smooth && !(gx * ljx + gy * ljy + gz * ljz > 0)) {
                        // Lit by the shading normal, but behind the triangle itself: a shadow
                        // ray from here would start inside the surface and hit the mesh at once.
                        if (rec != null) {
                            rec.light(j, smp, light, ShadingTrace.Visibility.BEHIND_FACE, nl);
                        }
                        continue;
                    }
                    if (!haveOrigin) {
                        offsetOrigin(sp, gx, gy, gz);
                        haveOrigin = true;
                    }
                    rays++;
                    Ray shadow = toLight[j] != null ? new Ray(origin[0], origin[1], origin[2], toLight[j])
                            : new Ray(origin[0], origin[1], origin[2], ljx, ljy, ljz);
                    double ir = light.r, ig = light.g, ib = light.b;
                    if (!s.transparentShadows) {
                        if (s.world.occluded(shadow, light.distance)) {
                            key = mix(key, shadowKey(j, smp));
                            if (rec != null) {
                                rec.light(j, smp, light, ShadingTrace.Visibility.SHADOWED, nl);
                            }
                            continue;
                        }
                    } else {
                        if (!transmitted(shadow, light.distance)) {
                            key = mix(key, shadowKey(j, smp));
                            if (rec != null) {
                                rec.light(j, smp, light, ShadingTrace.Visibility.SHADOWED, nl);
                            }
                            continue;
                        }
                        if (passedR != 1 || passedG != 1 || passedB != 1) {
                            key = mix(key, ~shadowKey(j, smp));
                        }
                        ir *= passedR;
                        ig *= passedG;
                        ib *= passedB;
                    }
                    // kd (N.L) I C
                    double diffuse = m.diffuse(nl);
                    // ks (N.H)^n I C with H = normalize(L - d)
                    double spec = 0, nh = 0;
                    if (specular) {
                        double hx = ljx - dx, hy = ljy - dy, hz = ljz - dz;
                        double hl = Math.sqrt(hx * hx + hy * hy + hz * hz);
                        nh = (nx * hx + ny * hy + nz * hz) / hl;
                        spec = m.specular(nh);
                    }
                    double f = diffuse + spec;
                    lr += f * ir * kr;
                    lg += f * ig * kg;
                    lb += f * ib * kb;
                    if (rec != null) {
                        rec.visible(j, smp, light, s.transparentShadows ? passedR : 1, s.transparentShadows ? passedG : 1,
                                s.transparentShadows ? passedB : 1, ir, ig, ib, nl, nh, diffuse, spec, f);
                    }
                }
            }
        } else if (rec != null) {
            Vec3 p = sp.point();
            for (int j = 0; j < lights.length; j++) {
                boolean reached = lights[j].illuminate(p.x(), p.y(), p.z(), 0, 0, light);
                rec.noResponse(j, reached ? light : null, reached ? nx * light.dx + ny * light.dy + nz * light.dz : 0);
            }
        }
        cr += wr * lr;
        cg += wg * lg;
        cb += wb * lb;

        // The secondary rays: only while the bound allows and their weight is not black.
        if (level >= s.depth || !m.reflects()) {
            if (rec != null) {
                ShadingTrace.End end = level >= s.depth ? ShadingTrace.End.DEPTH_BOUND : ShadingTrace.End.NOT_REFLECTIVE;
                rec.endHit(lr, lg, lb, end, null, m.transparent() && level >= s.depth ? end
                        : ShadingTrace.End.NOT_TRANSPARENT, null, 0);
            }
            return;
        }
        // cos_i = -d.N; where a smooth normal turns away from the ray, the geometric one serves.
        double cosI = -nd;
        boolean aboutG = smooth && !(cosI > 0);
        if (aboutG) {
            cosI = -gd;
        }
        m.scatter(cosI, entering, scatter);
        double threshold = s.cutoffWeight[level] * scale;
        if (!haveOrigin) {
            offsetOrigin(sp, gx, gy, gz);
        }

        // w_refr C_refr, pushed first so that the reflected subtree is traced first
        ShadingTrace.End refraction = ShadingTrace.End.NOT_TRANSPARENT;
        double tr = wr * scatter.refractR, tg = wg * scatter.refractG, tb = wb * scatter.refractB;
        if (m.transparent()) {
            if (scatter.totalInternalReflection) {
                refraction = ShadingTrace.End.TOTAL_INTERNAL_REFLECTION;
            } else if (tr == 0 && tg == 0 && tb == 0) {
                refraction = ShadingTrace.End.NOT_TRANSPARENT;
            } else {
                double eta = scatter.eta, cosT = scatter.cosT;
                double ux = aboutG ? gx : nx, uy = aboutG ? gy : ny, uz = aboutG ? gz : nz;
                double c = eta * cosI - cosT;
                double tx = eta * dx + c * ux, ty = eta * dy + c * uy, tz = eta * dz + c * uz;
                if (smooth && !aboutG && !(tx * gx + ty * gy + tz * gz < 0)) {
                    // The refracted direction about the shading normal does not enter the surface:
                    // refract about the geometric normal instead.
                    double cg2 = -gd, k = 1 - eta * eta * (1 - cg2 * cg2);
                    double cgt = eta * cg2 - Math.sqrt(Math.max(k, 0));
                    tx = eta * dx + cgt * gx;
                    ty = eta * dy + cgt * gy;
                    tz = eta * dz + cgt * gz;
                }
                boolean cut = Math.max(tr, Math.max(tg, tb)) < threshold;
                refraction = cut ? ShadingTrace.End.CUTOFF : ShadingTrace.End.REFRACTED;
                if (!cut || s.settles) {
                    double eps = RayOffset.distance(sp);
                    Vec3 p = sp.point();
                    inside[0] = p.x() - eps * gx;
                    inside[1] = p.y() - eps * gy;
                    inside[2] = p.z() - eps * gz;
                    double tl = Math.sqrt(tx * tx + ty * ty + tz * tz);
                    Ray refracted = new Ray(inside[0], inside[1], inside[2], tx / tl, ty / tl, tz / tl);
                    if (cut) {
                        skip(refracted, tr, tg, tb, level, node, REFRACTION);
                    } else {
                        stack.push(refracted, tr, tg, tb, level + 1, node, REFRACTION);
                    }
                }
            }
        }

        // w_refl C_refl
        ShadingTrace.End reflection;
        double rr = wr * scatter.reflectR, rg = wg * scatter.reflectG, rb = wb * scatter.reflectB;
        if (scatter.reflectR == 0 && scatter.reflectG == 0 && scatter.reflectB == 0) {
            reflection = ShadingTrace.End.NOT_REFLECTIVE;
        } else {
            // Contribution cutoff: what the subtree could add is at most this weight times a bound
            // on the colour a ray returns; below the threshold it cannot matter.
            boolean cut = Math.max(rr, Math.max(rg, rb)) < threshold;
            reflection = cut ? ShadingTrace.End.CUTOFF : ShadingTrace.End.REFLECTED;
            if (!cut || s.settles) {
                double rx = dx - 2 * nd * nx, ry = dy - 2 * nd * ny, rz = dz - 2 * nd * nz;
                if (smooth && !(rx * gx + ry * gy + rz * gz > 0)) {
                    // The mirror direction about the shading normal points into the surface: reflect
                    // about the geometric normal instead, so that the ray leaves on the side it came from.
                    rx = dx - 2 * gd * gx;
                    ry = dy - 2 * gd * gy;
                    rz = dz - 2 * gd * gz;
                }
                double rl = Math.sqrt(rx * rx + ry * ry + rz * rz);
                Ray reflected = new Ray(origin[0], origin[1], origin[2], rx / rl, ry / rl, rz / rl);
                if (cut) {
                    skip(reflected, rr, rg, rb, level, node, REFLECTION);
                } else {
                    stack.push(reflected, rr, rg, rb, level + 1, node, REFLECTION);
                }
            }
        }
        if (rec != null) {
            rec.endHit(lr, lg, lb, reflection, new Rgb(scatter.reflectR, scatter.reflectG, scatter.reflectB), refraction,
                    m.transparent() ? new Rgb(scatter.refractR, scatter.refractG, scatter.refractB) : null,
                    m.transparent() ? scatter.eta : 0);
        }
    }

    /**
     * Keeps a ray that the automatic cutoff does not trace, spawned at {@code level}, and adds the
     * bound of what it could bring to what the pixel has lost.
     */
    private void skip(Ray ray, double wr, double wg, double wb, int level, int parent, byte via) {
        if (wr == 0 && wg == 0 && wb == 0) {
            return; // it would add exactly nothing
        }
        lostR += wr * s.cutBoundR[level];
        lostG += wg * s.cutBoundG[level];
        lostB += wb * s.cutBoundB[level];
        skipped.push(ray, wr, wg, wb, level + 1, parent, via);
    }

    /**
     * Walks a shadow ray through transparent surfaces up to {@code tMax}: false when it meets an
     * opaque one (or what it carries turns black); else true, with what it kept of its light in
     * {@link #passedR}, {@link #passedG}, {@link #passedB}.
     */
    private boolean transmitted(Ray ray, double tMax) {
        double pr = 1, pg = 1, pb = 1;
        double remaining = tMax;
        while (true) {
            Hit h = s.world.closestHit(ray, remaining);
            if (h == null) {
                break;
            }
            int k = h.shape();
            Material[] leaves = s.leafMaterials[k];
            if (leaves == null) {
                pr *= passR[k];
                pg *= passG[k];
                pb *= passB[k];
            } else { // a composite whose leaves have their own materials
                Material lm = leaves[h.leaf()];
                Rgb t = lm.transparent() ? lm.transmittance() : Rgb.BLACK;
                pr *= t.r();
                pg *= t.g();
                pb *= t.b();
            }
            if (pr == 0 && pg == 0 && pb == 0) {
                return false; // opaque (kt C black), or all its light absorbed
            }
            // Go on from just beyond the surface: the hit point pushed to the far side along its normal.
            SurfacePoint hp = s.surfaceAt(ray, h);
            Vec3 n = hp.normal();
            double side = n.x() * ray.dx + n.y() * ray.dy + n.z() * ray.dz > 0 ? 1 : -1;
            double eps = side * RayOffset.distance(hp);
            Vec3 p = hp.point();
            remaining -= h.t();
            rays++;
            ray = new Ray(p.x() + eps * n.x(), p.y() + eps * n.y(), p.z() + eps * n.z(), ray);
        }
        passedR = pr;
        passedG = pg;
        passedB = pb;
        return true;
    }

    /** The key of sample {@code smp} of light {@code j} in shadow ({@code -1 - j} for a light's only sample). */
    private static long shadowKey(int j, int smp) {
        return -1L - j - ((long) smp << 32);
    }

    /** A seed fixed for a point, for lights whose samples move (a jittered area light). */
    private static long pointSeed(double x, double y, double z) {
        long h = Double.doubleToRawLongBits(x) * 0x9E3779B97F4A7C15L;
        h = (h ^ Double.doubleToRawLongBits(y)) * 0xC2B2AE3D27D4EB4FL;
        return (h ^ Double.doubleToRawLongBits(z)) * 0x165667B19E3779F9L;
    }

    /**
     * Sets {@link #origin} to the hit point pushed along {@code g} (the geometric normal turned
     * to the side the secondary rays leave by) by {@link RayOffset#distance}: the same point as
     * {@link RayOffset#origin}, without allocating it.
     */
    private void offsetOrigin(SurfacePoint sp, double gx, double gy, double gz) {
        double eps = RayOffset.distance(sp);
        Vec3 p = sp.point();
        origin[0] = p.x() + eps * gx;
        origin[1] = p.y() + eps * gy;
        origin[2] = p.z() + eps * gz;
    }

    /** A growable list of rays to trace, each with its weight, level, parent node and kind. Not thread-safe. */
    private static final class Branches {
        Ray[] ray = new Ray[8];
        double[] w = new double[24];
        int[] level = new int[8];
        int[] parent = new int[8];
        byte[] kind = new byte[8];
        int size;

        void push(Ray r, double wr, double wg, double wb, int lv, int par, byte via) {
            if (size == ray.length) {
                int n = 2 * size;
                ray = java.util.Arrays.copyOf(ray, n);
                w = java.util.Arrays.copyOf(w, 3 * n);
                level = java.util.Arrays.copyOf(level, n);
                parent = java.util.Arrays.copyOf(parent, n);
                kind = java.util.Arrays.copyOf(kind, n);
            }
            ray[size] = r;
            w[3 * size] = wr;
            w[3 * size + 1] = wg;
            w[3 * size + 2] = wb;
            level[size] = lv;
            parent[size] = par;
            kind[size] = via;
            size++;
        }

        /** Pushes entry {@code i} of {@code from}. */
        void push(Branches from, int i) {
            push(from.ray[i], from.w[3 * i], from.w[3 * i + 1], from.w[3 * i + 2], from.level[i], from.parent[i],
                    from.kind[i]);
        }

        void clear() {
            java.util.Arrays.fill(ray, 0, size, null);
            size = 0;
        }
    }
}
