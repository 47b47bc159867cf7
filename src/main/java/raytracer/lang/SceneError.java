package raytracer.lang;

/**
 * One mistake in a scene file. Immutable; safe to share between threads.
 *
 * @param file       the file name as the user gave it
 * @param line       1-based line
 * @param column     1-based column of the first character of the offending text
 * @param length     length of the offending text on that line (at least 1)
 * @param message    what is wrong, in plain words
 * @param sourceLine the text of that line, without its line terminator
 */
public record SceneError(String file, int line, int column, int length, String message, String sourceLine) {

    /**
     * The error as a compiler prints it:
     * <pre>
     * FILE:LINE:COLUMN: message
     *     source line
     *     ^^^^
     * </pre>
     */
    public String format() {
        StringBuilder sb = new StringBuilder();
        sb.append(file).append(':').append(line).append(':').append(column).append(": ").append(message);
        if (sourceLine != null) {
            sb.append('\n').append("    ").append(printable(sourceLine)).append('\n').append("    ");
            sb.append(" ".repeat(Math.max(0, column - 1))).append("^".repeat(Math.max(1, length)));
        }
        return sb.toString();
    }

    /** The line with a tab shown as one space and other control characters as '?', so that the caret stays aligned. */
    private static String printable(String line) {
        StringBuilder sb = new StringBuilder(line.length());
        for (int i = 0; i < line.length(); i++) {
            char c = line.charAt(i);
            sb.append(c == '\t' ? ' ' : Character.isISOControl(c) ? '?' : c);
        }
        return sb.toString();
    }
}
