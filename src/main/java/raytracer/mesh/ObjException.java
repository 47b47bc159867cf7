package raytracer.mesh;

/**
 * A Wavefront OBJ file that could not be read, with where: {@code FILE:LINE: message}, as a
 * compiler (and the scene language) reports an error. A file that cannot be opened at all has no
 * line and reads {@code FILE: message}. Immutable.
 */
public final class ObjException extends Exception {

    private final String file;
    private final int line;
    private final String detail;

    /**
     * @param file   the file name as the user gave it
     * @param line   1-based line, or 0 when the error concerns the whole file
     * @param detail what is wrong, in plain words
     */
    public ObjException(String file, int line, String detail) {
        super(line > 0 ? file + ":" + line + ": " + detail : file + ": " + detail);
        this.file = file;
        this.line = line;
        this.detail = detail;
    }

    public String file() {
        return file;
    }

    /** 1-based line, 0 for the whole file. */
    public int line() {
        return line;
    }

    public String detail() {
        return detail;
    }
}
