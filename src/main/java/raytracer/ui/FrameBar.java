package raytracer.ui;

import com.formdev.flatlaf.ui.FlatSliderUI;
import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.FlowLayout;
import java.awt.Graphics;
import java.awt.Rectangle;
import java.util.BitSet;
import java.util.Locale;
import java.util.function.IntConsumer;
import javax.swing.Action;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSlider;
import javax.swing.JSpinner;
import javax.swing.SpinnerNumberModel;
import javax.swing.UIManager;

/**
 * The frame bar under the image of an animated scene, as a timeline: buttons to go to the first
 * frame, a frame back, play or pause, a frame forward and the last frame; a slider over the
 * frames 1 to N on which the frames rendered are marked (green) and the frame being rendered
 * (orange); the frame number, which can be typed; the frames per second and how many frames are
 * rendered; and Render Frame, Render Animation. The window owns the state: the bar shows it and
 * reports the frames the user picks. Used on the event thread.
 */
final class FrameBar extends JPanel {

    static final Color RENDERED_MARK = new Color(0x3F, 0xA3, 0x5B);
    static final Color RENDERING_MARK = new Color(0xFF, 0x9F, 0x1C);

    private final FrameSlider slider = new FrameSlider();
    private final SpinnerNumberModel number = new SpinnerNumberModel(1, 1, 1, 1);
    private final JSpinner spinner = new JSpinner(number);
    private final JLabel count = new JLabel("/ 1");
    private final JLabel info = new JLabel(" ");
    private IntConsumer onChoose = n -> {
    };
    /** Set while the bar itself changes the slider or the spinner, so that only the user's changes are reported. */
    private boolean updating;
    private double fps = 24;

