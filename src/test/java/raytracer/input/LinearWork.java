package raytracer.input;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.lang.management.ManagementFactory;
import java.util.Arrays;
import java.util.function.Consumer;

/**
 * The fuzz tests' check that reading an input costs work in proportion to its size. Work is
 * measured as the bytes the reading thread allocates: unlike time on a shared machine, that is
 * the same from run to run, and every quadratic defect found so far (rebuilding a message per
 * character, joining every formatted error into one string) was quadratic in allocation too.
 *
 * <p>An input {@code x} is read once as it is and once repeated {@code k} times to about
 * {@value #TARGET} bytes; the second read may allocate at most {@code 4 k} times what the first
 * did (at least {@value #PER_BYTE} bytes per byte of input), plus {@value #SLACK} bytes for the
 * parser's caches filling up. A reader quadratic in the input allocates about {@code k} times
 * more than that. When the repeated text's first read is over the bound it is read and measured
 * once more: work done once for it (a cache filled, a fuzzer's hook met for the first time) is
 * not counted twice, while work that grows with the input is over the bound every time.
 */
public final class LinearWork {

    /** The size an input is repeated to. */
    public static final int TARGET = 4096;
    /** Work per byte granted to any input, so that a tiny input's tiny cost is no tight bound. */
    public static final long PER_BYTE = 512;
    /** Allowance for caches that grow once (the parser's prediction cache), in bytes. */
    public static final long SLACK = 8L << 20;

    private static final com.sun.management.ThreadMXBean THREADS = threads();

    private LinearWork() {
    }

    private static com.sun.management.ThreadMXBean threads() {
        return ManagementFactory.getThreadMXBean() instanceof com.sun.management.ThreadMXBean t
                && t.isThreadAllocatedMemorySupported() ? t : null;
    }

    /** Bytes the current thread allocates while {@code read} reads {@code input}, or -1 if unknown. */
    public static long allocated(Consumer<byte[]> read, byte[] input) {
        if (THREADS == null) {
            return -1;
        }
        long before = THREADS.getCurrentThreadAllocatedBytes();
        read.accept(input);
        return THREADS.getCurrentThreadAllocatedBytes() - before;
    }

    /** Asserts that reading {@code input} repeated to {@value #TARGET} bytes is linear work (see the class). */
    public static void assertLinear(Consumer<byte[]> read, byte[] input) {
        if (THREADS == null || input.length == 0 || input.length > TARGET / 2) {
            return;
        }
        int k = TARGET / input.length;
        byte[] repeated = new byte[k * input.length];
        for (int i = 0; i < k; i++) {
            System.arraycopy(input, 0, repeated, i * input.length, input.length);
        }
        read.accept(input); // classes loaded, caches warmed
        long once = allocated(read, input);
        long bound = 4L * k * Math.max(once, PER_BYTE * input.length) + SLACK;
        long first = allocated(read, repeated);
        // Work done once, on the first read of the longer text only (caches filled for it, the
        // fuzzer's hooks met on new paths), is no growth: a reader that is not linear is over
        // the bound on the second read too.
        long repeatedWork = first <= bound ? first : allocated(read, repeated);
        assertTrue(repeatedWork <= bound, () -> "reading " + input.length + " bytes allocated " + once
                + " bytes, and reading them " + k + " times over allocated " + first + ", then " + repeatedWork
                + " (more than " + bound
                + "): work grows faster than the input; input: " + Arrays.toString(Arrays.copyOf(input, 200)));
    }
}
