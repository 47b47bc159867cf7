package raytracer.ui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Component;
import java.awt.Font;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Arc2D;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Path2D;
import java.awt.geom.RoundRectangle2D;
import javax.swing.Icon;
import javax.swing.UIManager;

/**
 * The toolbar's and menus' icons, drawn as vector shapes so that they stay sharp at any scale
 * and follow the look and feel's colours. Immutable.
 */
final class Icons implements Icon {

    enum Shape {
        OPEN, RELOAD, SAVE_SCENE, SAVE_IMAGE, RENDER, CANCEL, SETTINGS, FIT, ACTUAL, ZOOM_IN, ZOOM_OUT,
        /** The frame bar's: play, pause, a frame back and forward, the first and the last frame, every frame. */
        PLAY, PAUSE, PREVIOUS, NEXT, FIRST, LAST, RENDER_ANIMATION
    }

    private static final Color RENDER_GREEN = new Color(0x2E, 0xA0, 0x43);
    private static final Color CANCEL_RED = new Color(0xD9, 0x3F, 0x3F);

    private final Shape shape;
    private final int size;

    private Icons(Shape shape, int size) {
        this.shape = shape;
        this.size = size;
    }

    static Icon of(Shape shape) {
        return new Icons(shape, 16);
    }

    @Override
    public int getIconWidth() {
        return size;
    }

    @Override
    public int getIconHeight() {
        return size;
    }

