package raytracer.lang;

import java.util.List;
import raytracer.input.Printable;

/**
 * A source line as an error report quotes it, with carets under the offending text:
 * <pre>
 *     sphere { center &lt;0, 0, -3&gt;  radius -1  material chrome }
 *                                        ^^           ^^^^^^
 * </pre>
 * Both lines are indented by four spaces. The line is shown with a tab as one space and every
 * other character that could act on a terminal as '?', one column per code point, so that the
 * carets stay aligned. A line longer than {@link #WIDTH} code points is cut to {@link #WIDTH} of
 * them around the focus column, "..." marking each cut end; carets outside that part are left
 * out. Immutable.
 *
 * @param text   the (part of the) line, indented
 * @param carets the caret line, indented, without trailing blanks
 */
record SourceExcerpt(String text, String carets) {

    /** The most code points of a line that are shown. */
    static final int WIDTH = 120;

    /** Code points shown before the focus column when a long line is cut. */
    static final int BEFORE = 40;

    private static final String INDENT = "    ";
    private static final String CUT = "...";

    /**
     * @param line  the whole line
     * @param focus the 1-based column the shown part must include
     * @param marks {column, length} of each span to underline (1-based code-point columns)
     */
    static SourceExcerpt of(String line, int focus, List<int[]> marks) {
        int n = line.codePointCount(0, line.length());
        boolean bmp = n == line.length();
        int start = 0, end = n;
        if (n > WIDTH) {
            start = Math.max(0, Math.min(focus - 1 - BEFORE, n - WIDTH));
            end = start + WIDTH;
        }
        StringBuilder text = new StringBuilder(INDENT);
        int shift = INDENT.length() - start;
        if (start > 0) {
            text.append(CUT);
            shift += CUT.length();
        }
        int stop = bmp ? end : line.offsetByCodePoints(0, end);
        for (int i = bmp ? start : line.offsetByCodePoints(0, start); i < stop; ) {
            int cp = line.codePointAt(i);
            i += Character.charCount(cp);
            if (cp == '\t') {
                text.append(' ');
            } else if (Printable.isUnsafe(cp)) {
                text.append('?');
            } else {
                text.appendCodePoint(cp);
            }
        }
        if (end < n) {
            text.append(CUT);
        }
        // Carets: one column per code point; one past the end of the line is a place (an end of file).
        int last = end < n ? end : n + 1;
        char[] carets = new char[INDENT.length() + (start > 0 ? CUT.length() : 0) + (last - start) + 1];
        java.util.Arrays.fill(carets, ' ');
        int width = 0;
        for (int[] m : marks) {
            int from = Math.max(m[0] - 1, start);
            int to = Math.min(m[0] - 1 + Math.max(1, m[1]), last);
            for (int i = from; i < to; i++) {
                carets[i + shift] = '^';
                width = Math.max(width, i + shift + 1);
            }
        }
        return new SourceExcerpt(text.toString(), new String(carets, 0, Math.max(width, INDENT.length())));
    }
}
