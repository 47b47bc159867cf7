package raytracer.accuracy;

import java.util.Objects;
import raytracer.scene.Scene;

/**
 * A scene of the study, with what it tests. Immutable.
 *
 * @param name        short name, used in file names
 * @param description one line saying what the scene exercises
 * @param scene       the scene at the study's image size, full depth, one sample, no cutoff
 * @param edgeHeavy   whether the adaptive-sampling target applies to it
 * @param reflective  whether the cutoff target applies to it
 */
public record StudyScene(String name, String description, Scene scene, boolean edgeHeavy, boolean reflective) {
    public StudyScene {
        Objects.requireNonNull(name);
        Objects.requireNonNull(description);
        Objects.requireNonNull(scene);
    }
}
