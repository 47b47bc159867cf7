package raytracer.image;

import java.io.DataOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.util.zip.CRC32;
import java.util.zip.Deflater;
import java.util.zip.DeflaterOutputStream;

/**
 * A small PNG encoder for 8-bit RGB pixels (colour type 2, bit depth 8, no interlace, no
 * ancillary chunks), written for the renderer's output: it needs no AWT or ImageIO classes,
 * whose loading and first, interpreted runs took most of the time of writing one picture in a
 * fresh process. Each row is filtered with whichever of the Sub and Up filters gives the smaller
 * sum of absolute filtered bytes, then the rows are deflated. Any PNG reader decodes exactly the
 * pixels given. Stateless; safe to call from any thread.
 */
final class PngEncoder {

    private static final byte[] SIGNATURE = {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    private static final int FILTER_SUB = 1, FILTER_UP = 2;

    private PngEncoder() {
    }

    /** Writes the {@code width x height} pixels {@code rgb} (0xRRGGBB, row by row) as a PNG file to {@code out}. */
    static void write(int[] rgb, int width, int height, OutputStream out) throws IOException {
        if (width <= 0 || height <= 0 || rgb.length != width * height) {
            throw new IllegalArgumentException("pixels do not match " + width + " x " + height);
        }
        out.write(SIGNATURE);
        byte[] header = new byte[13];
        putInt(header, 0, width);
        putInt(header, 4, height);
        header[8] = 8; // bit depth
        header[9] = 2; // colour type: truecolour
        chunk(out, "IHDR", header, header.length);

        ChunkStream idat = new ChunkStream(out, "IDAT");
        Deflater deflater = new Deflater(Deflater.DEFAULT_COMPRESSION);
        try (DeflaterOutputStream z = new DeflaterOutputStream(idat, deflater, 1 << 16)) {
            int n = 3 * width;
            byte[] prev = new byte[n], cur = new byte[n], sub = new byte[n + 1], up = new byte[n + 1];
            for (int y = 0; y < height; y++) {
                for (int x = 0, o = y * width; x < width; x++) {
                    int p = rgb[o + x];
                    cur[3 * x] = (byte) (p >>> 16);
                    cur[3 * x + 1] = (byte) (p >>> 8);
                    cur[3 * x + 2] = (byte) p;
                }
                sub[0] = FILTER_SUB;
                up[0] = FILTER_UP;
                long sumSub = 0, sumUp = 0;
                for (int i = 0; i < n; i++) {
                    byte s = (byte) (cur[i] - (i >= 3 ? cur[i - 3] : 0));
                    byte u = (byte) (cur[i] - prev[i]);
                    sub[i + 1] = s;
                    up[i + 1] = u;
                    sumSub += Math.abs(s);
                    sumUp += Math.abs(u);
                }
                z.write(sumUp < sumSub ? up : sub, 0, n + 1);
                byte[] t = prev;
                prev = cur;
                cur = t;
            }
        } finally {
            deflater.end();
        }
        idat.flushChunk();
        chunk(out, "IEND", new byte[0], 0);
    }

    private static void putInt(byte[] b, int o, int v) {
        b[o] = (byte) (v >>> 24);
        b[o + 1] = (byte) (v >>> 16);
        b[o + 2] = (byte) (v >>> 8);
        b[o + 3] = (byte) v;
    }

    private static void chunk(OutputStream out, String type, byte[] data, int length) throws IOException {
        byte[] t = type.getBytes(StandardCharsets.US_ASCII);
        CRC32 crc = new CRC32();
        crc.update(t);
        crc.update(data, 0, length);
        DataOutputStream d = new DataOutputStream(out);
        d.writeInt(length);
        d.write(t);
        d.write(data, 0, length);
        d.writeInt((int) crc.getValue());
        d.flush();
    }

    /** Collects deflated bytes and writes them out as chunks of up to 256 KiB; close() does not close the target. */
    private static final class ChunkStream extends OutputStream {
        private final OutputStream out;
        private final String type;
        private final byte[] buf = new byte[1 << 18];
        private int size;

        ChunkStream(OutputStream out, String type) {
            this.out = out;
            this.type = type;
        }

        @Override
        public void write(int b) throws IOException {
            if (size == buf.length) {
                flushChunk();
            }
            buf[size++] = (byte) b;
        }

        @Override
        public void write(byte[] b, int off, int len) throws IOException {
            while (len > 0) {
                if (size == buf.length) {
                    flushChunk();
                }
                int k = Math.min(len, buf.length - size);
                System.arraycopy(b, off, buf, size, k);
                size += k;
                off += k;
                len -= k;
            }
        }

        void flushChunk() throws IOException {
            if (size > 0) {
                chunk(out, type, buf, size);
                size = 0;
            }
        }

        @Override
        public void close() {
            // the chunks are flushed by the encoder; the file stays open
        }
    }
}
