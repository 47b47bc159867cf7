package raytracer.jmh;

import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OperationsPerInvocation;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import raytracer.geometry.Plane;
import raytracer.geometry.Ray;
import raytracer.geometry.Sphere;
import raytracer.geometry.Triangle;
import raytracer.geometry.TriangleMesh;
import raytracer.math.Vec3;

/**
 * The intersection kernels alone: one primitive against 1024 rays, about half of which hit.
 * Reported as nanoseconds per ray-primitive test.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@Fork(1)
@Warmup(iterations = 2, time = 1)
@Measurement(iterations = 3, time = 1)
public class KernelBenchmarks {

    static final int RAYS = 1024;

    Ray[] rays;
    Triangle triangle;
    TriangleMesh mesh;
    Sphere sphere;
    Plane plane;

    @Setup
    public void setup() {
        SplittableRandom r = new SplittableRandom(1);
        rays = new Ray[RAYS];
        for (int i = 0; i < RAYS; i++) {
            Vec3 o = new Vec3(r.nextDouble(-1, 1), r.nextDouble(-1, 1), 3);
            Vec3 target = new Vec3(r.nextDouble(-1.2, 1.2), r.nextDouble(-1.2, 1.2), 0);
            rays[i] = new Ray(o, target.minus(o).normalized());
        }
        Vec3 a = new Vec3(-1, -1, 0), b = new Vec3(1, -1, 0), c = new Vec3(0, 1.2, 0.1);
        triangle = new Triangle(a, b, c);
        mesh = TriangleMesh.adopt(new double[] {-1, -1, 0, 1, -1, 0, 0, 1.2, 0.1}, new int[] {0, 1, 2}, null, null);
        sphere = new Sphere(new Vec3(0, 0, 0), 0.8);
        plane = new Plane(new Vec3(0, 0, 0), new Vec3(0.1, 0.2, 1));
    }

    @Benchmark
    @OperationsPerInvocation(RAYS)
    public double triangle() {
        double s = 0;
        for (Ray ray : rays) {
            s += Math.min(1e9, triangle.intersect(ray, Double.POSITIVE_INFINITY, 0));
        }
        return s;
    }

    @Benchmark
    @OperationsPerInvocation(RAYS)
    public double meshTriangle() {
        double s = 0;
        for (Ray ray : rays) {
            s += Math.min(1e9, mesh.intersect(ray, Double.POSITIVE_INFINITY, 0));
        }
        return s;
    }

    @Benchmark
    @OperationsPerInvocation(RAYS)
    public double sphere() {
        double s = 0;
        for (Ray ray : rays) {
            s += Math.min(1e9, sphere.intersect(ray, Double.POSITIVE_INFINITY, 0));
        }
        return s;
    }

    @Benchmark
    @OperationsPerInvocation(RAYS)
    public double plane() {
        double s = 0;
        for (Ray ray : rays) {
            s += Math.min(1e9, plane.intersect(ray, Double.POSITIVE_INFINITY, 0));
        }
        return s;
    }
}
