package raytracer.ui;

import java.awt.BorderLayout;
import java.awt.FlowLayout;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.awt.Window;
import java.awt.event.KeyEvent;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Optional;
import java.util.OptionalDouble;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JComponent;
import javax.swing.JDialog;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSpinner;
import javax.swing.KeyStroke;
import javax.swing.SpinnerNumberModel;
import raytracer.render.Renderer;
import raytracer.scene.RenderSettings;

/**
 * The render settings dialog: for each {@link Setting}, the scene's own value or an override,
 * and the number of worker threads. Built from {@link Setting#SCENE_SETTINGS}, so a new setting
 * appears here without further code. Used on the event thread.
 */
final class SettingsDialog extends JDialog {

    private static final int MAX_THREADS_SHOWN = 64;

    private final Map<Setting, JSpinner> spinners = new LinkedHashMap<>();
    private final Map<Setting, JCheckBox> fromScene = new LinkedHashMap<>();
    private final JSpinner threads;
    private final JCheckBox perCore;
    private WindowSettings result;

    private SettingsDialog(Window owner, WindowSettings current, RenderSettings scene) {
        super(owner, "Render Settings", ModalityType.APPLICATION_MODAL);
        setName("settingsDialog");
        JPanel grid = new JPanel(new GridBagLayout());
        grid.setBorder(BorderFactory.createEmptyBorder(14, 16, 6, 16));
        GridBagConstraints c = new GridBagConstraints();
        c.insets = new Insets(4, 4, 4, 4);
        c.anchor = GridBagConstraints.WEST;
        int row = 0;
        for (Setting s : Setting.SCENE_SETTINGS) {
            double sceneValue = s.sceneValue().applyAsDouble(scene);
            OptionalDouble o = current.override(s);
            double start = s.spinnerValue(o.orElse(sceneValue));
            JSpinner sp = new JSpinner(s.integer()
                    ? new SpinnerNumberModel((int) Math.round(start), (int) s.min(), (int) s.max(), 1)
                    : new SpinnerNumberModel(start, s.min(), s.max(), s.step()));
            if (!s.integer()) {
                sp.setEditor(new JSpinner.NumberEditor(sp, "0.0" + "#".repeat(Math.max(0, s.decimals() - 1))));
            }
            sp.setName("setting." + s.key());
            sp.setToolTipText(s.help());
            JCheckBox cb = new JCheckBox("Scene's value (" + s.format(sceneValue) + ")", o.isEmpty());
            cb.setName("setting." + s.key() + ".fromScene");
            sp.setEnabled(o.isPresent());
            cb.addActionListener(e -> {
                sp.setEnabled(!cb.isSelected());
                if (cb.isSelected()) {
                    double v = s.spinnerValue(sceneValue);
                    sp.setValue(s.integer() ? (Object) (int) Math.round(v) : (Object) v);
                }
            });
            spinners.put(s, sp);
            fromScene.put(s, cb);
            addRow(grid, c, row++, s.label(), s.help(), sp, cb);
        }
        int cores = Renderer.defaultThreads();
        threads = new JSpinner(new SpinnerNumberModel(current.threadsSetting() > 0 ? current.threadsSetting() : cores, 1,
                MAX_THREADS_SHOWN, 1));
        threads.setName("setting.threads");
        perCore = new JCheckBox("One per core (" + cores + ")", current.threadsSetting() == 0);
        perCore.setName("setting.threads.perCore");
        threads.setEnabled(current.threadsSetting() > 0);
        perCore.addActionListener(e -> {
            threads.setEnabled(!perCore.isSelected());
            if (perCore.isSelected()) {
                threads.setValue(cores);
            }
        });
        addRow(grid, c, row, "Threads", "Worker threads of the render", threads, perCore);

        JButton ok = new JButton("Render");
        ok.setName("settings.ok");
        JButton cancel = new JButton("Cancel");
        cancel.setName("settings.cancel");
        ok.addActionListener(e -> {
            result = read();
            dispose();
        });
        cancel.addActionListener(e -> dispose());
        JPanel buttons = new JPanel(new FlowLayout(FlowLayout.RIGHT));
        buttons.setBorder(BorderFactory.createEmptyBorder(0, 12, 10, 12));
        buttons.add(cancel);
        buttons.add(ok);
        JLabel note = new JLabel("<html>Unticked values override the scene file's and are remembered.</html>");
        note.setBorder(BorderFactory.createEmptyBorder(0, 20, 4, 16));
        note.setEnabled(false);

        JPanel content = new JPanel(new BorderLayout());
        content.add(grid, BorderLayout.NORTH);
        content.add(note, BorderLayout.CENTER);
        content.add(buttons, BorderLayout.SOUTH);
        setContentPane(content);
        getRootPane().setDefaultButton(ok);
        getRootPane().registerKeyboardAction(e -> dispose(), KeyStroke.getKeyStroke(KeyEvent.VK_ESCAPE, 0),
                JComponent.WHEN_IN_FOCUSED_WINDOW);
        pack();
        setResizable(false);
        setLocationRelativeTo(owner);
    }

    private static void addRow(JPanel grid, GridBagConstraints c, int row, String label, String help, JSpinner sp,
                               JCheckBox cb) {
        JLabel l = new JLabel(label);
        l.setToolTipText(help);
        l.setLabelFor(sp);
        c.gridy = row;
        c.gridx = 0;
        grid.add(l, c);
        c.gridx = 1;
        ((JSpinner.DefaultEditor) sp.getEditor()).getTextField().setColumns(6);
        grid.add(sp, c);
        c.gridx = 2;
        grid.add(cb, c);
    }

    private WindowSettings read() {
        WindowSettings w = new WindowSettings(Map.of(), perCore.isSelected() ? 0 : (Integer) threads.getValue());
        for (Setting s : Setting.SCENE_SETTINGS) {
            w = w.with(s, fromScene.get(s).isSelected() ? OptionalDouble.empty()
                    : OptionalDouble.of(((Number) spinners.get(s).getValue()).doubleValue()));
        }
        return w;
    }

    /** Shows the dialog; the settings chosen, or empty if it was cancelled. */
    static Optional<WindowSettings> ask(Window owner, WindowSettings current, RenderSettings scene) {
        SettingsDialog d = new SettingsDialog(owner, current, scene);
        d.setVisible(true);
        return Optional.ofNullable(d.result);
    }
}
