package raytracer.lang;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.List;

/**
 * The errors of a scene as a compiler lists them, written as it goes to any {@link Appendable}
 * (standard error, a text area), never built whole in memory first:
 * <pre>
 * bad.scene:1:36: radius must be positive, found -1
 * bad.scene:1:49: unknown material 'chrome'
 *     sphere { center &lt;0, 0, -3&gt;  radius -1  material chrome }
 *                                        ^^           ^^^^^^
 * bad.scene:2:1: unknown statement 'sphear' (did you mean 'sphere'?)
 *     sphear { }
 *     ^^^^^^
 * </pre>
 * The errors of one line are listed together and the line is quoted once, with a caret line that
 * marks each of them; a long line is cut to the part around the first of them
 * ({@link SourceExcerpt}). An error inside an included file or a macro call is followed by the
 * chain that led there ({@link SceneError#chainLines(int)}); the errors of one line are listed
 * together only when they were reached the same way. At most {@link #MAX_SHOWN} errors are
 * listed, then a line says how many more there are. Each error's message and each line of a
 * chain is at most {@link SceneError#MAX_MESSAGE} code points, a quoted line at most
 * {@link SourceExcerpt#WIDTH}, and the chains at most {@link #MAX_CHAIN_LINES} lines (then two
 * per error), so that the whole report stays under about 110 KB (plus the file names) whatever
 * the file: see docs/reliability.md. Stateless.
 */
public final class ErrorReport {

    /** The most errors listed. */
    public static final int MAX_SHOWN = 100;

    /**
     * The most lines of chains ({@code in macro ... called from ...}) in the report, up to
     * {@link SceneError#MAX_CHAIN_SHOWN} per error; once they are used up, an error shows the
     * innermost step of its chain and how many more there are.
     */
    public static final int MAX_CHAIN_LINES = 120;

    private ErrorReport() {
    }

    /** Writes the report of {@code e}, every line ended by {@code '\n'}. */
    public static void write(SceneException e, Appendable out) throws IOException {
        write(e.errors(), e.count(), out);
    }

    /**
     * Writes the report of {@code errors} (in file order), of which there are {@code count} in
     * all, every line ended by {@code '\n'}.
     */
    public static void write(List<SceneError> errors, long count, Appendable out) throws IOException {
        write(errors, count, "error", out);
    }

    /**
     * Writes the warnings {@code warnings} (in file order), of which there are {@code count} in
     * all, as the errors are written: at most {@link #MAX_SHOWN}, then how many more there are.
     */
    public static void writeWarnings(List<SceneError> warnings, long count, Appendable out) throws IOException {
        write(warnings, count, "warning", out);
    }

    private static void write(List<SceneError> errors, long count, String noun, Appendable out) throws IOException {
        int shown = Math.min(errors.size(), MAX_SHOWN);
        int chainLines = MAX_CHAIN_LINES;
        int i = 0;
        while (i < shown) {
            SceneError first = errors.get(i);
            int j = i + 1;
            while (j < shown && sameLine(first, errors.get(j))) {
                j++;
            }
            List<int[]> marks = new ArrayList<>(j - i);
            for (int k = i; k < j; k++) {
                SceneError e = errors.get(k);
                out.append(e.header()).append('\n');
                marks.add(new int[] {e.column(), e.length()});
            }
            if (first.sourceLine() != null) {
                SourceExcerpt excerpt = SourceExcerpt.of(first.sourceLine(), first.column(), marks);
                out.append(excerpt.text()).append('\n').append(excerpt.carets()).append('\n');
            }
            List<String> chain = first.chainLines(Math.min(SceneError.MAX_CHAIN_SHOWN, chainLines));
            for (String line : chain) {
                out.append(line).append('\n');
            }
            chainLines -= chain.size();
            i = j;
        }
        if (count > shown) {
            long more = count - shown;
            out.append("... and ").append(Long.toString(more)).append(" more ").append(noun).append(more == 1 ? "" : "s")
                    .append(" not listed\n");
        }
    }

    /** The report as one string, without the last line end. */
    public static String toString(List<SceneError> errors, long count) {
        StringBuilder sb = new StringBuilder();
        try {
            write(errors, count, sb);
        } catch (IOException e) {
            throw new UncheckedIOException(e); // a StringBuilder does not throw
        }
        if (sb.length() > 0 && sb.charAt(sb.length() - 1) == '\n') {
            sb.setLength(sb.length() - 1);
        }
        return sb.toString();
    }

    /** Whether two errors are listed under one quote of their line: the same line of one file, reached the same way. */
    private static boolean sameLine(SceneError a, SceneError b) {
        return a.sourceLine() != null && b.sourceLine() != null && a.line() == b.line() && a.file().equals(b.file())
                && a.chain().equals(b.chain());
    }
}
