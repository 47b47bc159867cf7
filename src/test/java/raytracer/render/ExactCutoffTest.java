package raytracer.render;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import raytracer.geometry.Ray;
import raytracer.scene.Cutoff;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;

/**
 * The default render, with the automatic cutoff, has the 8-bit image of the model without cutoff,
 * bit for bit, while it still saves rays; and without the settling of {@link Tracer#settle}, the
 * first pass alone would not.
 */
class ExactCutoffTest {

    @Test
    void theDefaultRenderIsTheStrictModelIn8BitsOnRandomScenes() {
        long raysAuto = 0, raysOff = 0, firstPassWrong = 0, scenesWrong = 0, unsettled = 0;
        for (long seed = 0; seed < 36; seed++) {
            Scene scene = RandomScenes.scene(seed, 48, 36, seed % 3 == 0);
            RenderSettings rs = scene.settings().withSamples(seed % 4 == 1 ? 2 : 1);
            scene = scene.withSettings(rs);
            RenderJob.Result auto = Renderer.render(scene.withSettings(rs.withCutoff(Cutoff.AUTO)), 2);
            RenderJob.Result off = Renderer.render(scene.withSettings(rs.withCutoff(Cutoff.OFF)), 2);
            raysAuto += auto.stats().rays();
            raysOff += off.stats().rays();
            unsettled += auto.stats().unsettled();
            for (int y = 0; y < 36; y++) {
                for (int x = 0; x < 48; x++) {
                    assertThat(auto.framebuffer().rgb8(x, y)).as("scene %d, pixel %d, %d", seed, x, y)
                            .isEqualTo(off.framebuffer().rgb8(x, y));
                }
            }
            long wrong = firstPassErrors(scene.withSettings(rs.withSamples(1)), off.framebuffer(), rs.samples() == 1);
            firstPassWrong += wrong;
            scenesWrong += wrong > 0 ? 1 : 0;
        }
        assertThat(raysAuto).as("the cutoff still saves rays").isLessThan(raysOff);
        assertThat(unsettled).as("every pixel settled within the budget").isZero();
        // without the settling, the cutoff alone moves some 8-bit values (the test is not vacuous)
        assertThat(firstPassWrong).isGreaterThan(0);
        System.out.printf("exact cutoff: rays %d with the cutoff against %d without (%.1f%% saved); the first pass "
                + "alone would change %d pixels in %d scenes%n", raysAuto, raysOff, 100.0 * (raysOff - raysAuto) / raysOff,
                firstPassWrong, scenesWrong);
    }

    /** Pixels whose first pass (the cutoff, no settling) has another 8-bit value than the strict image. */
    private static long firstPassErrors(Scene scene, Framebuffer strict, boolean compare) {
        if (!compare) {
            return 0;
        }
        Tracer tracer = new Tracer(new PreparedScene(scene.withSettings(scene.settings().withCutoff(Cutoff.AUTO))));
        int w = scene.settings().width(), h = scene.settings().height();
        PrimaryRays camera = new PrimaryRays(scene.camera(), w, h);
        double[] out = new double[3];
        long wrong = 0;
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                Ray ray = camera.through(x + 0.5, y + 0.5);
                tracer.beginPixel();
                tracer.traceSample(ray, out, null);
                int v = Framebuffer.toByte(out[0]) << 16 | Framebuffer.toByte(out[1]) << 8 | Framebuffer.toByte(out[2]);
                wrong += v != strict.rgb8(x, y) ? 1 : 0;
            }
        }
        return wrong;
    }
}