    /**
     * @param transport   first frame, previous, play/pause, next, last frame
     * @param renderFrame  renders the frame shown (its button reads "Render Frame")
     * @param renderAll    renders every frame
     */
    FrameBar(Action[] transport, Action renderFrame, Action renderAll) {
        super(new BorderLayout(0, 1));
        setName("frameBar");
        setBorder(BorderFactory.createCompoundBorder(
                BorderFactory.createMatteBorder(1, 0, 0, 0, UIManager.getColor("Component.borderColor")),
                BorderFactory.createEmptyBorder(2, 4, 2, 4)));
        JPanel buttons = new JPanel(new FlowLayout(FlowLayout.LEFT, 1, 0));
        buttons.setOpaque(false);
        for (Action a : transport) {
            buttons.add(iconButton(a));
        }
        slider.setName("frameSlider");
        slider.setFocusable(true);
        slider.addChangeListener(e -> {
            if (!updating) {
                onChoose.accept(slider.getValue());
            }
        });
        spinner.setName("frameNumber");
        ((JSpinner.DefaultEditor) spinner.getEditor()).getTextField().setColumns(3);
        spinner.setToolTipText("The frame shown: type a frame number");
        spinner.addChangeListener(e -> {
            if (!updating) {
                onChoose.accept((Integer) spinner.getValue());
            }
        });
        count.setName("frameCount");
        info.setName("frameInfo");
        info.setEnabled(false);
        JPanel middle = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 0));
        middle.setOpaque(false);
        JLabel frameLabel = new JLabel("Frame");
        frameLabel.setLabelFor(spinner);
        middle.add(frameLabel);
        middle.add(spinner);
        middle.add(count);
        JPanel right = new JPanel(new FlowLayout(FlowLayout.RIGHT, 4, 0));
        right.setOpaque(false);
        right.add(textButton(renderFrame, "Render Frame", "frameBar.renderFrame"));
        right.add(textButton(renderAll, "Render Animation", "frameBar.renderAnimation"));
        // the slider across the whole width, as a timeline; the controls under it
        JPanel controls = new JPanel(new BorderLayout(6, 0));
        controls.setOpaque(false);
        controls.add(buttons, BorderLayout.WEST);
        controls.add(middle, BorderLayout.CENTER);
        controls.add(right, BorderLayout.EAST);
        JPanel timeline = new JPanel(new BorderLayout(8, 0));
        timeline.setOpaque(false);
        timeline.add(slider, BorderLayout.CENTER);
        timeline.add(info, BorderLayout.EAST);
        add(timeline, BorderLayout.NORTH);
        add(controls, BorderLayout.CENTER);
        setVisible(false);
    }

    private static JButton iconButton(Action a) {
        JButton b = new JButton(a);
        b.setName("frameBar." + a.getValue(Action.ACTION_COMMAND_KEY));
        b.setHideActionText(true);
        b.setFocusable(false);
        b.setMargin(new java.awt.Insets(2, 3, 2, 3));
        tooltip(b, a);
        return b;
    }

    private static JButton textButton(Action a, String text, String name) {
        JButton b = new JButton(a);
        b.setName(name);
        b.setHideActionText(true);
        b.setText(text);
        b.setFocusable(false);
        tooltip(b, a);
        // the action's name may change (Render, Render Frame): the button keeps its own text
        a.addPropertyChangeListener(e -> {
            if (Action.NAME.equals(e.getPropertyName())) {
                b.setText(text);
            }
        });
        return b;
    }

    private static void tooltip(JButton b, Action a) {
        javax.swing.KeyStroke k = (javax.swing.KeyStroke) a.getValue(Action.ACCELERATOR_KEY);
        String tip = (String) a.getValue(Action.SHORT_DESCRIPTION);
        b.setToolTipText(k == null ? tip : tip + " (" + Shortcuts.describe(k) + ")");
    }

    /** Called with the frame the user picks on the slider or types. */
    void onChoose(IntConsumer c) {
        onChoose = c;
    }

    /** The animation: frames 1 to {@code frames}, played {@code fps} times a second. */
    void setAnimation(int frames, double fps) {
        this.fps = fps;
        updating = true;
        try {
            int n = Math.min(frame(), frames);
            slider.setMaximum(frames);
            slider.setValue(n);
            number.setMaximum(frames);
            number.setValue(n);
        } finally {
            updating = false;
        }
        count.setText("/ " + frames);
        slider.repaint();
    }

    /** Shows frame {@code n}. */
    void setFrame(int n) {
        updating = true;
        try {
            slider.setValue(n);
            number.setValue(Math.max(1, Math.min(n, (Integer) number.getMaximum())));
        } finally {
            updating = false;
        }
    }

    /** The frame shown. */
    int frame() {
        return slider.getValue();
    }

    int frames() {
        return slider.getMaximum();
    }

    /** Marks the frames rendered ({@code rendered} bit n for frame n). */
    void setRendered(BitSet rendered) {
        slider.rendered = (BitSet) rendered.clone();
        slider.repaint();
        int n = rendered.cardinality();
        info.setText(String.format(Locale.ROOT, "%s fps  ·  %d of %d rendered", fpsText(fps), n, frames()));
        slider.setToolTipText(n + " of " + frames() + " frames rendered (marked green): drag to show one");
    }

    /** Marks frame {@code n} as being rendered (-1: none). */
    void setRendering(int n) {
        slider.rendering = n;
        slider.repaint();
    }

    /** Whether the user may pick frames (not while the animation renders). */
    void setScrubbing(boolean on) {
        slider.setEnabled(on);
        spinner.setEnabled(on);
    }

    /** The frames rendered, as marked. */
    BitSet rendered() {
        return (BitSet) slider.rendered.clone();
    }

    String info() {
        return info.getText();
    }

    JSlider slider() {
        return slider;
    }

    JSpinner spinner() {
        return spinner;
    }

    static String fpsText(double fps) {
        return fps == Math.rint(fps) ? Long.toString((long) fps) : String.format(Locale.ROOT, "%.3g", fps);
    }

    /** A slider of frames that marks, under its track, the frames rendered and the one rendering. */
    static final class FrameSlider extends JSlider {
        private BitSet rendered = new BitSet();
        private int rendering = -1;

        FrameSlider() {
            super(1, 1, 1);
            // one colour for the whole track: the green marks say what is rendered, not a filled part
            putClientProperty("FlatLaf.style", "trackValueColor: $Slider.trackColor");
        }

        @Override
        public void updateUI() {
            setUI(new MarkingUI());
            updateLabelUIs();
        }

        @Override
        public Dimension getPreferredSize() {
            Dimension d = super.getPreferredSize();
            return new Dimension(Math.max(120, d.width), d.height + 4);
        }

        /** FlatLaf's slider, with the marks drawn over its track. */
        private final class MarkingUI extends FlatSliderUI {
            @Override
            public void paintTrack(Graphics g) {
                super.paintTrack(g);
                Rectangle t = trackRect;
                int frames = getMaximum() - getMinimum() + 1;
                double cell = t.width / (double) Math.max(1, frames - 1);
                int w = (int) Math.max(2, Math.ceil(cell));
                int h = 4, y = t.y + t.height / 2 + 3;
                Graphics clipped = g.create();
                clipped.clipRect(t.x, y, t.width, h);
                try {
                    paintMarks(clipped, w, h, y);
                } finally {
                    clipped.dispose();
                }
            }

            private void paintMarks(Graphics g, int w, int h, int y) {
                g.setColor(RENDERED_MARK);
                // runs of rendered frames as one rectangle each
                for (int a = rendered.nextSetBit(getMinimum()); a >= 0 && a <= getMaximum(); ) {
                    int b = rendered.nextClearBit(a) - 1;
                    b = Math.min(b, getMaximum());
                    int x0 = xPositionForValue(a) - w / 2, x1 = xPositionForValue(b) - w / 2 + w;
                    g.fillRect(x0, y, Math.max(w, x1 - x0), h);
                    a = rendered.nextSetBit(b + 1);
                }
                if (rendering >= getMinimum() && rendering <= getMaximum()) {
                    g.setColor(RENDERING_MARK);
                    g.fillRect(xPositionForValue(rendering) - w / 2, y, w, h);
                }
            }
        }
    }
}
