package raytracer.ui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Cursor;
import java.awt.Dimension;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.RenderingHints;
import java.awt.TexturePaint;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.awt.geom.Point2D;
import java.awt.image.BufferedImage;
import java.util.Collection;
import java.util.List;
import java.util.function.Supplier;
import javax.swing.JComponent;
import javax.swing.UIManager;
import raytracer.render.Tile;

/**
 * Shows the image being rendered: fitted to the component or at any zoom (the mouse wheel zooms
 * about the pointer), panned by dragging. Pixels not rendered yet show a checkerboard (or, while
 * a render of the same size replaces an older image, the older image dimmed); tiles being
 * rendered are marked with corner brackets; the inspected pixel is outlined. Reports the pixel
 * under the pointer and clicks on pixels to its {@link Listener}.
 *
 * <p>Used on the event thread only.
 */
final class ImageView extends JComponent {

    /** What the view tells the window. Called on the event thread. */
    interface Listener {
        /** The pointer is over pixel (x, y), or has left the image (x = y = -1). */
        void hovered(int x, int y);

        /** Pixel (x, y) was clicked (a press and release without dragging). */
        void clicked(int x, int y);

        /** The zoom or the fit mode changed. */
        void zoomChanged();
    }

    static final double MIN_SCALE = 1.0 / 32, MAX_SCALE = 64;
    private static final double WHEEL_STEP = 1.25;
    private static final int DRAG_SLOP = 3;
    private static final Color TILE_MARK = new Color(0xFF, 0x9F, 0x1C);
    private static final Color INSPECT_MARK = new Color(0x00, 0xE5, 0xFF);

    private BufferedImage image;
    private BufferedImage underlay;
    private Supplier<Collection<Tile>> activeTiles = List::of;
    private Point inspected;
    private boolean fit = true;
    private double scale = 1;
    /** The image point shown at the centre of the component when not fitting. */
    private double centreX, centreY;
    private Listener listener;
    private String emptyText = "";
    private final TexturePaint checker;

    ImageView() {
        setName("imageView");
        setOpaque(true);
        setFocusable(true);
        setPreferredSize(new Dimension(720, 540));
        checker = checkerboard();
        MouseAdapter mouse = new MouseAdapter() {
            private Point press, last;
            private boolean dragged;

            @Override
            public void mousePressed(MouseEvent e) {
                requestFocusInWindow();
                press = last = e.getPoint();
                dragged = false;
            }

            @Override
            public void mouseDragged(MouseEvent e) {
                if (press == null || image == null) {
                    return;
                }
                if (!dragged && press.distance(e.getPoint()) > DRAG_SLOP) {
                    dragged = true;
                    setCursor(Cursor.getPredefinedCursor(Cursor.MOVE_CURSOR));
                }
                if (dragged) {
                    panBy(e.getX() - last.x, e.getY() - last.y);
                }
                last = e.getPoint();
                hover(e);
            }

            @Override
            public void mouseReleased(MouseEvent e) {
                if (press != null && !dragged && e.getButton() == MouseEvent.BUTTON1) {
                    Point p = pixelAt(e.getX(), e.getY());
                    if (p != null && listener != null) {
                        listener.clicked(p.x, p.y);
                    }
                }
                press = null;
                setCursor(Cursor.getDefaultCursor());
            }

            @Override
            public void mouseMoved(MouseEvent e) {
                hover(e);
            }

            @Override
            public void mouseExited(MouseEvent e) {
                if (listener != null) {
                    listener.hovered(-1, -1);
                }
            }

            @Override
            public void mouseWheelMoved(MouseWheelEvent e) {
                if (image == null) {
                    return;
                }
                double factor = Math.pow(WHEEL_STEP, -e.getPreciseWheelRotation());
                zoomAbout(scale() * factor, e.getX(), e.getY());
            }

            private void hover(MouseEvent e) {
                if (listener != null) {
                    Point p = pixelAt(e.getX(), e.getY());
                    listener.hovered(p == null ? -1 : p.x, p == null ? -1 : p.y);
                }
            }
        };
        addMouseListener(mouse);
        addMouseMotionListener(mouse);
        addMouseWheelListener(mouse);
    }

    void setListener(Listener listener) {
        this.listener = listener;
    }

    /** The text shown when there is no image. */
    void setEmptyText(String text) {
        this.emptyText = text;
        repaint();
    }

