package raytracer.input;

import java.io.EOFException;
import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.attribute.BasicFileAttributes;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.zip.GZIPInputStream;
import java.util.zip.ZipException;

/**
 * The files one scene reads, read safely. Every file a scene names (the scene file itself, each
 * mesh, and any file a later statement includes) goes through one of these, which
 *
 * <ul>
 *   <li>reads only <b>regular files of data</b>: a folder, a named pipe, a device
 *       ({@code /dev/zero}), a socket, or a file of a system pseudo file system ({@code /proc},
 *       {@code /sys}) is refused by its kind <em>before</em> it is opened, so that nothing hangs
 *       on a pipe or reads an endless device; symbolic links are followed and the file they lead
 *       to is what is checked;</li>
 *   <li>reads at most a stated number of bytes ({@link Limit}): a file larger than that is refused
 *       from its size before it is read, and a file that grows past it while being read (or a
 *       gzip stream that decompresses past it) is refused as soon as it does, so memory stays
 *       bounded whatever the file;</li>
 *   <li>turns every failure into an {@link InputException} with a reason in plain words;</li>
 *   <li>remembers every file it opened ({@link #files()}), so that the caller can refuse to
 *       overwrite any of them with its output.</li>
 * </ul>
 *
 * One per parse (the files of one scene); not thread-safe.
 */
public final class InputFiles {

    /**
     * The most bytes a read may return, and what such a file is called in the message when it
     * has more ("a scene file", "a mesh file").
     */
    public record Limit(long bytes, String what) {
        public Limit {
            if (bytes < 0 || bytes > MAX_ARRAY) {
                throw new IllegalArgumentException("a limit must lie in [0, " + MAX_ARRAY + "], got " + bytes);
            }
        }
    }

    /** The largest byte array the JVM allocates. */
    private static final long MAX_ARRAY = Integer.MAX_VALUE - 8;

    /**
     * File systems whose files are live data of the running system rather than stored bytes: their
     * "regular" files report a size of 0 and may never end ({@code /proc/self/environ},
     * {@code /sys/...}), or disclose the process's secrets.
     */
    private static final Set<String> PSEUDO_FILE_SYSTEMS = Set.of("proc", "sysfs", "devtmpfs", "devpts", "devfs",
            "debugfs", "tracefs", "securityfs", "cgroup", "cgroup2", "configfs", "efivarfs", "pstore", "bpf",
            "fusectl", "binfmt_misc", "mqueue", "hugetlbfs", "autofs", "rpc_pipefs", "nsfs");

    private final List<Path> files = new ArrayList<>();

    /** Every file opened so far, in order, as the paths they were asked for by. */
    public List<Path> files() {
        return List.copyOf(files);
    }

    /** The bytes of {@code file}, at most {@code limit.bytes()} of them. */
    public byte[] readBytes(Path file, Limit limit) throws InputException {
        BasicFileAttributes a = checkRegularFile(file);
        if (a.size() > limit.bytes()) {
            throw new InputException(InputException.Kind.TOO_LARGE, "it is " + size(a.size()) + ", more than the "
                    + size(limit.bytes()) + " " + limit.what() + " may have");
        }
        files.add(file);
        try (InputStream in = Files.newInputStream(file)) {
            return readAtMost(in, a.size(), limit, "it grew past the " + size(limit.bytes()) + " " + limit.what()
                    + " may have while it was read");
        } catch (IOException e) {
            throw failure(e);
        }
    }

    /**
     * The decompressed bytes of the gzip file {@code file}, at most {@code limit.bytes()} of them
     * (the compressed file may be any size; it is the decompressed data that is bounded, so that a
     * small file of highly compressible data cannot fill the memory).
     */
    public byte[] readGunzipped(Path file, Limit limit) throws InputException {
        BasicFileAttributes a = checkRegularFile(file);
        if (a.size() == 0) {
            throw new InputException(InputException.Kind.MALFORMED, "it is empty, and a .gz file must hold gzip data");
        }
        files.add(file);
        try (InputStream raw = Files.newInputStream(file); InputStream in = new GZIPInputStream(raw, 1 << 16)) {
            return readAtMost(in, Math.min(4 * a.size(), limit.bytes()), limit, "it decompresses to more than the "
                    + size(limit.bytes()) + " " + limit.what() + " may have");
        } catch (EOFException e) {
            throw new InputException(InputException.Kind.MALFORMED,
                    "its gzip data is truncated: the file ends before the compressed data does");
        } catch (ZipException e) {
            String why = String.valueOf(e.getMessage());
            throw new InputException(InputException.Kind.MALFORMED, why.contains("Not in GZIP format")
                    ? "its name ends in .gz but it holds no gzip data"
                    : "its gzip data is corrupt (" + Printable.escape(why) + ")");
        } catch (IOException e) {
            throw failure(e);
        }
    }

    /** The text of {@code file}, which must be UTF-8, at most {@code limit.bytes()} bytes of it. */
    public String readText(Path file, Limit limit) throws InputException {
        byte[] bytes = readBytes(file, limit);
        try {
            return StandardCharsets.UTF_8.newDecoder().onMalformedInput(CodingErrorAction.REPORT)
                    .onUnmappableCharacter(CodingErrorAction.REPORT).decode(ByteBuffer.wrap(bytes)).toString();
        } catch (CharacterCodingException e) {
            throw new InputException(InputException.Kind.MALFORMED, "not a text file in UTF-8");
        }
    }

