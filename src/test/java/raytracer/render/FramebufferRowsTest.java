package raytracer.render;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

/** Reading a row at once gives each pixel as it was written, from the part, the base or black. */
class FramebufferRowsTest {

    /** A value for channel {@code c} of pixel (x, y) that no other pixel or channel has. */
    private static double value(int x, int y, int c, double offset) {
        return offset + x * 0.001 + y * 0.1 + c * 0.0001;
    }

    @Test
    void rowsReadWhereThePartIsWhereItsBaseIsAndWhereNeitherIs() {
        Framebuffer base = new Framebuffer(10, 6);
        for (int y = 0; y < 6; y++) {
            for (int x = 0; x < 10; x++) {
                base.set(x, y, value(x, y, 0, 10), value(x, y, 1, 10), value(x, y, 2, 10));
            }
        }
        Region part = new Region(3, 1, 8, 4);
        Framebuffer withBase = new Framebuffer(10, 6, part, false, base);
        Framebuffer alone = new Framebuffer(10, 6, part, false, null);
        for (int y = 1; y < 4; y++) {
            for (int x = 3; x < 8; x++) {
                withBase.set(x, y, value(x, y, 0, 20), value(x, y, 1, 20), value(x, y, 2, 20));
                alone.set(x, y, value(x, y, 0, 20), value(x, y, 1, 20), value(x, y, 2, 20));
            }
        }
        double[] row = new double[3 * 12 + 3];
        for (int y = 0; y < 6; y++) {
            for (int[] span : new int[][] {{0, 10}, {3, 5}, {4, 2}, {6, 4}, {0, 1}}) {
                int x0 = span[0], n = span[1];
                withBase.getRow(x0, y, n, row, 3);
                for (int i = 0; i < n; i++) {
                    int x = x0 + i;
                    boolean inPart = x >= 3 && x < 8 && y >= 1 && y < 4;
                    for (int c = 0; c < 3; c++) {
                        assertEquals(value(x, y, c, inPart ? 20 : 10), row[3 + 3 * i + c], "(" + x + ", " + y + ")");
                    }
                }
                alone.getRow(x0, y, n, row, 0);
                for (int i = 0; i < n; i++) {
                    int x = x0 + i;
                    boolean inPart = x >= 3 && x < 8 && y >= 1 && y < 4;
                    for (int c = 0; c < 3; c++) {
                        assertEquals(inPart ? value(x, y, c, 20) : 0, row[3 * i + c], "(" + x + ", " + y + ")");
                    }
                }
            }
        }
    }
}