    @Override
    public void paintIcon(Component c, Graphics g0, int x, int y) {
        Graphics2D g = (Graphics2D) g0.create();
        try {
            g.translate(x, y);
            g.scale(size / 16.0, size / 16.0);
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
            boolean enabled = c == null || c.isEnabled();
            Color fg = UIManager.getColor(enabled ? "Label.foreground" : "Label.disabledForeground");
            if (fg == null) {
                fg = enabled ? new Color(0x3C, 0x3C, 0x3C) : Color.GRAY;
            }
            fg = new Color(fg.getRed(), fg.getGreen(), fg.getBlue(), 210);
            g.setColor(fg);
            g.setStroke(new BasicStroke(1.4f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
            paint(g, enabled, fg);
        } finally {
            g.dispose();
        }
    }

    /**
     * A triangle pointing sideways: its flat side upright at x = {@code flat}, from y =
     * {@code top} to {@code 16 - top}, its tip at x = {@code tip} (left of the flat side: pointing
     * left).
     */
    private static Path2D triangle(double flat, double tip, double top) {
        Path2D p = new Path2D.Double();
        p.moveTo(flat, top);
        p.lineTo(tip, 8);
        p.lineTo(flat, 16 - top);
        p.closePath();
        return p;
    }

    private void paint(Graphics2D g, boolean enabled, Color fg) {
        switch (shape) {
            case OPEN -> {
                Path2D p = new Path2D.Double();
                p.moveTo(1.5, 3.5);
                p.lineTo(6, 3.5);
                p.lineTo(7.5, 5);
                p.lineTo(14.5, 5);
                p.lineTo(14.5, 13);
                p.lineTo(1.5, 13);
                p.closePath();
                g.draw(p);
                g.drawLine(2, 7, 14, 7);
            }
            case RELOAD -> {
                g.draw(new Arc2D.Double(2.5, 2.5, 11, 11, 60, 280, Arc2D.OPEN));
                Path2D p = new Path2D.Double();
                p.moveTo(13.8, 1.8);
                p.lineTo(13.6, 5.6);
                p.lineTo(9.9, 5.0);
                g.draw(p);
            }
            case SAVE_SCENE -> {
                g.draw(new RoundRectangle2D.Double(2, 2, 12, 12, 2, 2));
                g.drawRect(5, 2, 6, 4);
                g.drawRect(4, 9, 8, 5);
            }
            case SAVE_IMAGE -> {
                g.draw(new RoundRectangle2D.Double(1.5, 2.5, 13, 11, 2, 2));
                Path2D m = new Path2D.Double();
                m.moveTo(2.5, 12);
                m.lineTo(6.5, 7.5);
                m.lineTo(9.5, 10.5);
                m.lineTo(11, 9);
                m.lineTo(13.5, 12);
                g.draw(m);
                g.fill(new Ellipse2D.Double(10, 4.5, 2.4, 2.4));
            }
            case RENDER -> {
                g.setColor(enabled ? RENDER_GREEN : fg);
                Path2D p = new Path2D.Double();
                p.moveTo(4, 2.5);
                p.lineTo(13.5, 8);
                p.lineTo(4, 13.5);
                p.closePath();
                g.fill(p);
            }
            case CANCEL -> {
                g.setColor(enabled ? CANCEL_RED : fg);
                g.fill(new RoundRectangle2D.Double(3, 3, 10, 10, 2.5, 2.5));
            }
            case SETTINGS -> {
                for (int i = 0; i < 3; i++) {
                    double yy = 3.5 + 4.5 * i;
                    g.drawLine(2, (int) yy, 14, (int) yy);
                    double kx = new double[] {10, 5, 8.5}[i];
                    g.setColor(UIManager.getColor("Panel.background") != null ? UIManager.getColor("Panel.background")
                            : Color.WHITE);
                    Ellipse2D k = new Ellipse2D.Double(kx - 2, yy - 2, 4, 4);
                    g.fill(k);
                    g.setColor(fg);
                    g.draw(k);
                }
            }
            case FIT -> {
                int[][] corners = {{2, 2, 1, 1}, {14, 2, -1, 1}, {2, 14, 1, -1}, {14, 14, -1, -1}};
                for (int[] k : corners) {
                    g.drawLine(k[0], k[1], k[0] + 4 * k[2], k[1]);
                    g.drawLine(k[0], k[1], k[0], k[1] + 4 * k[3]);
                }
                g.drawRect(5, 5, 6, 6);
            }
            case ACTUAL -> {
                g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 9));
                g.drawString("1:1", 1, 12);
            }
            case ZOOM_IN, ZOOM_OUT -> {
                g.draw(new Ellipse2D.Double(2, 2, 9, 9));
                g.setStroke(new BasicStroke(2f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
                g.drawLine(10, 10, 14, 14);
                g.setStroke(new BasicStroke(1.4f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
                g.drawLine(4, 6, 9, 6);
                if (shape == Shape.ZOOM_IN) {
                    g.drawLine(6, 4, 6, 9);
                }
            }
            case PLAY -> g.fill(triangle(4.5, 13, 2.5));
            case PAUSE -> {
                g.fill(new RoundRectangle2D.Double(4, 3, 3, 10, 1, 1));
                g.fill(new RoundRectangle2D.Double(9, 3, 3, 10, 1, 1));
            }
            case PREVIOUS -> {
                g.fill(triangle(10, 3, 3.5));
                g.fill(new RoundRectangle2D.Double(11, 3.5, 2, 9, 1, 1));
            }
            case NEXT -> {
                g.fill(new RoundRectangle2D.Double(3, 3.5, 2, 9, 1, 1));
                g.fill(triangle(6, 13, 3.5));
            }
            case FIRST -> {
                g.fill(new RoundRectangle2D.Double(2, 3.5, 2, 9, 1, 1));
                g.fill(triangle(9.5, 4.5, 3.5));
                g.fill(triangle(14.5, 9.5, 3.5));
            }
            case LAST -> {
                g.fill(new RoundRectangle2D.Double(12, 3.5, 2, 9, 1, 1));
                g.fill(triangle(6.5, 11.5, 3.5));
                g.fill(triangle(1.5, 6.5, 3.5));
            }
            case RENDER_ANIMATION -> {
                // a strip of film with the render triangle
                g.draw(new RoundRectangle2D.Double(1.5, 2.5, 13, 11, 2, 2));
                for (int i = 0; i < 4; i++) {
                    g.fillRect(3 + 3 * i, 3, 2, 1);
                    g.fillRect(3 + 3 * i, 12, 2, 1);
                }
                g.setColor(enabled ? RENDER_GREEN : fg);
                g.fill(triangle(6, 11, 5));
            }
        }
    }
}
