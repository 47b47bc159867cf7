package raytracer.input;

/**
 * Text from input files made safe to print on a terminal or in a window: control characters are
 * escaped (a file cannot move the cursor, clear the screen or set the terminal's title through an
 * error message), and long text is cut (a message quoting a million-character word stays short).
 * Lengths are counted in code points, as the scene language counts columns. Stateless.
 */
public final class Printable {

    private Printable() {
    }

    /**
     * Whether {@code cp} must not reach a terminal as it is: the C0 and C1 control characters and
     * DEL, the line and paragraph separators, the bidirectional formatting characters (which can
     * make a line read differently from what it holds) and lone surrogates.
     */
    public static boolean isUnsafe(int cp) {
        int type = Character.getType(cp);
        return type == Character.CONTROL || type == Character.LINE_SEPARATOR || type == Character.PARAGRAPH_SEPARATOR
                || type == Character.SURROGATE || cp == 0x061C || cp == 0x200E || cp == 0x200F
                || cp >= 0x202A && cp <= 0x202E || cp >= 0x2066 && cp <= 0x2069;
    }

    /**
     * {@code text} with every unsafe character written as an escape: {@code \x1b} for those below
     * U+0100, {@code \u202e} for the others. Other text, backslashes included, is kept as it is.
     */
    public static String escape(String text) {
        int i = 0;
        while (i < text.length() && !isUnsafe(text.codePointAt(i))) {
            i += Character.charCount(text.codePointAt(i));
        }
        if (i == text.length()) {
            return text;
        }
        StringBuilder sb = new StringBuilder(text.length() + 16).append(text, 0, i);
        while (i < text.length()) {
            int cp = text.codePointAt(i);
            if (isUnsafe(cp)) {
                appendEscape(sb, cp);
            } else {
                sb.appendCodePoint(cp);
            }
            i += Character.charCount(cp);
        }
        return sb.toString();
    }

    /**
     * Appends the escape of code point {@code cp}: {@code \x1b} below U+0100, {@code \u202e} up
     * to U+FFFF, as many hex digits as it takes beyond ({@code \u1f600}) (written by hand: this is on the path of every error of a
     * file of binary data, where a formatter costs more than the rest of the error).
     */
    public static void appendEscape(StringBuilder sb, int cp) {
        if (cp < 0x100) {
            sb.append("\\x").append(HEX[cp >> 4]).append(HEX[cp & 0xf]);
        } else if (cp <= 0xffff) {
            sb.append("\\u").append(HEX[cp >> 12]).append(HEX[(cp >> 8) & 0xf]).append(HEX[(cp >> 4) & 0xf])
                    .append(HEX[cp & 0xf]);
        } else {
            sb.append("\\u").append(Integer.toHexString(cp));
        }
    }

    private static final char[] HEX = "0123456789abcdef".toCharArray();

    /**
     * {@code text} cut to at most {@code max} code points of it followed by "..." when it is
     * longer: for a quoted word or token, of which the start is what identifies it.
     */
    public static String cut(String text, int max) {
        if (text.length() <= max || text.codePointCount(0, text.length()) <= max) {
            return text;
        }
        return text.substring(0, text.offsetByCodePoints(0, max)) + "...";
    }

    /**
     * {@code text} shortened to about {@code max} code points by cutting out its middle ("..."
     * in its place): for a whole message, whose end often says what to do.
     */
    public static String shorten(String text, int max) {
        if (text.length() <= max) {
            return text;
        }
        int n = text.codePointCount(0, text.length());
        if (n <= max) {
            return text;
        }
        int tail = max / 3;
        int head = max - tail - 3;
        return text.substring(0, text.offsetByCodePoints(0, head)) + "..."
                + text.substring(text.offsetByCodePoints(text.length(), -tail));
    }
}
