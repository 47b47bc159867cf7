package raytracer.render;

import java.util.ArrayList;
import java.util.List;
import raytracer.accel.Bvh;
import raytracer.geometry.Composite;
import raytracer.geometry.Hit;
import raytracer.geometry.Intersector;
import raytracer.geometry.Ray;
import raytracer.geometry.Shape;
import raytracer.geometry.SurfacePoint;
import raytracer.math.Rgb;
import raytracer.scene.Scene;
import raytracer.scene.SceneObject;
import raytracer.shading.Light;
import raytracer.shading.Material;

/**
 * A scene turned into the flat arrays that the per-ray code reads: the intersector over all
 * shapes, the material of each shape by index, the lights that can contribute (lights of zero
 * intensity are dropped) and the thresholds of the contribution cutoff. The intersector is the
 * plain list for a handful of primitives and a {@link Bvh} beyond ({@link Bvh#orPlainList}).
 * Built once per render; immutable and shared by all workers.
 */
public final class PreparedScene {

    final Scene scene;
    final Intersector world;
    final Shape[] shapes;
    /** The composites among the shapes, by index (null for the others): their hits name a leaf. */
    final Composite[] composites;
    /** The material of each object (of its every leaf unless {@link #leafMaterials} says otherwise). */
    final Material[] materials;
    /** Per object, null, or the material of each leaf of its composite shape. */
    final Material[][] leafMaterials;
    /** The statement that made each shape ({@code "sphere"}, ...), for the pixel inspector. */
    final String[] kinds;
    /** The lights kept, and the index in {@code scene.lights()} of each. */
    final Light[] lights;
    final int[] lightIndex;
    final double ar, ag, ab;
    final double bgr, bgg, bgb;
    final int depth;
    /**
     * The contribution cutoff: a secondary ray spawned at level {@code b} is not traced when the
     * largest channel of its weight is below {@code cutoffWeight[b]} (all zeros when the cutoff is off).
     */
    final double[] cutoffWeight;
    /**
     * With the automatic cutoff, whether the tracer keeps what it cut so as to settle each pixel's
     * 8-bit value (see {@link Tracer}), and per level {@code b} and channel the bound
     * {@code R_(D-b-1)} of what a ray spawned there returns ({@link ContributionCutoff}).
     */
    final boolean settles;
    final double[] cutBoundR, cutBoundG, cutBoundB;
    /** Whether some material lets shadow rays through: then shadow rays walk through such surfaces. */
    final boolean transparentShadows;
    /** Whether some light draws its samples from a seed of the point lit ({@link Light#seeded()}). */
    final boolean seeded;

    public PreparedScene(Scene scene) {
        this(scene, Bvh.orPlainList(shapesOf(scene)));
    }

    private static List<Shape> shapesOf(Scene scene) {
        List<Shape> shapes = new ArrayList<>(scene.objects().size());
        for (SceneObject o : scene.objects()) {
            shapes.add(o.shape());
        }
        return shapes;
    }

    /** With a given intersector over {@code scene.objects()}'s shapes, in order. */
    public PreparedScene(Scene scene, Intersector world) {
        this.scene = scene;
        this.world = world;
        // Plain loops rather than streams: each lambda costs a fresh JVM a class made at run time,
        // and a short render is mostly a fresh JVM (docs/performance.md, "What a short process
        // spends on the JIT").
        List<SceneObject> objects = scene.objects();
        int n = objects.size();
        this.shapes = new Shape[n];
        this.composites = new Composite[n];
        this.materials = new Material[n];
        this.leafMaterials = new Material[n][];
        this.kinds = new String[n];
        for (int i = 0; i < n; i++) {
            SceneObject o = objects.get(i);
            shapes[i] = o.shape();
            composites[i] = o.shape() instanceof Composite c ? c : null;
            materials[i] = o.material();
            leafMaterials[i] = o.leafMaterials().isEmpty() ? null : o.leafMaterials().toArray(new Material[0]);
            kinds[i] = o.kind();
        }
        List<Material> every = new ArrayList<>(List.of(materials));
        for (SceneObject o : objects) {
            every.addAll(o.leafMaterials());
        }
        List<? extends Light> all = scene.lights();
        int lit = 0;
        for (Light l : all) {
            lit += l.intensity().isBlack() ? 0 : 1;
        }
        this.lightIndex = new int[lit];
        this.lights = new Light[lit];
        for (int i = 0, k = 0; i < all.size(); i++) {
            if (!all.get(i).intensity().isBlack()) {
                lightIndex[k] = i;
                lights[k++] = all.get(i);
            }
        }
        Rgb a = scene.ambient(), bg = scene.background();
        ar = a.r();
        ag = a.g();
        ab = a.b();
        bgr = bg.r();
        bgg = bg.g();
        bgb = bg.b();
        depth = scene.settings().depth();
        double[] lightSum = new double[3];
        for (Light l : lights) {
            Rgb m = l.maxArriving();
            lightSum[0] += m.r();
            lightSum[1] += m.g();
            lightSum[2] += m.b();
        }
        Material[] everyMaterial = every.toArray(new Material[0]);
        cutoffWeight = ContributionCutoff.thresholds(scene.settings().cutoff(), depth, everyMaterial, ar, ag, ab, lightSum,
                bgr, bgg, bgb);
        settles = scene.settings().cutoff().automatic();
        cutBoundR = new double[depth];
        cutBoundG = new double[depth];
        cutBoundB = new double[depth];
        if (settles) {
            double[][] r = ContributionCutoff.channelBounds(depth, everyMaterial, new double[] {ar, ag, ab}, lightSum,
                    new double[] {bgr, bgg, bgb});
            for (int b = 0; b < depth; b++) {
                cutBoundR[b] = r[depth - b - 1][0];
                cutBoundG[b] = r[depth - b - 1][1];
                cutBoundB[b] = r[depth - b - 1][2];
            }
        }
        boolean transparent = false;
        for (Material m : everyMaterial) {
            transparent |= m.transparent();
        }
        transparentShadows = transparent;
        boolean anySeeded = false;
        for (Light l : lights) {
            anySeeded |= l.seeded();
        }
        seeded = anySeeded;
    }

    /**
     * The surface at {@code hit} of a ray: through the leaf the hit names when the object is a
     * composite, without intersecting again.
     */
    public SurfacePoint surfaceAt(Ray ray, Hit hit) {
        Composite c = composites[hit.shape()];
        return c != null ? c.surfaceAt(ray, hit.t(), hit.leaf(), hit.primitive())
                : shapes[hit.shape()].surfaceAt(ray, hit.t(), hit.primitive());
    }

    /** The material at {@code hit}: of the leaf hit, for an object whose leaves have their own. */
    public Material material(Hit hit) {
        Material[] m = leafMaterials[hit.shape()];
        return m == null ? materials[hit.shape()] : m[hit.leaf()];
    }

    public Scene scene() {
        return scene;
    }

    public Intersector world() {
        return world;
    }
}
