package raytracer.ui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.Map;
import java.util.OptionalDouble;
import java.util.UUID;
import java.util.prefs.Preferences;
import org.junit.jupiter.api.Test;
import raytracer.scene.RenderSettings;

class WindowSettingsTest {

    @Test
    void overridesReplaceOnlyTheScenesValuesTheyName() {
        RenderSettings scene = RenderSettings.DEFAULT.withSize(300, 200).withDepth(3);
        assertThat(WindowSettings.DEFAULT.applyTo(scene)).isEqualTo(scene);

        RenderSettings r = WindowSettings.DEFAULT.with(Setting.WIDTH, 64).with(Setting.DEPTH, 0).applyTo(scene);
        assertThat(r.width()).isEqualTo(64);
        assertThat(r.height()).isEqualTo(200);
        assertThat(r.depth()).isZero();
        assertThat(r.samples()).isEqualTo(1);
    }

    @Test
    void theCutoffFollowsTheSceneUntilOverriddenAndZeroTurnsItOff() {
        RenderSettings scene = RenderSettings.DEFAULT.withSize(300, 200);
        assertThat(scene.cutoff()).isEqualTo(raytracer.scene.Cutoff.AUTO);
        assertThat(WindowSettings.DEFAULT.with(Setting.WIDTH, 64).applyTo(scene).cutoff())
                .isEqualTo(raytracer.scene.Cutoff.AUTO);
        assertThat(WindowSettings.DEFAULT.with(Setting.CUTOFF, 0).applyTo(scene).cutoff())
                .isEqualTo(raytracer.scene.Cutoff.OFF);
        assertThat(WindowSettings.DEFAULT.with(Setting.CUTOFF, 0.01).applyTo(scene).cutoff())
                .isEqualTo(raytracer.scene.Cutoff.weight(0.01));
        assertThat(Setting.CUTOFF.format(Setting.CUTOFF.sceneValue().applyAsDouble(scene))).isEqualTo("auto");
    }

    @Test
    void samplingSettingsAreCheckedTogether() {
        // samples 8 with max_samples 8 is valid although samples 8 alone would exceed the scene's max 4
        RenderSettings adaptive = RenderSettings.DEFAULT.withSampling(1, 0.1, 4);
        RenderSettings r = WindowSettings.DEFAULT.with(Setting.SAMPLES, 8).with(Setting.MAX_SAMPLES, 8)
                .applyTo(adaptive);
        assertThat(r.samples()).isEqualTo(8);
        assertThat(r.maxSamples()).isEqualTo(8);
        assertThat(r.adaptiveThreshold()).isEqualTo(0.1);
        assertThatThrownBy(() -> WindowSettings.DEFAULT.with(Setting.SAMPLES, 8).applyTo(adaptive))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("max_samples");
    }

    @Test
    void outOfRangeValuesAreRefused() {
        assertThatThrownBy(() -> WindowSettings.DEFAULT.with(Setting.WIDTH, 0))
                .isInstanceOf(IllegalArgumentException.class).hasMessage("Width must lie in [1, 16384]: 0.0");
        assertThatThrownBy(() -> WindowSettings.DEFAULT.with(Setting.ADAPTIVE, 1.5))
                .isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> WindowSettings.DEFAULT.withThreads(-1)).isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void preferencesKeepThemBetweenRuns() throws Exception {
        Preferences node = Preferences.userRoot().node("raytracer-tests/" + UUID.randomUUID());
        try {
            assertThat(WindowSettings.load(node)).isEqualTo(WindowSettings.DEFAULT);
            WindowSettings s = new WindowSettings(Map.of(Setting.WIDTH, 800.0, Setting.ADAPTIVE, 0.05), 3);
            s.save(node);
            WindowSettings back = WindowSettings.load(node);
            assertThat(back).isEqualTo(s);
            assertThat(back.override(Setting.HEIGHT)).isEmpty();
            assertThat(back.override(Setting.ADAPTIVE)).isEqualTo(OptionalDouble.of(0.05));
            assertThat(back.threads()).isEqualTo(3);

            // unsetting removes the entry; a corrupt entry counts as unset
            s.with(Setting.WIDTH, OptionalDouble.empty()).save(node);
            assertThat(node.get(Setting.WIDTH.key(), null)).isNull();
            node.put(Setting.DEPTH.key(), "deep");
            node.putInt(WindowSettings.THREADS_KEY, -4);
            assertThat(WindowSettings.load(node).override(Setting.DEPTH)).isEmpty();
            assertThat(WindowSettings.load(node).threadsSetting()).isZero();
        } finally {
            node.removeNode();
        }
    }

    @Test
    void formatsValuesAsTheDialogShowsThem() {
        assertThat(Setting.WIDTH.format(640)).isEqualTo("640");
        assertThat(Setting.ADAPTIVE.format(0.05)).isEqualTo("0.05");
        assertThat(Setting.ADAPTIVE.format(0)).isEqualTo("0");
    }
}
