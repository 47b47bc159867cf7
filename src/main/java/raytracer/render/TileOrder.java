package raytracer.render;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;

/**
 * Cuts an image into tiles and orders them from the centre outward, so that the part of the
 * picture a viewer looks at first appears first (as POV-Ray and Sunflow do). Stateless.
 */
public final class TileOrder {

    public static final int DEFAULT_TILE_SIZE = 32;

    private TileOrder() {
    }

    public static List<Tile> centreOut(int width, int height, int size) {
        record Cell(int x, int y, int w, int h, double d2) {
        }
        List<Cell> cells = new ArrayList<>();
        double cx = width / 2.0, cy = height / 2.0;
        for (int y = 0; y < height; y += size) {
            for (int x = 0; x < width; x += size) {
                int w = Math.min(size, width - x), h = Math.min(size, height - y);
                double dx = x + w / 2.0 - cx, dy = y + h / 2.0 - cy;
                cells.add(new Cell(x, y, w, h, dx * dx + dy * dy));
            }
        }
        // Stable sort: equal distances keep row-major order, so the order is deterministic.
        cells.sort(Comparator.comparingDouble(Cell::d2));
        List<Tile> tiles = new ArrayList<>(cells.size());
        for (Cell c : cells) {
            tiles.add(new Tile(tiles.size(), c.x, c.y, c.w, c.h));
        }
        return List.copyOf(tiles);
    }
}
