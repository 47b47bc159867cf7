package raytracer.ui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Font;
import javax.swing.BorderFactory;
import javax.swing.JEditorPane;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.UIManager;
import javax.swing.text.BadLocationException;
import javax.swing.text.html.HTMLEditorKit;
import javax.swing.text.html.StyleSheet;

/**
 * The pixel inspector: shows, for the pixel last clicked in the image, every term of the shading
 * formula that made its colour ({@link InspectorReport}). Used on the event thread.
 */
final class InspectorPanel extends JPanel {

    private static final String HINT = "<html><body><p class='dim'>Click a pixel of the image to see how its colour"
            + " was made: the object hit, the point and normal, and each term of the formula (ambient, diffuse and"
            + " specular per light, and each reflection).</p></body></html>";

    private final JEditorPane pane = new JEditorPane();
    private InspectorReport.Pixel shown;

    InspectorPanel() {
        super(new BorderLayout());
        pane.setName("inspector");
        pane.setEditable(false);
        HTMLEditorKit kit = new HTMLEditorKit();
        StyleSheet css = new StyleSheet();
        Font f = UIManager.getFont("Label.font");
        int size = f != null ? f.getSize() : 13;
        String family = f != null ? f.getFamily() : "SansSerif";
        Color dim = UIManager.getColor("Label.disabledForeground");
        String dimHex = dim == null ? "#8C8C8C" : String.format("#%06X", dim.getRGB() & 0xFFFFFF);
        css.addRule("body { font-family: '" + family + "'; font-size: " + size + "pt; margin: 6px; }");
        css.addRule("h2 { font-size: " + (size + 3) + "pt; margin-top: 2px; margin-bottom: 4px; }");
        css.addRule("h3 { font-size: " + (size + 1) + "pt; margin-top: 10px; margin-bottom: 2px; }");
        css.addRule("td { font-size: " + size + "pt; }");
        css.addRule("td.k { padding-right: 10px; color: #505050; }");
        css.addRule(".dim { color: " + dimHex + "; }");
        css.addRule(".formula { font-family: Monospaced; color: " + dimHex + "; margin-top: 6px; }");
        kit.setStyleSheet(css);
        pane.setEditorKit(kit);
        pane.setText(HINT);
        JScrollPane scroll = new JScrollPane(pane);
        scroll.setBorder(BorderFactory.createEmptyBorder());
        add(scroll, BorderLayout.CENTER);
    }

    void show(InspectorReport.Pixel p) {
        shown = p;
        pane.setText(InspectorReport.html(p));
        pane.setCaretPosition(0);
    }

    void clear() {
        shown = null;
        pane.setText(HINT);
    }

    /** The pixel shown, or null. */
    InspectorReport.Pixel shown() {
        return shown;
    }

    /** The visible text (for tests). */
    String text() {
        try {
            return pane.getDocument().getText(0, pane.getDocument().getLength());
        } catch (BadLocationException e) {
            return "";
        }
    }
}
