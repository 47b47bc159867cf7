package raytracer.lang;

import static org.junit.jupiter.api.Assertions.assertAll;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static raytracer.lang.SceneSources.errors;
import static raytracer.lang.SceneSources.parse;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import raytracer.scene.Cutoff;
import raytracer.scene.RenderSettings;

/** The image-quality fields of the render statement: adaptive, max_samples, cutoff. */
class RenderQualityFieldsTest {

    @Test
    void defaultsAreAdaptiveOffAndTheAutomaticCutoff() throws Exception {
        RenderSettings s = parse("render { samples 2 }").settings();
        assertEquals(RenderSettings.ADAPTIVE_OFF, s.adaptiveThreshold());
        assertEquals(RenderSettings.DEFAULT_MAX_SAMPLES, s.maxSamples());
        assertEquals(Cutoff.AUTO, s.cutoff());
        assertEquals(RenderSettings.DEFAULT.withSamples(2), s);
    }

    @Test
    void fieldsBuildTheirSettingsInAnyOrder() throws Exception {
        RenderSettings s = parse("render { max_samples 8 adaptive 0.05 samples 6 cutoff 0.004 depth 3 }").settings();
        assertEquals(RenderSettings.DEFAULT.withDepth(3).withSampling(6, 0.05, 8).withCutoff(Cutoff.weight(0.004)), s);
        assertEquals(Cutoff.OFF, parse("render { cutoff 0 }").settings().cutoff());
        assertEquals(Cutoff.OFF, parse("render { cutoff \"off\" }").settings().cutoff());
        assertEquals(Cutoff.AUTO, parse("render { cutoff \"auto\" }").settings().cutoff());
        assertEquals(0.2, parse("render { adaptive 0.2 }").settings().adaptiveThreshold());
    }

    @ParameterizedTest(name = "{1}")
    @CsvSource(delimiter = '|', value = {
        "render { adaptive [[1.5]] }|adaptive must lie in [0, 1] (0: off), found 1.5",
        "render { adaptive [[-0.1]] }|adaptive must lie in [0, 1] (0: off), found -0.1",
        "render { max_samples [[0]] }|max_samples must lie in [1, 64], found 0",
        "render { max_samples [[2.5]] }|max_samples must be a whole number, found 2.5",
        "render { cutoff [[2]] }|cutoff must lie in [0, 1] (0: off), found 2",
        "render { cutoff [[\"sometimes\"]] }|cutoff must be a weight in [0, 1], \"auto\" or \"off\", found a string",
        "render { samples 6 adaptive 0.1 max_samples [[4]] }|max_samples must be at least samples (6) with adaptive sampling, found 4",
        "render { samples 6 [[adaptive]] 0.1 }|max_samples must be at least samples (6) with adaptive sampling, found 4 (the default)",
        "render { [[max_sample]] 4 }|unknown field 'max_sample' in render (did you mean 'max_samples'?)",
    })
    void errorsAreReportedAtTheOffendingText(String marked, String message) {
        MarkedSource m = MarkedSource.of(marked);
        List<SceneError> errors = errors(m.text());
        assertEquals(1, errors.size(), () -> new SceneException(errors).getMessage());
        SceneError e = errors.get(0);
        assertAll(
                () -> assertEquals(message, e.message()),
                () -> assertEquals(m.line(), e.line(), "line"),
                () -> assertEquals(m.column(), e.column(), "column"),
                () -> assertEquals(m.length(), e.length(), "length"));
    }
}
