package raytracer.render;

import java.util.List;
import java.util.stream.IntStream;
import raytracer.accel.Bvh;
import raytracer.geometry.Intersector;
import raytracer.geometry.Shape;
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
    final Material[] materials;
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
        this(scene, Bvh.orPlainList(scene.objects().stream().map(SceneObject::shape).toList()));
    }

    /** With a given intersector over {@code scene.objects()}'s shapes, in order. */
    public PreparedScene(Scene scene, Intersector world) {
        this.scene = scene;
        this.world = world;
        List<SceneObject> objects = scene.objects();
        this.shapes = objects.stream().map(SceneObject::shape).toArray(Shape[]::new);
        this.materials = objects.stream().map(SceneObject::material).toArray(Material[]::new);
        this.kinds = objects.stream().map(SceneObject::kind).toArray(String[]::new);
        List<? extends Light> all = scene.lights();
        this.lightIndex = IntStream.range(0, all.size()).filter(i -> !all.get(i).intensity().isBlack()).toArray();
        this.lights = IntStream.of(lightIndex).mapToObj(all::get).toArray(Light[]::new);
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
        cutoffWeight = ContributionCutoff.thresholds(scene.settings().cutoff(), depth, materials, ar, ag, ab, lightSum,
                bgr, bgg, bgb);
        settles = scene.settings().cutoff().automatic();
        cutBoundR = new double[depth];
        cutBoundG = new double[depth];
        cutBoundB = new double[depth];
        if (settles) {
            double[][] r = ContributionCutoff.channelBounds(depth, materials, new double[] {ar, ag, ab}, lightSum,
                    new double[] {bgr, bgg, bgb});
            for (int b = 0; b < depth; b++) {
                cutBoundR[b] = r[depth - b - 1][0];
                cutBoundG[b] = r[depth - b - 1][1];
                cutBoundB[b] = r[depth - b - 1][2];
            }
        }
        boolean transparent = false;
        for (Material m : materials) {
            transparent |= m.transparent();
        }
        transparentShadows = transparent;
        boolean anySeeded = false;
        for (Light l : lights) {
            anySeeded |= l.seeded();
        }
        seeded = anySeeded;
    }

    public Scene scene() {
        return scene;
    }

    public Intersector world() {
        return world;
    }
}
