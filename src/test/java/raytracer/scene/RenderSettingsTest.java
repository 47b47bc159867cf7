package raytracer.scene;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** The render settings' defaults, validation and withX methods, and the cutoff values. */
class RenderSettingsTest {

    @Test
    void defaultIsTheReferenceModelWithTheAutomaticCutoff() {
        RenderSettings d = RenderSettings.DEFAULT;
        assertEquals(640, d.width());
        assertEquals(480, d.height());
        assertEquals(5, d.depth());
        assertEquals(1, d.samples());
        assertFalse(d.adaptive());
        assertEquals(4, d.maxSamples());
        assertEquals(Cutoff.AUTO, d.cutoff());
        // The short constructor keeps the defaults of the newer components.
        assertEquals(d, new RenderSettings(640, 480, 5, 1));
    }

    @Test
    void withMethodsChangeOneComponent() {
        RenderSettings s = RenderSettings.DEFAULT.withAdaptiveThreshold(0.1).withMaxSamples(6).withCutoff(Cutoff.OFF);
        assertEquals(0.1, s.adaptiveThreshold());
        assertTrue(s.adaptive());
        assertEquals(6, s.maxSamples());
        assertEquals(Cutoff.OFF, s.cutoff());
        assertEquals(s.withSamples(3).samples(), 3);
        assertEquals(RenderSettings.DEFAULT.withSize(10, 20).withDepth(2).withSamples(3),
                new RenderSettings(10, 20, 2, 3));
    }

    @Test
    void invalidValuesAreRefused() {
        RenderSettings d = RenderSettings.DEFAULT;
        assertThrows(IllegalArgumentException.class, () -> d.withAdaptiveThreshold(-0.01));
        assertThrows(IllegalArgumentException.class, () -> d.withAdaptiveThreshold(1.01));
        assertThrows(IllegalArgumentException.class, () -> d.withAdaptiveThreshold(Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> d.withMaxSamples(0));
        assertThrows(IllegalArgumentException.class, () -> d.withMaxSamples(RenderSettings.MAX_SAMPLES + 1));
        assertThrows(NullPointerException.class, () -> d.withCutoff(null));
        // With adaptive sampling, refined pixels cannot have fewer samples than the others...
        assertThrows(IllegalArgumentException.class, () -> d.withSampling(8, 0.05, 4));
        // ...but without it max_samples is not used and not checked against samples.
        assertEquals(8, d.withSampling(8, 0, 4).samples());
        // withSampling checks the three together, so that no order of the single setters is needed.
        assertEquals(8, d.withSampling(8, 0.05, 8).maxSamples());
    }

    @Test
    void cutoffReadsAutoOffAndWeights() {
        assertEquals(Cutoff.AUTO, Cutoff.parse("auto"));
        assertEquals(Cutoff.OFF, Cutoff.parse(" off "));
        assertEquals(Cutoff.OFF, Cutoff.parse("0"));
        assertEquals(new Cutoff(false, 0.004), Cutoff.parse("0.004"));
        assertTrue(Cutoff.OFF.isOff());
        assertFalse(Cutoff.AUTO.isOff());
        assertEquals("auto", Cutoff.AUTO.toString());
        assertEquals("off", Cutoff.OFF.toString());
        assertThrows(IllegalArgumentException.class, () -> Cutoff.parse("1.5"));
        assertThrows(IllegalArgumentException.class, () -> Cutoff.parse("never"));
        assertThrows(IllegalArgumentException.class, () -> Cutoff.parse("NaN"));
        assertThrows(IllegalArgumentException.class, () -> new Cutoff(true, 0.5));
    }
}
