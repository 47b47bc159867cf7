package raytracer.render;

/** A render that could not complete because of a fault in the program (never a scene error). */
public final class RenderException extends RuntimeException {
    public RenderException(String message, Throwable cause) {
        super(message, cause);
    }
}
