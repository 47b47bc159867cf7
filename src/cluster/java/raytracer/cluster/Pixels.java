package raytracer.cluster;

import java.io.ByteArrayOutputStream;
import java.util.zip.DataFormatException;
import java.util.zip.Deflater;
import java.util.zip.Inflater;

/**
 * 8-bit pixels as they travel from an executor to the driver: three bytes per pixel, red, green,
 * blue, row by row, deflated (rendered images shrink several times, and the wire and the driver's
 * result limit carry less). Stateless.
 */
final class Pixels {

    private Pixels() {
    }

    /** Packs {@code rgb} ({@code 0xRRGGBB} per pixel). */
    static byte[] pack(int[] rgb) {
        byte[] raw = new byte[3 * rgb.length];
        for (int i = 0; i < rgb.length; i++) {
            raw[3 * i] = (byte) (rgb[i] >>> 16);
            raw[3 * i + 1] = (byte) (rgb[i] >>> 8);
            raw[3 * i + 2] = (byte) rgb[i];
        }
        Deflater deflater = new Deflater(Deflater.BEST_SPEED);
        try {
            deflater.setInput(raw);
            deflater.finish();
            ByteArrayOutputStream out = new ByteArrayOutputStream(raw.length / 4 + 64);
            byte[] buffer = new byte[1 << 16];
            while (!deflater.finished()) {
                out.write(buffer, 0, deflater.deflate(buffer));
            }
            return out.toByteArray();
        } finally {
            deflater.end();
        }
    }

    /** The {@code count} pixels packed in {@code packed}, as {@code 0xRRGGBB}. */
    static int[] unpack(byte[] packed, int count) {
        byte[] raw = new byte[3 * count];
        Inflater inflater = new Inflater();
        try {
            inflater.setInput(packed);
            int n = 0;
            while (n < raw.length) {
                int got = inflater.inflate(raw, n, raw.length - n);
                if (got == 0 && (inflater.finished() || inflater.needsInput())) {
                    break;
                }
                n += got;
            }
            if (n != raw.length || !inflater.finished()) {
                throw new IllegalArgumentException("the pixels of a task are cut short: " + n + " of " + raw.length + " bytes");
            }
        } catch (DataFormatException e) {
            throw new IllegalArgumentException("the pixels of a task are damaged: " + e.getMessage(), e);
        } finally {
            inflater.end();
        }
        int[] rgb = new int[count];
        for (int i = 0; i < count; i++) {
            rgb[i] = (raw[3 * i] & 0xFF) << 16 | (raw[3 * i + 1] & 0xFF) << 8 | (raw[3 * i + 2] & 0xFF);
        }
        return rgb;
    }
}
