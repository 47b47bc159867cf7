package raytracer.shading;

import java.util.Objects;
import raytracer.math.Rgb;
import raytracer.math.Vec3;

/**
 * A light of some extent: the parallelogram centred at {@code position} with edges {@code u} and
 * {@code v}, treated as {@code nu x nv} point lights, one per cell of a regular grid on it, each
 * with intensity {@code I / (nu nv)} (and the point light's {@link Attenuation}). Each sample has
 * its own {@code L}, {@code H} and shadow ray, so that shadows have a penumbra and highlights a
 * size.
 *
 * <p>Sample {@code s} is cell {@code (a, b) = (s mod nu, s div nu)}, at
 * {@code position + ((a + x) / nu - 1/2) u + ((b + y) / nv - 1/2) v} with {@code x = y = 1/2} (the
 * cell's centre). With {@code jitter}, {@code x} and {@code y} are instead drawn in [0, 1) from
 * the seed the integrator passes for the point being lit and the sample's index: the same point
 * always sees the same positions (the image does not depend on threads or on tiling), while
 * neighbouring points see different ones, which turns the banding of a regular grid into noise.
 *
 * <p>Immutable; safe to share between threads.
 */
public final class AreaLight implements Light {

    /** Largest number of cells along one edge. */
    public static final int MAX_SAMPLES = 64;

    private final Vec3 position, u, v;
    private final int nu, nv;
    private final Rgb intensity, cell;
    private final Attenuation attenuation;
    private final boolean jitter;
    /** Centres of the cells, sample by sample. */
    private final double[] cx, cy, cz;

    /**
     * @param position    the centre of the parallelogram
     * @param u           one edge
     * @param v           the other edge, not parallel to {@code u}
     * @param nu          cells along {@code u}, 1 to {@link #MAX_SAMPLES}
     * @param nv          cells along {@code v}, 1 to {@link #MAX_SAMPLES}
     * @param intensity   the whole light's {@code I}, each channel in [0, 1]
     * @param attenuation the fall-off with distance of each cell
     * @param jitter      whether samples move within their cells (see the class comment)
     */
    public AreaLight(Vec3 position, Vec3 u, Vec3 v, int nu, int nv, Rgb intensity, Attenuation attenuation,
                     boolean jitter) {
        if (position == null || !position.isFinite() || u == null || !u.isFinite() || v == null || !v.isFinite()) {
            throw new IllegalArgumentException("area light position, u and v must be finite");
        }
        if (u.isZero() || v.isZero()) {
            throw new IllegalArgumentException("area light edges u and v must not be zero");
        }
        if (!(u.normalized().cross(v.normalized()).length() > 1e-9)) {
            throw new IllegalArgumentException("area light edges u and v must not be parallel");
        }
        if (nu < 1 || nv < 1 || nu > MAX_SAMPLES || nv > MAX_SAMPLES) {
            throw new IllegalArgumentException("area light samples must lie in [1, " + MAX_SAMPLES + "]: " + nu
                    + " x " + nv);
        }
        if (intensity == null || !intensity.isUnit()) {
            throw new IllegalArgumentException("light intensity channels must lie in [0, 1]: " + intensity);
        }
        this.position = position;
        this.u = u;
        this.v = v;
        this.nu = nu;
        this.nv = nv;
        this.intensity = intensity;
        double n = (double) nu * nv;
        this.cell = new Rgb(intensity.r() / n, intensity.g() / n, intensity.b() / n);
        this.attenuation = Objects.requireNonNull(attenuation, "attenuation");
        this.jitter = jitter;
        int count = nu * nv;
        cx = new double[count];
        cy = new double[count];
        cz = new double[count];
        for (int s = 0; s < count; s++) {
            Vec3 p = at(s % nu, s / nu, 0.5, 0.5);
            cx[s] = p.x();
            cy[s] = p.y();
            cz[s] = p.z();
        }
    }

    /** The point {@code (x, y)} (each in [0, 1]) of cell {@code (a, b)}. */
    private Vec3 at(int a, int b, double x, double y) {
        double fu = (a + x) / nu - 0.5, fv = (b + y) / nv - 0.5;
        return new Vec3(position.x() + fu * u.x() + fv * v.x(), position.y() + fu * u.y() + fv * v.y(),
                position.z() + fu * u.z() + fv * v.z());
    }

    public Vec3 position() {
        return position;
    }

    public Vec3 u() {
        return u;
    }

    public Vec3 v() {
        return v;
    }

    public int nu() {
        return nu;
    }

    public int nv() {
        return nv;
    }

    public boolean jitter() {
        return jitter;
    }

    public Attenuation attenuation() {
        return attenuation;
    }

    @Override
    public Rgb intensity() {
        return intensity;
    }

    /** The intensity of one cell, {@code I / (nu nv)}. */
    public Rgb cellIntensity() {
        return cell;
    }

    @Override
    public int samples() {
        return nu * nv;
    }

    @Override
    public boolean seeded() {
        return jitter;
    }

    /** Where sample {@code s} is for a point whose seed is {@code seed}. */
    public Vec3 samplePosition(int s, long seed) {
        if (!jitter) {
            return new Vec3(cx[s], cy[s], cz[s]);
        }
        long h = mix(seed ^ (0x632BE59BD9B4E019L * (s + 1)));
        double x = (h >>> 11) * 0x1.0p-53;
        double y = (mix(h) >>> 11) * 0x1.0p-53;
        return at(s % nu, s / nu, x, y);
    }

    /** The finaliser of SplitMix64: a well-spread 64-bit hash. */
    private static long mix(long z) {
        z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
        return z ^ (z >>> 31);
    }

    @Override
    public boolean illuminate(double px, double py, double pz, int sample, long seed, LightSample out) {
        double lx, ly, lz;
        if (jitter) {
            Vec3 p = samplePosition(sample, seed);
            lx = p.x();
            ly = p.y();
            lz = p.z();
        } else {
            lx = cx[sample];
            ly = cy[sample];
            lz = cz[sample];
        }
        return PointLight.toward(lx, ly, lz, px, py, pz, cell, attenuation, out);
    }

    @Override
    public Rgb maxArriving() {
        // nu nv cells of I / (nu nv) each: the sum is I (to rounding, which the cutoff's margin covers).
        return intensity.times(attenuation.maxFactor());
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof AreaLight a && position.equals(a.position) && u.equals(a.u) && v.equals(a.v)
                && nu == a.nu && nv == a.nv && intensity.equals(a.intensity) && attenuation.equals(a.attenuation)
                && jitter == a.jitter;
    }

    @Override
    public int hashCode() {
        return Objects.hash(position, u, v, nu, nv, intensity, attenuation, jitter);
    }

    @Override
    public String toString() {
        return "AreaLight[position=" + position + ", u=" + u + ", v=" + v + ", samples=" + nu + "x" + nv
                + ", intensity=" + intensity + ", attenuation=" + attenuation + (jitter ? ", jitter" : "") + "]";
    }
}
