package raytracer.lang;

import java.util.List;

/**
 * A scene file that could not be turned into a scene: carries the errors found, in file order,
 * and the warnings found on the way. Every error is counted; at most the first
 * {@value ErrorLog#KEPT} in file order are kept, so that a file of a million mistakes costs no
 * more memory than its text (and so are at most {@value ErrorLog#KEPT} warnings). Immutable; safe
 * to share between threads.
 *
 * <p>The message is the report of {@link ErrorReport}: at most {@value ErrorReport#MAX_SHOWN}
 * errors, each line quoted once, then how many more there are; it is built when first asked for.
 */
public final class SceneException extends Exception {

    private final List<SceneError> errors;
    private final long count;
    private final List<SceneError> warnings;
    private volatile String message;

    /** An exception of exactly these errors. */
    public SceneException(List<SceneError> errors) {
        this(errors, errors.size(), List.of());
    }

    /**
     * An exception without warnings.
     *
     * @param errors the errors kept, in file order
     * @param count  how many errors were found in all, at least {@code errors.size()}
     */
    public SceneException(List<SceneError> errors, long count) {
        this(errors, count, List.of());
    }

    /**
     * @param errors   the errors kept, in file order
     * @param count    how many errors were found in all, at least {@code errors.size()}
     * @param warnings the warnings kept, in file order
     */
    public SceneException(List<SceneError> errors, long count, List<SceneError> warnings) {
        if (errors.isEmpty()) {
            throw new IllegalArgumentException("a SceneException needs at least one error");
        }
        if (count < errors.size()) {
            throw new IllegalArgumentException("count " + count + " is below the " + errors.size() + " errors kept");
        }
        this.errors = List.copyOf(errors);
        this.count = count;
        this.warnings = List.copyOf(warnings);
    }

    /** The errors kept, in file order: the first ones of the file, all of them unless there are very many. */
    public List<SceneError> errors() {
        return errors;
    }

    /** How many errors were found in all (more than {@code errors().size()} when some were not kept). */
    public long count() {
        return count;
    }

    /** The warnings found before the errors stopped the scene (shadowed names...), in file order. */
    public List<SceneError> warnings() {
        return warnings;
    }

    /** The report: see {@link ErrorReport}. */
    @Override
    public String getMessage() {
        String m = message;
        if (m == null) {
            m = ErrorReport.toString(errors, count);
            message = m;
        }
        return m;
    }
}
