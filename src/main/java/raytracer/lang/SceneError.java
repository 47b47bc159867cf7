package raytracer.lang;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import raytracer.input.Printable;

/**
 * One mistake in a scene file (or, with {@link Severity#WARNING}, something that is allowed but
 * likely wrong). Immutable; safe to share between threads.
 *
 * <p>An error inside an included file or a macro call carries the chain that led there, innermost
 * first: {@code in macro 'pillar' called from scene.scene:9:1 (x = -2, h = 3)}, {@code in file
 * included from scene.scene:2:1}.
 *
 * <p>The message is made safe to print when the error is made: its control characters are
 * escaped ({@code \x1b}) and it is shortened to at most {@link #MAX_MESSAGE} code points, so that
 * no file can send escape sequences to a terminal or make a message of a megabyte. So is each
 * line of the chain ({@link Origin#describe()}).
 *
 * @param file       the file name as the user gave it (an included file: its name relative to the
 *                   including file's name, {@code scenes/materials.scene})
 * @param line       1-based line
 * @param column     1-based column of the first character of the offending text, in code points
 * @param length     length of the offending text on that line in code points (at least 1)
 * @param message    what is wrong, in plain words
 * @param sourceLine the text of that line, without its line terminator; null when the error is
 *                   about the whole file
 * @param chain      the macro calls and includes that led to the place, innermost first; empty
 *                   at the top level of the scene file
 * @param severity   an error (no scene is made) or a warning
 */
public record SceneError(String file, int line, int column, int length, String message, String sourceLine,
                         List<Origin> chain, Severity severity) {

    /** Whether the scene cannot be made, or may be made but something looks wrong. */
    public enum Severity { ERROR, WARNING }

    /** The most code points of a message; a longer one loses its middle. */
    public static final int MAX_MESSAGE = 240;

    /** The most chain entries {@link #format()} prints: the innermost and the outermost, with a count between. */
    public static final int MAX_CHAIN_SHOWN = 12;

    /** The most code points of the values of a macro call that a chain line shows. */
    static final int MAX_ARGUMENTS = 120;

    /**
     * One step of the way to an error: a macro call or an include.
     *
     * @param kind      which
     * @param name      the macro's name, or the included file's name
     * @param file      the file of the call or of the {@code include} statement
     * @param line      its line, 1-based
     * @param column    its column, 1-based
     * @param length    the length of the call or statement on its line
     * @param arguments a macro's parameters and the values they were called with ({@code x = -2, h = 3}),
     *                  empty for an include or a macro without parameters; at most
     *                  {@link #MAX_ARGUMENTS} code points of them are kept
     */
    public record Origin(Kind kind, String name, String file, int line, int column, int length, String arguments) {

        /** A macro call or an include. */
        public enum Kind { MACRO, INCLUDE }

        public Origin {
            Objects.requireNonNull(kind);
            Objects.requireNonNull(name);
            Objects.requireNonNull(file);
            arguments = arguments == null ? "" : Printable.shorten(arguments, MAX_ARGUMENTS);
        }

        /**
         * {@code in macro 'pillar' called from scene.scene:9:1 (x = -2, h = 3)} or {@code in file
         * included from scene.scene:2:1}; control characters escaped, at most {@link #MAX_MESSAGE}
         * code points.
         */
        public String describe() {
            String at = file + ":" + line + ":" + column;
            String d = kind == Kind.INCLUDE ? "in file included from " + at
                    : "in macro '" + name + "' called from " + at + (arguments.isEmpty() ? "" : " (" + arguments + ")");
            return Printable.shorten(Printable.escape(d), MAX_MESSAGE);
        }
    }

    public SceneError {
        message = Printable.shorten(Printable.escape(message), MAX_MESSAGE);
        chain = List.copyOf(chain);
        Objects.requireNonNull(severity);
    }

    /** An error at the top level of the file, with no chain. */
    public SceneError(String file, int line, int column, int length, String message, String sourceLine) {
        this(file, line, column, length, message, sourceLine, List.of(), Severity.ERROR);
    }

    public boolean isWarning() {
        return severity == Severity.WARNING;
    }

    /**
     * This error as an editor of {@code file} marks it: itself when it is in that file; otherwise
     * at the innermost step of its chain that is in {@code file} (the {@code include} or the macro
     * call that led to it), with a message that begins with the error's own place
     * ({@code in materials.scene:4:10: duplicate material 'gold' ...}). Null when neither the error
     * nor its chain is in {@code file}.
     */
    public SceneError seenFrom(String file) {
        if (this.file.equals(file)) {
            return this;
        }
        for (Origin o : chain) {
            if (o.file().equals(file)) {
                return new SceneError(file, o.line(), o.column(), o.length(), "in " + this.file + ":" + line + ":"
                        + column + ": " + message, null, List.of(), severity);
            }
        }
        return null;
    }

    /**
     * The error as a compiler prints it:
     * <pre>
     * FILE:LINE:COLUMN: message
     *     source line
     *     ^^^^
     *   in macro 'pillar' called from scene.scene:9:1 (x = -2, h = 3)
     *   in file included from scene.scene:2:1
     * </pre>
     * A warning reads {@code FILE:LINE:COLUMN: warning: message}. A line longer than
     * {@link SourceExcerpt#WIDTH} code points is shown cut to the part around the column. A chain
     * longer than {@link #MAX_CHAIN_SHOWN} shows its innermost and outermost steps and how many are
     * left out.
     */
    public String format() {
        StringBuilder sb = new StringBuilder(header());
        if (sourceLine != null) {
            SourceExcerpt excerpt = SourceExcerpt.of(sourceLine, column, List.of(new int[] {column, length}));
            sb.append('\n').append(excerpt.text()).append('\n').append(excerpt.carets());
        }
        for (String l : chainLines()) {
            sb.append('\n').append(l);
        }
        return sb.toString();
    }

    /** {@code FILE:LINE:COLUMN: message} (or {@code ...: warning: message}), the first line of {@link #format()}. */
    public String header() {
        return Printable.escape(file) + ':' + line + ':' + column + ": " + (isWarning() ? "warning: " : "") + message;
    }

    /**
     * The lines of the chain as {@link #format()} ends with them, each indented by two spaces: at
     * most {@link #MAX_CHAIN_SHOWN}, the innermost and the outermost steps with a count of those
     * left out between.
     */
    public List<String> chainLines() {
        return chainLines(MAX_CHAIN_SHOWN);
    }

    /**
     * The lines of the chain, at most {@code max} of them (at least 2): all the steps if there are
     * no more; else the innermost and the outermost steps with a line {@code ... N more ...}
     * between (with {@code max} 2: the innermost step and that line).
     */
    public List<String> chainLines(int max) {
        int n = chain.size();
        if (n == 0) {
            return List.of();
        }
        max = Math.max(2, max);
        List<String> lines = new ArrayList<>(Math.min(n, max));
        int head = n > max ? Math.max(1, max / 2) : n;
        for (int i = 0; i < head; i++) {
            lines.add("  " + chain.get(i).describe());
        }
        if (n > max) {
            int tail = max - head - 1;
            lines.add("  ... " + (n - head - tail) + " more ...");
            for (int i = n - tail; i < n; i++) {
                lines.add("  " + chain.get(i).describe());
            }
        }
        return lines;
    }
}
