package raytracer.lang;

import java.util.List;
import java.util.stream.Collectors;

/**
 * A scene file that could not be turned into a scene: carries every error found, in file order.
 * Immutable; safe to share between threads.
 */
public final class SceneException extends Exception {

    private final List<SceneError> errors;

    public SceneException(List<SceneError> errors) {
        super(errors.stream().map(SceneError::format).collect(Collectors.joining("\n")));
        if (errors.isEmpty()) {
            throw new IllegalArgumentException("a SceneException needs at least one error");
        }
        this.errors = List.copyOf(errors);
    }

    public List<SceneError> errors() {
        return errors;
    }
}
