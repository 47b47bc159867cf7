package raytracer.image;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Transparency;
import java.awt.color.ColorSpace;
import java.awt.image.BufferedImage;
import java.awt.image.ComponentColorModel;
import java.awt.image.DataBuffer;
import java.awt.image.Raster;
import java.awt.image.WritableRaster;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.util.Iterator;
import java.util.Random;
import javax.imageio.IIOImage;
import javax.imageio.ImageIO;
import javax.imageio.ImageTypeSpecifier;
import javax.imageio.ImageWriteParam;
import javax.imageio.ImageWriter;
import javax.imageio.stream.MemoryCacheImageOutputStream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.junit.jupiter.api.Test;

/**
 * The PNG writer of the project against the JDK's own PNG writer and reader, which share no code
 * with it: for the images the program writes, the same file byte for byte (both write unfiltered
 * rows deflated by zlib at the same level), and for the others the same pixels once decoded.
 */
class PngImageWriterTest {

    private static ImageWriter writer(String classPrefix) {
        for (Iterator<ImageWriter> it = ImageIO.getImageWritersByFormatName("png"); it.hasNext(); ) {
            ImageWriter w = it.next();
            if (w.getClass().getName().startsWith(classPrefix)) {
                return w;
            }
        }
        throw new AssertionError("no PNG writer " + classPrefix + " registered");
    }

    private static byte[] encode(ImageWriter w, java.awt.image.RenderedImage image, float quality) throws IOException {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (MemoryCacheImageOutputStream out = new MemoryCacheImageOutputStream(bytes)) {
            w.setOutput(out);
            ImageWriteParam p = w.getDefaultWriteParam();
            if (quality >= 0) {
                p.setCompressionMode(ImageWriteParam.MODE_EXPLICIT);
                p.setCompressionQuality(quality);
            }
            w.write(null, new IIOImage(image, null, null), p);
        } finally {
            w.dispose();
        }
        return bytes.toByteArray();
    }

