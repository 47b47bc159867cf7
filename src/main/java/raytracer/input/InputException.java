package raytracer.input;

/**
 * A file that cannot be read as input, with the reason in plain words ("file not found", "it is a
 * named pipe (FIFO), not a regular file", "it is 20.0 MiB, more than the 16 MiB a scene file may
 * have"). The message does not name the file: the caller says which file it was. Immutable.
 */
public final class InputException extends Exception {

    /** What went wrong, for callers that word some cases their own way. */
    public enum Kind {
        /** No file at that path. */
        NOT_FOUND,
        /** The file exists but this user may not read it. */
        NOT_PERMITTED,
        /** A folder, device, pipe, socket or system pseudo-file: refused before any byte is read. */
        NOT_A_FILE,
        /** More bytes (after decompression, for gzip) than the limit. */
        TOO_LARGE,
        /** Bytes that are not what the caller asked for: not UTF-8 text, not gzip data. */
        MALFORMED,
        /** Any other I/O failure. */
        FAILED
    }

    private final Kind kind;

    public InputException(Kind kind, String reason) {
        super(reason);
        this.kind = kind;
    }

    public Kind kind() {
        return kind;
    }
}