    /**
     * Checks, without opening it, that {@code file} is a regular file of data that this user may
     * read, following symbolic links.
     *
     * @return its attributes
     * @throws InputException NOT_FOUND, NOT_A_FILE (with the kind it is), NOT_PERMITTED or FAILED
     */
    public static BasicFileAttributes checkRegularFile(Path file) throws InputException {
        BasicFileAttributes a;
        try {
            a = Files.readAttributes(file, BasicFileAttributes.class);
        } catch (IOException e) {
            throw failure(e);
        }
        if (!a.isRegularFile()) {
            throw new InputException(InputException.Kind.NOT_A_FILE, kindOf(file, a));
        }
        String fileSystem = fileSystemType(file);
        if (fileSystem != null && PSEUDO_FILE_SYSTEMS.contains(fileSystem)) {
            throw new InputException(InputException.Kind.NOT_A_FILE, "it is not a regular file of data: it lies in "
                    + "the system's " + fileSystem + " file system, which holds live data of the running system");
        }
        if (!Files.isReadable(file)) {
            throw new InputException(InputException.Kind.NOT_PERMITTED, "not readable (permission denied)");
        }
        return a;
    }

    /** "it is a folder, not a file", "it is a named pipe (FIFO), not a regular file", ... */
    private static String kindOf(Path file, BasicFileAttributes a) {
        if (a.isDirectory()) {
            return "it is a folder, not a file";
        }
        int type;
        try {
            type = (Integer) Files.getAttribute(file, "unix:mode") & 0170000;
        } catch (IOException | RuntimeException e) {
            type = -1; // no POSIX file modes here: say no more than the kind check knows
        }
        String kind = switch (type) {
            case 0010000 -> "a named pipe (FIFO)";
            case 0020000 -> "a character device";
            case 0060000 -> "a block device";
            case 0140000 -> "a socket";
            default -> null;
        };
        return kind == null ? "it is not a regular file" : "it is " + kind + ", not a regular file";
    }

    /** The type of the file system that holds {@code file} ("ext4", "proc"), or null if unknown. */
    private static String fileSystemType(Path file) {
        try {
            return Files.getFileStore(file).type();
        } catch (IOException | RuntimeException e) {
            try {
                String real = file.toRealPath().toString();
                return real.startsWith("/proc/") ? "proc" : real.startsWith("/sys/") ? "sysfs" : null;
            } catch (IOException | RuntimeException again) {
                return null;
            }
        }
    }

    /**
     * Reads {@code in} to its end, into an array first sized {@code expected}, failing with
     * {@code grewPast} as soon as it holds more than {@code limit.bytes()} bytes.
     */
    private static byte[] readAtMost(InputStream in, long expected, Limit limit, String grewPast)
            throws IOException, InputException {
        long max = limit.bytes();
        // One byte more than expected, so that the end of the file is seen without growing the array.
        byte[] buffer = new byte[(int) Math.min(Math.max(expected + 1, 1 << 13), max + 1)];
        int n = 0;
        while (true) {
            if (n == buffer.length) {
                if (n > max) {
                    throw new InputException(InputException.Kind.TOO_LARGE, grewPast);
                }
                buffer = Arrays.copyOf(buffer, (int) Math.min(max + 1, Math.max(2L * n, 1 << 13)));
            }
            int r = in.read(buffer, n, buffer.length - n);
            if (r < 0) {
                break;
            }
            n += r;
        }
        if (n > max) {
            throw new InputException(InputException.Kind.TOO_LARGE, grewPast);
        }
        return n == buffer.length ? buffer : Arrays.copyOf(buffer, n);
    }

    private static InputException failure(IOException e) {
        if (e instanceof NoSuchFileException) {
            return new InputException(InputException.Kind.NOT_FOUND, "file not found");
        }
        if (e instanceof AccessDeniedException) {
            return new InputException(InputException.Kind.NOT_PERMITTED, "not readable (permission denied)");
        }
        String reason = e instanceof FileSystemException f && f.getReason() != null ? f.getReason() : e.getMessage();
        if (reason == null) {
            reason = e.getClass().getSimpleName();
        }
        return new InputException(InputException.Kind.FAILED, "not readable (" + Printable.escape(reason) + ")");
    }

    /** "16 MiB", "1 GiB", "20.5 MiB"; below a MiB exactly, "1025 bytes". */
    public static String size(long bytes) {
        long mib = 1L << 20, gib = 1L << 30;
        if (bytes >= gib) {
            return bytes % gib == 0 ? bytes / gib + " GiB" : String.format(Locale.ROOT, "%.1f GiB", (double) bytes / gib);
        }
        if (bytes >= mib) {
            return bytes % mib == 0 ? bytes / mib + " MiB" : String.format(Locale.ROOT, "%.1f MiB", (double) bytes / mib);
        }
        return bytes + (bytes == 1 ? " byte" : " bytes");
    }
}