    /** An image with a component colour model, as the program's rows are: random smooth-ish samples. */
    private static BufferedImage component(int w, int h, int bits, boolean alpha, long seed) {
        ComponentColorModel cm = new ComponentColorModel(ColorSpace.getInstance(ColorSpace.CS_sRGB), alpha, false,
                alpha ? Transparency.TRANSLUCENT : Transparency.OPAQUE,
                bits == 8 ? DataBuffer.TYPE_BYTE : DataBuffer.TYPE_USHORT);
        WritableRaster r = cm.createCompatibleWritableRaster(w, h);
        Random rnd = new Random(seed);
        int max = (1 << bits) - 1;
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                for (int b = 0; b < r.getNumBands(); b++) {
                    // runs of equal values and noise, so that deflate has something to find
                    r.setSample(x, y, b, rnd.nextInt(4) == 0 ? rnd.nextInt(max + 1) : (x / 7 * 13 + y * 5 + b * 31) & max);
                }
            }
        }
        return new BufferedImage(cm, r, false, null);
    }

    @ParameterizedTest
    @ValueSource(strings = {"8 rgb", "8 rgba", "16 rgb", "16 rgba"})
    void writesTheJdkWritersFileByteForByte(String kind) throws IOException {
        int bits = Integer.parseInt(kind.split(" ")[0]);
        boolean alpha = kind.endsWith("rgba");
        BufferedImage image = component(97, 61, bits, alpha, bits * 10 + (alpha ? 1 : 0));
        for (float quality : new float[] {0.75f, 0f, 0.25f, 0.5f, 0.6f, 0.95f, 1f}) {
            byte[] ours = encode(writer("raytracer."), image, quality);
            byte[] jdk = encode(writer("com.sun.imageio."), image, quality);
            assertArrayEquals(jdk, ours, kind + " at quality " + quality);
        }
        assertArrayEquals(encode(writer("com.sun.imageio."), image, -1), encode(writer("raytracer."), image, -1),
                kind + " at the default level");
    }

    @ParameterizedTest
    @ValueSource(ints = {BufferedImage.TYPE_INT_RGB, BufferedImage.TYPE_3BYTE_BGR, BufferedImage.TYPE_INT_ARGB,
            BufferedImage.TYPE_4BYTE_ABGR})
    void standardImagesDecodeToTheirOwnPixels(int type) throws IOException {
        // 40 rows: more than two bands of rows read from the image, the last one short.
        BufferedImage image = new BufferedImage(33, 40, type);
        Random rnd = new Random(type);
        boolean alpha = image.getColorModel().hasAlpha();
        for (int y = 0; y < 40; y++) {
            for (int x = 0; x < 33; x++) {
                int rgb = rnd.nextInt() & 0xffffff;
                image.setRGB(x, y, alpha ? rgb | (rnd.nextInt(256) << 24) : rgb);
            }
        }
        byte[] file = encode(writer("raytracer."), image, 0.75f);
        BufferedImage back = ImageIO.read(new ByteArrayInputStream(file));
        assertEquals(alpha, back.getColorModel().hasAlpha());
        for (int y = 0; y < 40; y++) {
            for (int x = 0; x < 33; x++) {
                int expected = image.getRGB(x, y), got = back.getRGB(x, y);
                assertEquals(alpha ? expected : expected | 0xff000000, got, "pixel " + x + "," + y);
            }
        }
        // The header says what was asked: 8 bits a sample, colour type 2 (RGB) or 6 (RGBA).
        assertEquals(8, file[24]);
        assertEquals(alpha ? 6 : 2, file[25]);
    }

    @Test
    void sixteenBitSamplesAreKeptExactly() throws IOException {
        BufferedImage image = component(19, 23, 16, false, 5);
        BufferedImage back = ImageIO.read(new ByteArrayInputStream(encode(writer("raytracer."), image, 0.75f)));
        Raster a = image.getRaster(), b = back.getRaster();
        assertEquals(16, back.getColorModel().getComponentSize(0));
        for (int y = 0; y < 23; y++) {
            for (int x = 0; x < 19; x++) {
                assertArrayEquals(a.getPixel(x, y, (int[]) null), b.getPixel(x, y, (int[]) null), x + "," + y);
            }
        }
    }

    @Test
    void leavesGreyPaletteAndPremultipliedImagesToTheJdkWriter() throws IOException {
        PngImageWriterSpi spi = new PngImageWriterSpi();
        for (int type : new int[] {BufferedImage.TYPE_BYTE_GRAY, BufferedImage.TYPE_USHORT_GRAY,
                BufferedImage.TYPE_BYTE_INDEXED, BufferedImage.TYPE_INT_ARGB_PRE, BufferedImage.TYPE_BYTE_BINARY}) {
            assertFalse(spi.canEncodeImage(ImageTypeSpecifier.createFromBufferedImageType(type)), "type " + type);
            BufferedImage image = new BufferedImage(5, 4, type);
            image.setRGB(2, 1, 0xffffffff);
            ByteArrayOutputStream out = new ByteArrayOutputStream();
            assertTrue(ImageIO.write(image, "png", out), "type " + type);
            assertEquals(0xffffffff, ImageIO.read(new ByteArrayInputStream(out.toByteArray())).getRGB(2, 1));
        }
        assertTrue(spi.canEncodeImage(ImageTypeSpecifier.createFromBufferedImageType(BufferedImage.TYPE_INT_RGB)));
    }

    @Test
    void aFailingStreamGivesTheStreamsIOException() {
        IOException full = new IOException("disk full");
        OutputStream failing = new OutputStream() {
            private int n;

            @Override
            public void write(int b) throws IOException {
                if (++n > 1000) {
                    throw full;
                }
            }
        };
        ImageWriter w = writer("raytracer.");
        IOException e = assertThrows(IOException.class, () -> {
            try (MemoryCacheImageOutputStream out = new MemoryCacheImageOutputStream(failing)) {
                w.setOutput(out);
                w.write(component(300, 300, 8, false, 9));
                out.flush();
            }
        });
        Throwable root = e;
        while (root.getCause() != null && root != full) {
            root = root.getCause();
        }
        assertInstanceOf(IOException.class, e);
        assertEquals("disk full", root.getMessage());
    }
}
