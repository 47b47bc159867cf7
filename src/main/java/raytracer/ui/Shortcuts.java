package raytracer.ui;

import java.awt.BorderLayout;
import java.awt.Window;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.util.ArrayList;
import java.util.List;
import javax.swing.Action;
import javax.swing.BorderFactory;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JTable;
import javax.swing.KeyStroke;
import javax.swing.table.DefaultTableModel;

/** The Help > Keyboard Shortcuts table, built from the window's actions. Stateless. */
final class Shortcuts {

    private Shortcuts() {
    }

    /** "Ctrl+Shift+S", "F5", "Esc". */
    static String describe(KeyStroke k) {
        StringBuilder sb = new StringBuilder();
        int m = k.getModifiers();
        if ((m & InputEvent.CTRL_DOWN_MASK) != 0) {
            sb.append("Ctrl+");
        }
        if ((m & InputEvent.META_DOWN_MASK) != 0) {
            sb.append("Cmd+");
        }
        if ((m & InputEvent.ALT_DOWN_MASK) != 0) {
            sb.append("Alt+");
        }
        if ((m & InputEvent.SHIFT_DOWN_MASK) != 0) {
            sb.append("Shift+");
        }
        String key = switch (k.getKeyCode()) {
            case KeyEvent.VK_ESCAPE -> "Esc";
            case KeyEvent.VK_EQUALS -> "=";
            case KeyEvent.VK_MINUS -> "-";
            case KeyEvent.VK_COMMA -> ",";
            default -> KeyEvent.getKeyText(k.getKeyCode());
        };
        return sb.append(key).toString();
    }

    static void show(Window owner, List<Action> actions) {
        List<Object[]> rows = new ArrayList<>();
        for (Action a : actions) {
            KeyStroke k = (KeyStroke) a.getValue(Action.ACCELERATOR_KEY);
            if (k != null) {
                rows.add(new Object[] {a.getValue(Action.NAME), describe(k)});
            }
        }
        rows.add(new Object[] {"Undo / Redo (editor)", "Ctrl+Z / Ctrl+Y"});
        rows.add(new Object[] {"Zoom about the pointer", "Mouse wheel"});
        rows.add(new Object[] {"Pan", "Drag the image"});
        rows.add(new Object[] {"Inspect a pixel", "Click it"});
        rows.add(new Object[] {"Open a scene", "Drop the file on the window"});
        DefaultTableModel model = new DefaultTableModel(rows.toArray(Object[][]::new), new Object[] {"Action", "Shortcut"}) {
            @Override
            public boolean isCellEditable(int row, int column) {
                return false;
            }
        };
        JTable table = new JTable(model);
        table.setName("shortcutsTable");
        table.setRowHeight(table.getRowHeight() + 4);
        table.setFillsViewportHeight(true);
        table.setPreferredScrollableViewportSize(new java.awt.Dimension(420, table.getRowHeight() * rows.size()));
        JPanel p = new JPanel(new BorderLayout());
        p.setBorder(BorderFactory.createEmptyBorder(4, 0, 4, 0));
        p.add(new JScrollPane(table), BorderLayout.CENTER);
        JOptionPane.showMessageDialog(owner, p, "Keyboard Shortcuts", JOptionPane.PLAIN_MESSAGE);
    }
}
