package raytracer.render;

/**
 * A rectangle of pixels rendered as one unit of work. Immutable.
 *
 * @param index position of the tile in the render order (0 first)
 */
public record Tile(int index, int x, int y, int width, int height) {
    public int pixelCount() {
        return width * height;
    }
}
