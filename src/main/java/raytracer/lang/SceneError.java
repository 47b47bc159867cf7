package raytracer.lang;

import java.util.List;
import raytracer.input.Printable;

/**
 * One mistake in a scene file. Immutable; safe to share between threads.
 *
 * <p>The message is made safe to print when the error is made: its control characters are
 * escaped ({@code \x1b}) and it is shortened to at most {@link #MAX_MESSAGE} code points, so that
 * no file can send escape sequences to a terminal or make a message of a megabyte.
 *
 * @param file       the file name as the user gave it
 * @param line       1-based line
 * @param column     1-based column of the first character of the offending text, in code points
 * @param length     length of the offending text on that line in code points (at least 1)
 * @param message    what is wrong, in plain words
 * @param sourceLine the text of that line, without its line terminator; null when the error is
 *                   about the whole file
 */
public record SceneError(String file, int line, int column, int length, String message, String sourceLine) {

    /** The most code points of a message; a longer one loses its middle. */
    public static final int MAX_MESSAGE = 240;

    public SceneError {
        message = Printable.shorten(Printable.escape(message), MAX_MESSAGE);
    }

    /**
     * The error as a compiler prints it:
     * <pre>
     * FILE:LINE:COLUMN: message
     *     source line
     *     ^^^^
     * </pre>
     * A line longer than {@link SourceExcerpt#WIDTH} code points is shown cut to the part around
     * the column.
     */
    public String format() {
        StringBuilder sb = new StringBuilder(header());
        if (sourceLine != null) {
            SourceExcerpt excerpt = SourceExcerpt.of(sourceLine, column, List.of(new int[] {column, length}));
            sb.append('\n').append(excerpt.text()).append('\n').append(excerpt.carets());
        }
        return sb.toString();
    }

    /** {@code FILE:LINE:COLUMN: message}, the first line of {@link #format()}. */
    public String header() {
        return Printable.escape(file) + ':' + line + ':' + column + ": " + message;
    }
}
