package raytracer.image;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.util.SplittableRandom;
import javax.imageio.ImageIO;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.api.Test;

class PngEncoderTest {

    private static int[] decode(byte[] png, int width, int height) throws IOException {
        BufferedImage image = ImageIO.read(new ByteArrayInputStream(png));
        assertEquals(width, image.getWidth());
        assertEquals(height, image.getHeight());
        int[] rgb = image.getRGB(0, 0, width, height, null, 0, width);
        for (int i = 0; i < rgb.length; i++) {
            rgb[i] &= 0xFFFFFF;
        }
        return rgb;
    }

    /**
     * Random pixels (which do not compress, so the data spans several IDAT chunks at 400 x 300)
     * and smooth gradients (where the Up and Sub filters win on different rows) decode exactly.
     */
    @ParameterizedTest
    @CsvSource({"1, 1", "3, 1", "1, 4", "400, 300", "257, 19"})
    void decodesToTheSamePixels(int width, int height) throws IOException {
        SplittableRandom random = new SplittableRandom(width * 31L + height);
        for (boolean noise : new boolean[] {true, false}) {
            int[] rgb = new int[width * height];
            for (int y = 0; y < height; y++) {
                for (int x = 0; x < width; x++) {
                    rgb[y * width + x] = noise ? random.nextInt(1 << 24)
                            : (x & 0xFF) << 16 | (y & 0xFF) << 8 | ((x + y) & 0xFF);
                }
            }
            ByteArrayOutputStream out = new ByteArrayOutputStream();
            PngEncoder.write(rgb, width, height, out);
            assertArrayEquals(rgb, decode(out.toByteArray(), width, height), "noise " + noise);
        }
    }

    @Test
    void refusesPixelsOfTheWrongCount() {
        assertThrows(IllegalArgumentException.class, () -> PngEncoder.write(new int[5], 2, 3, new ByteArrayOutputStream()));
    }
}
