package raytracer.lang;

/**
 * A scene text in which the text an error must underline is written between {@code [[} and
 * {@code ]]}: {@code "sphere { radius [[-1]] }"}. Gives the text without the marks and the
 * expected line, column and length of the underline.
 */
record MarkedSource(String text, int line, int column, int length) {

    static MarkedSource of(String marked) {
        int open = marked.indexOf("[[");
        int close = marked.indexOf("]]");
        if (open < 0 || close < open || marked.indexOf("[[", open + 2) >= 0) {
            throw new IllegalArgumentException("mark exactly one span with [[...]]: " + marked);
        }
        String before = marked.substring(0, open);
        int line = 1 + (int) before.chars().filter(c -> c == '\n').count();
        int column = open - (before.lastIndexOf('\n') + 1) + 1;
        String text = before + marked.substring(open + 2, close) + marked.substring(close + 2);
        return new MarkedSource(text, line, column, close - open - 2);
    }
}