    /**
     * Shows {@code image} (ARGB; alpha 0 where nothing is rendered yet), with {@code underlay}
     * (or null) dimmed beneath it, and marks the tiles {@code active} returns.
     */
    void show(BufferedImage image, BufferedImage underlay, Supplier<Collection<Tile>> active) {
        boolean sameSize = this.image != null && image != null && this.image.getWidth() == image.getWidth()
                && this.image.getHeight() == image.getHeight();
        this.image = image;
        this.underlay = underlay;
        this.activeTiles = active == null ? List::of : active;
        if (!sameSize) {
            inspected = null;
            if (image != null) {
                centreX = image.getWidth() / 2.0;
                centreY = image.getHeight() / 2.0;
            }
        }
        repaint();
        if (listener != null) {
            listener.zoomChanged();
        }
    }

    void clearUnderlay() {
        underlay = null;
        repaint();
    }

    BufferedImage image() {
        return image;
    }

    /** Outlines pixel {@code p} (null: none). */
    void setInspected(Point p) {
        inspected = p;
        repaint();
    }

    boolean isFit() {
        return fit;
    }

    /** Screen pixels per image pixel. */
    double scale() {
        if (!fit || image == null) {
            return scale;
        }
        double s = Math.min(getWidth() / (double) image.getWidth(), getHeight() / (double) image.getHeight());
        return s > 0 ? s : 1;
    }

    void fitToWindow() {
        fit = true;
        if (image != null) {
            centreX = image.getWidth() / 2.0;
            centreY = image.getHeight() / 2.0;
        }
        repaint();
        zoomChanged();
    }

    void actualSize() {
        zoomTo(1);
    }

    void zoomIn() {
        zoomTo(scale() * WHEEL_STEP);
    }

    void zoomOut() {
        zoomTo(scale() / WHEEL_STEP);
    }

    private void zoomTo(double s) {
        zoomAbout(s, getWidth() / 2.0, getHeight() / 2.0);
    }

    /** Zooms so that the image point under screen point (sx, sy) stays there. */
    void zoomAbout(double s, double sx, double sy) {
        if (image == null) {
            return;
        }
        Point2D.Double p = toImage(sx, sy);
        double next = Math.max(MIN_SCALE, Math.min(MAX_SCALE, s));
        fit = false;
        scale = next;
        centreX = p.x - (sx - getWidth() / 2.0) / next;
        centreY = p.y - (sy - getHeight() / 2.0) / next;
        repaint();
        zoomChanged();
    }

    private void panBy(int dx, int dy) {
        if (fit) {
            scale = scale();
            fit = false;
            zoomChanged();
        }
        centreX -= dx / scale;
        centreY -= dy / scale;
        repaint();
    }

    private void zoomChanged() {
        if (listener != null) {
            listener.zoomChanged();
        }
    }

    /** Screen position of image point (0, 0). */
    private Point2D.Double origin() {
        double s = scale();
        double cx = fit ? image.getWidth() / 2.0 : centreX, cy = fit ? image.getHeight() / 2.0 : centreY;
        // whole screen pixels, so that pixel edges do not shimmer while panning
        return new Point2D.Double(Math.round(getWidth() / 2.0 - cx * s), Math.round(getHeight() / 2.0 - cy * s));
    }

    private Point2D.Double toImage(double sx, double sy) {
        Point2D.Double o = origin();
        double s = scale();
        return new Point2D.Double((sx - o.x) / s, (sy - o.y) / s);
    }

    /** The image pixel under screen point (sx, sy), or null outside the image. */
    Point pixelAt(int sx, int sy) {
        if (image == null) {
            return null;
        }
        Point2D.Double p = toImage(sx + 0.5, sy + 0.5);
        int x = (int) Math.floor(p.x), y = (int) Math.floor(p.y);
        return x >= 0 && y >= 0 && x < image.getWidth() && y < image.getHeight() ? new Point(x, y) : null;
    }

    /** Screen rectangle covering image rectangle (x, y, w, h). */
    Rectangle toScreen(int x, int y, int w, int h) {
        Point2D.Double o = origin();
        double s = scale();
        int x0 = (int) Math.floor(o.x + x * s), y0 = (int) Math.floor(o.y + y * s);
        int x1 = (int) Math.ceil(o.x + (x + w) * s), y1 = (int) Math.ceil(o.y + (y + h) * s);
        return new Rectangle(x0, y0, x1 - x0, y1 - y0);
    }

