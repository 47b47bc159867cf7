package raytracer.jmh;

import java.util.List;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OperationsPerInvocation;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import raytracer.accel.Bvh;
import raytracer.geometry.Hit;
import raytracer.geometry.Ray;
import raytracer.geometry.TriangleMesh;

/**
 * BVH traversal over a mesh: closest hits of the bench camera's primary rays (64 x 64 of them,
 * over the whole image), shadow rays from the hit points toward the light, and the build.
 * Traversal is reported in nanoseconds per ray, the build in milliseconds.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@Fork(1)
@Warmup(iterations = 2, time = 2)
@Measurement(iterations = 3, time = 2)
public class BvhBenchmarks {

    static final int SIDE = 64;
    static final int RAYS = SIDE * SIDE;

    @Param({"bunny", "million"})
    String mesh;

    TriangleMesh triangles;
    Bvh bvh;
    Ray[] primary;
    Ray[] shadow;

    @Setup(Level.Trial)
    public void setup() throws Exception {
        triangles = mesh.equals("bunny") ? Workloads.bunny() : Workloads.millionTriangles();
        bvh = Bvh.build(List.of(triangles));
        primary = Workloads.cameraRays(SIDE);
        shadow = new Ray[RAYS];
        double lx = -1 / Math.sqrt(7.25), ly = 2 / Math.sqrt(7.25), lz = 1.5 / Math.sqrt(7.25);
        for (int i = 0; i < RAYS; i++) {
            Ray r = primary[i];
            Hit h = bvh.closestHit(r, Double.POSITIVE_INFINITY);
            double t = h == null ? 0.3 : h.t() * (1 - 1e-9);
            shadow[i] = new Ray(r.ox + t * r.dx, r.oy + t * r.dy, r.oz + t * r.dz, lx, ly, lz);
        }
    }

    @Benchmark
    @OutputTimeUnit(TimeUnit.NANOSECONDS)
    @OperationsPerInvocation(RAYS)
    public int closestHit() {
        int hits = 0;
        for (Ray r : primary) {
            if (bvh.closestHit(r, Double.POSITIVE_INFINITY) != null) {
                hits++;
            }
        }
        return hits;
    }

    @Benchmark
    @OutputTimeUnit(TimeUnit.NANOSECONDS)
    @OperationsPerInvocation(RAYS)
    public int occluded() {
        int hits = 0;
        for (Ray r : shadow) {
            if (bvh.occluded(r, Double.POSITIVE_INFINITY)) {
                hits++;
            }
        }
        return hits;
    }

    @Benchmark
    @OutputTimeUnit(TimeUnit.MILLISECONDS)
    @Warmup(iterations = 2, time = 1)
    @Measurement(iterations = 3, time = 1)
    public Bvh build() {
        return Bvh.build(List.of(triangles));
    }
}
