package raytracer.input;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.zip.GZIPOutputStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The one place that reads input files: kinds refused before reading, sizes bounded, reasons in words. */
class InputFilesTest {

    private static final InputFiles.Limit KIB = new InputFiles.Limit(1024, "a test file");

    @TempDir
    Path dir;

    private static InputException refused(ThrowingRead read) {
        return assertThrows(InputException.class, read::run);
    }

    private interface ThrowingRead {
        void run() throws InputException;
    }

    @Test
    void aRegularFileIsReadAndRecorded() throws Exception {
        Path a = Files.writeString(dir.resolve("a.txt"), "hello");
        Path b = Files.write(dir.resolve("b.bin"), new byte[] {1, 2, 3});
        InputFiles inputs = new InputFiles();
        assertEquals("hello", inputs.readText(a, KIB));
        assertArrayEquals(new byte[] {1, 2, 3}, inputs.readBytes(b, KIB));
        assertEquals(List.of(a, b), inputs.files());
    }

    @Test
    void aFileAtTheLimitIsReadAndOneByteMoreIsRefusedFromItsSize() throws Exception {
        Path at = Files.write(dir.resolve("at"), new byte[1024]);
        Path over = Files.write(dir.resolve("over"), new byte[1025]);
        InputFiles inputs = new InputFiles();
        assertEquals(1024, inputs.readBytes(at, KIB).length);
        InputException e = refused(() -> inputs.readBytes(over, KIB));
        assertEquals(InputException.Kind.TOO_LARGE, e.kind());
        assertEquals("it is 1025 bytes, more than the 1024 bytes a test file may have", e.getMessage());
        assertEquals(List.of(at), inputs.files()); // refused before it was opened
    }

    @Test
    void foldersDevicesAndPipesAreRefusedByTheirKind() throws Exception {
        InputFiles inputs = new InputFiles();
        assertEquals("it is a folder, not a file", refused(() -> inputs.readBytes(dir, KIB)).getMessage());
        assertEquals("file not found", refused(() -> inputs.readBytes(dir.resolve("none"), KIB)).getMessage());
        assertEquals(InputException.Kind.NOT_FOUND, refused(() -> inputs.readBytes(dir.resolve("none"), KIB)).kind());
        assumeTrue(Files.exists(Path.of("/dev/zero")), "no /dev/zero here");
        assertEquals("it is a character device, not a regular file",
                refused(() -> inputs.readBytes(Path.of("/dev/zero"), KIB)).getMessage());
        assertEquals(List.of(), inputs.files());
    }

    @Test
    void theLiveFilesOfProcAreRefused() {
        Path environ = Path.of("/proc/self/environ");
        assumeTrue(Files.isRegularFile(environ), "no /proc here");
        InputException e = refused(() -> new InputFiles().readBytes(environ, KIB));
        assertEquals(InputException.Kind.NOT_A_FILE, e.kind());
        assertEquals("it is not a regular file of data: it lies in the system's proc file system, which holds live "
                + "data of the running system", e.getMessage());
    }

    @Test
    void gzipIsBoundedByItsDecompressedSize() throws Exception {
        // 4 KiB of zeros compress to a few dozen bytes: the limit is on what they decompress to.
        Path bomb = Files.write(dir.resolve("zeros.gz"), gzip(new byte[4096]));
        assertEquals(true, Files.size(bomb) < 1024);
        InputException e = refused(() -> new InputFiles().readGunzipped(bomb, KIB));
        assertEquals(InputException.Kind.TOO_LARGE, e.kind());
        assertEquals("it decompresses to more than the 1024 bytes a test file may have", e.getMessage());
        Path small = Files.write(dir.resolve("small.gz"), gzip("v 0 0 0\n".getBytes(StandardCharsets.US_ASCII)));
        assertEquals("v 0 0 0\n", new String(new InputFiles().readGunzipped(small, KIB), StandardCharsets.US_ASCII));
    }

    @Test
    void brokenGzipSaysWhatIsWrongWithIt() throws Exception {
        byte[] whole = gzip("v 0 0 0\nv 1 0 0\n".getBytes(StandardCharsets.US_ASCII));
        Path empty = Files.write(dir.resolve("empty.gz"), new byte[0]);
        Path truncated = Files.write(dir.resolve("cut.gz"), java.util.Arrays.copyOf(whole, whole.length - 10));
        Path plain = Files.writeString(dir.resolve("plain.gz"), "v 0 0 0\n");
        InputFiles inputs = new InputFiles();
        assertEquals("it is empty, and a .gz file must hold gzip data",
                refused(() -> inputs.readGunzipped(empty, KIB)).getMessage());
        assertEquals("its gzip data is truncated: the file ends before the compressed data does",
                refused(() -> inputs.readGunzipped(truncated, KIB)).getMessage());
        assertEquals("its name ends in .gz but it holds no gzip data",
                refused(() -> inputs.readGunzipped(plain, KIB)).getMessage());
    }

    @Test
    void textMustBeUtf8() throws IOException {
        Path bad = Files.write(dir.resolve("bad.txt"), new byte[] {'a', (byte) 0xff});
        InputException e = refused(() -> new InputFiles().readText(bad, KIB));
        assertEquals(InputException.Kind.MALFORMED, e.kind());
        assertEquals("not a text file in UTF-8", e.getMessage());
    }

    @Test
    void sizesAreWrittenForPeople() {
        assertEquals("16 MiB", InputFiles.size(16L << 20));
        assertEquals("1 GiB", InputFiles.size(1L << 30));
        assertEquals("1.5 GiB", InputFiles.size(3L << 29));
        assertEquals("20.5 MiB", InputFiles.size(41L << 19));
        assertEquals("300 bytes", InputFiles.size(300));
    }

    @Test
    void printableEscapesControlCharactersAndCutsLongText() {
        assertEquals("a\\x1b[2Jb\\x07\\x09\\u202e", Printable.escape("a\u001b[2Jb\u0007\t\u202e"));
        assertEquals("no change: \u00e9\uD83D\uDE00", Printable.escape("no change: \u00e9\uD83D\uDE00"));
        assertEquals("lone \\ud83d", Printable.escape("lone \uD83D"));
        assertEquals("abc...", Printable.cut("abcdef", 3));
        assertEquals("\uD83D\uDE00\uD83D\uDE00...", Printable.cut("\uD83D\uDE00".repeat(5), 2));
        assertEquals("abcdef", Printable.cut("abcdef", 6));
        assertEquals("ab...yz", Printable.shorten("abcdefghijklmnopqrstuvwxyz", 7));
    }

    private static byte[] gzip(byte[] data) throws IOException {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (OutputStream out = new GZIPOutputStream(bytes)) {
            out.write(data);
        }
        return bytes.toByteArray();
    }
}