    /** Asks for a repaint of image rectangle (x, y, w, h) and the tile marks around it. */
    void repaintImageArea(int x, int y, int w, int h) {
        if (image == null) {
            return;
        }
        Rectangle r = toScreen(x, y, w, h);
        r.grow(3, 3);
        repaint(r);
    }

    @Override
    protected void paintComponent(Graphics g0) {
        Graphics2D g = (Graphics2D) g0.create();
        try {
            g.setColor(background());
            g.fillRect(0, 0, getWidth(), getHeight());
            if (image == null) {
                paintEmpty(g);
                return;
            }
            Rectangle r = toScreen(0, 0, image.getWidth(), image.getHeight());
            g.setPaint(checker);
            g.fill(r);
            double s = scale();
            g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, s >= 1
                    ? RenderingHints.VALUE_INTERPOLATION_NEAREST_NEIGHBOR : RenderingHints.VALUE_INTERPOLATION_BILINEAR);
            if (underlay != null) {
                g.drawImage(underlay, r.x, r.y, r.width, r.height, null);
                g.setColor(new Color(0, 0, 0, 140));
                g.fill(r);
            }
            g.drawImage(image, r.x, r.y, r.width, r.height, null);
            paintTileMarks(g);
            if (inspected != null) {
                Rectangle p = toScreen(inspected.x, inspected.y, 1, 1);
                p.grow(2, 2);
                g.setStroke(new BasicStroke(2));
                g.setColor(Color.BLACK);
                g.drawRect(p.x - 1, p.y - 1, p.width + 2, p.height + 2);
                g.setColor(INSPECT_MARK);
                g.drawRect(p.x, p.y, p.width, p.height);
            }
        } finally {
            g.dispose();
        }
    }

    private void paintTileMarks(Graphics2D g) {
        Collection<Tile> tiles = activeTiles.get();
        if (tiles.isEmpty()) {
            return;
        }
        g.setStroke(new BasicStroke(2));
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_OFF);
        for (Tile t : tiles) {
            Rectangle r = toScreen(t.x(), t.y(), t.width(), t.height());
            int arm = Math.max(3, Math.min(10, Math.min(r.width, r.height) / 3));
            int x0 = r.x + 1, y0 = r.y + 1, x1 = r.x + r.width - 2, y1 = r.y + r.height - 2;
            g.setColor(TILE_MARK);
            g.drawLine(x0, y0, x0 + arm, y0);
            g.drawLine(x0, y0, x0, y0 + arm);
            g.drawLine(x1, y0, x1 - arm, y0);
            g.drawLine(x1, y0, x1, y0 + arm);
            g.drawLine(x0, y1, x0 + arm, y1);
            g.drawLine(x0, y1, x0, y1 - arm);
            g.drawLine(x1, y1, x1 - arm, y1);
            g.drawLine(x1, y1, x1, y1 - arm);
        }
    }

    private void paintEmpty(Graphics2D g) {
        if (emptyText.isEmpty()) {
            return;
        }
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        Font f = getFont() != null ? getFont().deriveFont(Font.PLAIN, getFont().getSize2D() * 1.2f) : null;
        if (f != null) {
            g.setFont(f);
        }
        g.setColor(new Color(0x9A, 0xA0, 0xA6));
        FontMetrics fm = g.getFontMetrics();
        String[] lines = emptyText.split("\n");
        int y = (getHeight() - lines.length * fm.getHeight()) / 2 + fm.getAscent();
        for (String line : lines) {
            g.drawString(line, (getWidth() - fm.stringWidth(line)) / 2, y);
            y += fm.getHeight();
        }
    }

    private static Color background() {
        Color c = UIManager.getColor("raytracer.imageBackground");
        return c != null ? c : new Color(0x2B, 0x2D, 0x30);
    }

    private static TexturePaint checkerboard() {
        int n = 8;
        BufferedImage t = new BufferedImage(2 * n, 2 * n, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = t.createGraphics();
        g.setColor(new Color(0x3C, 0x3F, 0x41));
        g.fillRect(0, 0, 2 * n, 2 * n);
        g.setColor(new Color(0x45, 0x48, 0x4A));
        g.fillRect(0, 0, n, n);
        g.fillRect(n, n, n, n);
        g.dispose();
        return new TexturePaint(t, new Rectangle(0, 0, 2 * n, 2 * n));
    }
}
