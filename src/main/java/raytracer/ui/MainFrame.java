package raytracer.ui;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Toolkit;
import java.awt.event.ActionEvent;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.prefs.Preferences;
import javax.swing.AbstractAction;
import javax.swing.Action;
import javax.swing.BorderFactory;
import javax.swing.Icon;
import javax.swing.JButton;
import javax.swing.JFileChooser;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JSplitPane;
import javax.swing.JTabbedPane;
import javax.swing.JToolBar;
import javax.swing.KeyStroke;
import javax.swing.SwingUtilities;
import javax.swing.Timer;
import javax.swing.UIManager;
import javax.swing.filechooser.FileNameExtensionFilter;
import org.fife.ui.rtextarea.RTextArea;
import java.awt.image.BufferedImage;
import raytracer.image.AtomicOutput;
import raytracer.image.ImageFiles;
import raytracer.image.ImageFormat;
import raytracer.input.InputException;
import raytracer.lang.SceneError;
import raytracer.lang.SceneParser;
import raytracer.math.Rgb;
import raytracer.render.Framebuffer;
import raytracer.render.PixelRows;
import raytracer.render.PrimaryRays;
import raytracer.render.Region;
import raytracer.render.RenderMemory;
import raytracer.render.RenderException;
import raytracer.render.RenderStats;
import raytracer.render.ShadingTrace;
import raytracer.render.Tile;
import raytracer.render.Tracer;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;

/**
 * The application window: the image being rendered on the left, the scene editor with its
 * problems list and the pixel inspector on the right, menus, a toolbar and a status bar. Every
 * user action runs on the event thread and hands long work (parsing, rendering, writing images,
 * explaining a pixel) to background threads; results come back through
 * {@link SwingUtilities#invokeLater}. Used on the event thread only.
 */
final class MainFrame extends JFrame implements RenderController.Events {

    /** What the window depends on, so that tests can give it their own. */
    record Options(Preferences preferences, RenderController.SceneCompiler compiler) {
        static Options standard() {
            return new Options(Preferences.userRoot().node("raytracer/window"), SceneParser::parse);
        }
    }

    static final String APP_NAME = "Raytracer";
    /** The preference that keeps the dark theme on. */
    static final String DARK_THEME_KEY = "view.dark";
    /** Share of the heap the history of renders may hold. */
    static final double HISTORY_SHARE = 0.25;
    /** The Problems list shows at most this many errors, then how many more there are. */
    static final int MAX_PROBLEMS_SHOWN = ProblemsPanel.MAX_SHOWN;
    static final String DEFAULT_SCENE_NAME = "showcase.scene";
    static final String DEFAULT_SCENE_RESOURCE = "/raytracer/ui/showcase.scene";
    /** Interval of the progressive display's updates (20 per second). */
    private static final int FRAME_MILLIS = 50;
    private static final int STATUS_MILLIS = 100;

    private final Options options;
    private final Preferences prefs;
    private final RecentFiles recent;
    private final RenderController controller;
    private final FileWatcher watcher = new FileWatcher(this::fileChangedOnDisk);
    private final ExecutorService inspectorThread = Executors.newSingleThreadExecutor(r -> {
        Thread t = new Thread(r, "pixel-inspector");
        t.setDaemon(true);
        return t;
    });

    private final ImageView view = new ImageView();
    private final SceneEditor editor = new SceneEditor();
    private final ProblemsPanel problems = new ProblemsPanel();
    private final InspectorPanel inspector = new InspectorPanel();
    private final StatusBar status = new StatusBar();
    private final HistoryStrip history = new HistoryStrip();
    private final HistogramPanel histogram = new HistogramPanel();
    private final javax.swing.JSpinner exposure = new javax.swing.JSpinner(new javax.swing.SpinnerNumberModel(0.0, -10.0, 10.0, 0.5));
    private final javax.swing.JToggleButton srgbView = new javax.swing.JToggleButton("sRGB");
    private final javax.swing.JToggleButton clipView = new javax.swing.JToggleButton("Clipping");
    private EditorSearch search;
    private final JTabbedPane bottomTabs = new JTabbedPane();
    private final JSplitPane mainSplit;
    private final JSplitPane sideSplit;
    private final JMenu recentMenu = new JMenu("Open Recent");
    private final Timer frameTimer = new Timer(FRAME_MILLIS, e -> frame());
    /** Checks the text for errors once typing pauses for this long. */
    static final int CHECK_DELAY_MILLIS = 600;
    private final Timer checkTimer = new Timer(CHECK_DELAY_MILLIS, e -> checkNow());
    private final ExecutorService checker = Executors.newSingleThreadExecutor(r -> {
        Thread t = new Thread(r, "scene-checker");
        t.setDaemon(true);
        return t;
    });
    private long checkGeneration;
    /** The scene file of each request, to tell whose image is shown. */
    private final java.util.Map<Long, String> requestFiles = new java.util.HashMap<>();
    /** The scene file whose image is shown. */
    private String shownFileName;
    /** Bytes held by the shown render and the history (read by the loader thread). */
    private volatile long heldBytes;
    private long lastStatusNanos;

    /** The file in the editor, or null for the bundled default scene before it is saved. */
    private Path file;
    private String errorFileName = DEFAULT_SCENE_NAME;
    private WindowSettings settings;
    private long latestRequest;
    /** The latest request whose outcome (errors, a problem) the status bar shows. */
    private long reportedRequest;
    /** The render shown, or null before the first one starts. */
    private Rendering shown;
    private Point inspected;
    private Path lastImagePath;
    /** The render region set on the image, or null. */
    private Region region;
    /** The seconds of the last completed render, for the title, or null. */
    private String lastRenderTime;
    private ViewTransform viewTransform = ViewTransform.IDENTITY;
    /** Sliding window of (time, pixels done) for the time-left estimate. */
    private final java.util.ArrayDeque<long[]> progressSamples = new java.util.ArrayDeque<>();

    final Action openAction = action("Open…", "menu.open", key(KeyEvent.VK_O), Icons.Shape.OPEN,
            "Open a scene file", e -> chooseAndOpen());
    final Action reloadAction = action("Reload", "menu.reload", KeyStroke.getKeyStroke(KeyEvent.VK_F5, 0),
            Icons.Shape.RELOAD, "Read the scene file again from disk and render it", e -> reload());
    final Action saveSceneAction = action("Save Scene", "menu.saveScene", key(KeyEvent.VK_S),
            Icons.Shape.SAVE_SCENE, "Save the scene file and render it", e -> saveScene(false));
    final Action saveSceneAsAction = action("Save Scene As…", "menu.saveSceneAs", null, null,
            "Save the scene under a new name", e -> saveScene(true));
    final Action saveImageAction = action("Export Image…", "menu.saveImage", key(KeyEvent.VK_E, InputEvent.SHIFT_DOWN_MASK),
            Icons.Shape.SAVE_IMAGE, "Save the rendered image: PNG, PPM, PFM, TIFF, JPEG, BMP or TGA", e -> saveImage());
    final Action findAction = action("Find…", "menu.find", key(KeyEvent.VK_F), null, "Find text in the scene",
            e -> search().find());
    final Action replaceAction = action("Replace…", "menu.replace", key(KeyEvent.VK_H), null,
            "Find and replace text in the scene", e -> search().replace());
    final Action goToLineAction = action("Go to Line…", "menu.goToLine", key(KeyEvent.VK_L), null,
            "Move the cursor to a line of the scene", e -> search().goToLine());
    final Action regionAction = action("Render Region", "menu.region", key(KeyEvent.VK_B), null,
            "Drag a rectangle on the image to render only that part (Shift+drag does it at any time)", e -> armRegion());
    final Action clearRegionAction = action("Clear Region", "menu.clearRegion", key(KeyEvent.VK_B, InputEvent.ALT_DOWN_MASK),
            null, "Render the whole image again", e -> clearRegion());
    final Action clearOverridesAction = action("Clear Overrides", "menu.clearOverrides", null, null,
            "Use the scene file's own settings again", e -> clearOverrides());
    final Action alphaAction = toggle("Alpha Channel", "menu.alpha", "Measure each pixel's coverage, for images saved"
            + " with alpha (costs one more intersection test per camera ray)", e -> render());
    final Action darkThemeAction = toggle("Dark Theme", "menu.dark", "Switch between FlatLaf's light and dark themes",
            e -> setDarkTheme(selected(this.darkThemeAction)));
    final Action quitAction = action("Quit", "menu.quit", key(KeyEvent.VK_Q), null, "Close the window", e -> quit());
    final Action renderAction = action("Render", "menu.render", key(KeyEvent.VK_R), Icons.Shape.RENDER,
            "Render the scene as it is in the editor", e -> render());
    final Action cancelAction = action("Cancel", "menu.cancel", KeyStroke.getKeyStroke(KeyEvent.VK_ESCAPE, 0),
            Icons.Shape.CANCEL, "Stop the render, keeping what is drawn", e -> cancel());
    final Action settingsAction = action("Settings…", "menu.settings", key(KeyEvent.VK_COMMA), Icons.Shape.SETTINGS,
            "Image size, recursion depth, samples and threads", e -> editSettings());
    final Action fitAction = action("Fit to Window", "menu.fit", key(KeyEvent.VK_0), Icons.Shape.FIT,
            "Scale the image to fit the window", e -> view.fitToWindow());
    final Action actualAction = action("Actual Size", "menu.actual", key(KeyEvent.VK_1), Icons.Shape.ACTUAL,
            "One image pixel per screen pixel (100%)", e -> view.actualSize());
    final Action zoomInAction = action("Zoom In", "menu.zoomIn", key(KeyEvent.VK_EQUALS), Icons.Shape.ZOOM_IN,
            "Zoom in", e -> view.zoomIn());
    final Action zoomOutAction = action("Zoom Out", "menu.zoomOut", key(KeyEvent.VK_MINUS), Icons.Shape.ZOOM_OUT,
            "Zoom out", e -> view.zoomOut());
    final Action togglePanelAction = action("Editor Panel", "menu.panel", key(KeyEvent.VK_E), null,
            "Show or hide the editor, problems and inspector", e -> togglePanel());

    MainFrame(Options options) {
        super(APP_NAME);
        this.options = options;
        this.prefs = options.preferences();
        this.recent = new RecentFiles(prefs);
        this.settings = WindowSettings.load(prefs);
        this.controller = new RenderController(options.compiler(), this);
        setName("mainFrame");
        setDefaultCloseOperation(DO_NOTHING_ON_CLOSE);
        addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosing(WindowEvent e) {
                quit();
            }

            @Override
            public void windowOpened(WindowEvent e) {
                view.requestFocusInWindow();
            }
        });

        view.setListener(new ImageView.Listener() {
            @Override
            public void hovered(int x, int y) {
                showPixel(x, y);
            }

            @Override
            public void clicked(int x, int y) {
                inspect(x, y);
            }

            @Override
            public void zoomChanged() {
                showZoom();
            }

            @Override
            public void regionChosen(Region r) {
                setRegion(r);
            }
        });
        view.setEmptyText("Open a scene (Ctrl+O), or drop a scene file here");

        editor.onDirtyChange(this::updateTitle);
        checkTimer.setRepeats(false);
        editor.textArea().getDocument().addDocumentListener(new javax.swing.event.DocumentListener() {
            @Override
            public void insertUpdate(javax.swing.event.DocumentEvent e) {
                checkTimer.restart();
            }

            @Override
            public void removeUpdate(javax.swing.event.DocumentEvent e) {
                checkTimer.restart();
            }

            @Override
            public void changedUpdate(javax.swing.event.DocumentEvent e) {
            }
        });
        editor.textArea().addCaretListener(e -> showCaret());
        problems.onSelect(err -> editor.goTo(err.line(), err.column(), err.length()));

        bottomTabs.addTab("Problems", problems);
        bottomTabs.addTab("Pixel Inspector", inspector);
        bottomTabs.addTab("Histogram", histogram);
        bottomTabs.setName("bottomTabs");
        sideSplit = new JSplitPane(JSplitPane.VERTICAL_SPLIT, editor, bottomTabs);
        sideSplit.setResizeWeight(0.75);
        sideSplit.setBorder(null);
        sideSplit.setContinuousLayout(true);
        JPanel viewPanel = new JPanel(new BorderLayout());
        viewPanel.add(view, BorderLayout.CENTER);
        viewPanel.add(history, BorderLayout.SOUTH);
        history.onCompare(this::compareWith);
        mainSplit = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, viewPanel, sideSplit);
        mainSplit.setResizeWeight(0.55);
        mainSplit.setBorder(null);
        mainSplit.setContinuousLayout(true);

        JPanel content = new JPanel(new BorderLayout());
        content.add(toolbar(), BorderLayout.NORTH);
        content.add(mainSplit, BorderLayout.CENTER);
        content.add(status, BorderLayout.SOUTH);
        setContentPane(content);
        setJMenuBar(menus());
        SceneFileDrop.install(this, this::openDropped, view, editor.textArea(), content);

        frameTimer.setCoalesce(true);
        cancelAction.setEnabled(false);
        saveImageAction.setEnabled(false);
        reloadAction.setEnabled(false);
        clearRegionAction.setEnabled(false);
        darkThemeAction.putValue(Action.SELECTED_KEY, prefs.getBoolean(DARK_THEME_KEY, false));
        alphaAction.putValue(Action.SELECTED_KEY, prefs.getBoolean("render.alpha", false));
        alphaAction.addPropertyChangeListener(e -> {
            if (Action.SELECTED_KEY.equals(e.getPropertyName())) {
                prefs.putBoolean("render.alpha", selected(alphaAction));
            }
        });
        exposure.setName("exposure");
        exposure.setToolTipText("Exposure of the view in stops (display only: Export Image writes the values)");
        ((javax.swing.JSpinner.DefaultEditor) exposure.getEditor()).getTextField().setColumns(3);
        exposure.addChangeListener(e -> updateView());
        srgbView.setName("view.srgb");
        srgbView.setToolTipText("Show the values through the sRGB curve (display only)");
        srgbView.setFocusable(false);
        srgbView.addActionListener(e -> updateView());
        clipView.setName("view.clipping");
        clipView.setToolTipText("Paint pixels that clip (a channel above 1 after the exposure) magenta");
        clipView.setFocusable(false);
        clipView.addActionListener(e -> updateView());
        status.overrides.addMouseListener(new java.awt.event.MouseAdapter() {
            @Override
            public void mouseClicked(java.awt.event.MouseEvent e) {
                clearOverrides();
            }
        });
        updateOverrides();
        updateTitle();
        showZoom();
        showCaret();
        restoreGeometry();
    }

    // ------------------------------------------------------------------------------ layout

    private JToolBar toolbar() {
        JToolBar bar = new JToolBar();
        bar.setFloatable(false);
        bar.setBorder(BorderFactory.createEmptyBorder(2, 6, 2, 6));
        bar.add(toolButton(openAction, false));
        bar.add(toolButton(reloadAction, false));
        bar.add(toolButton(saveSceneAction, false));
        bar.add(toolButton(saveImageAction, false));
        bar.addSeparator();
        bar.add(toolButton(renderAction, true));
        bar.add(toolButton(cancelAction, true));
        bar.add(toolButton(settingsAction, false));
        bar.addSeparator();
        bar.add(toolButton(fitAction, false));
        bar.add(toolButton(actualAction, false));
        bar.add(toolButton(zoomOutAction, false));
        bar.add(toolButton(zoomInAction, false));
        bar.addSeparator();
        JLabel ev = new JLabel("Exposure ");
        ev.setLabelFor(exposure);
        bar.add(ev);
        exposure.setMaximumSize(new Dimension(70, 28));
        bar.add(exposure);
        bar.add(javax.swing.Box.createHorizontalStrut(4));
        bar.add(srgbView);
        bar.add(clipView);
        return bar;
    }

    private static JButton toolButton(Action a, boolean withText) {
        JButton b = new JButton(a);
        b.setName("tool." + a.getValue(Action.ACTION_COMMAND_KEY));
        b.setFocusable(false);
        if (!withText) {
            b.setHideActionText(true);
        }
        KeyStroke k = (KeyStroke) a.getValue(Action.ACCELERATOR_KEY);
        String tip = (String) a.getValue(Action.SHORT_DESCRIPTION);
        if (k != null) {
            b.setToolTipText(tip + " (" + Shortcuts.describe(k) + ")");
        }
        return b;
    }

    private JMenuBar menus() {
        JMenuBar bar = new JMenuBar();
        JMenu fileMenu = menu("File", KeyEvent.VK_F);
        fileMenu.add(item(openAction));
        recentMenu.setName("menu.recent");
        fileMenu.add(recentMenu);
        fileMenu.addMenuListener(new javax.swing.event.MenuListener() {
            @Override
            public void menuSelected(javax.swing.event.MenuEvent e) {
                fillRecentMenu();
            }

            @Override
            public void menuDeselected(javax.swing.event.MenuEvent e) {
            }

            @Override
            public void menuCanceled(javax.swing.event.MenuEvent e) {
            }
        });
        fillRecentMenu();
        fileMenu.add(item(reloadAction));
        fileMenu.addSeparator();
        fileMenu.add(item(saveSceneAction));
        fileMenu.add(item(saveSceneAsAction));
        fileMenu.add(item(saveImageAction));
        fileMenu.addSeparator();
        fileMenu.add(item(quitAction));
        bar.add(fileMenu);

        JMenu edit = menu("Edit", KeyEvent.VK_E);
        edit.add(item(RTextArea.getAction(RTextArea.UNDO_ACTION), "menu.undo"));
        edit.add(item(RTextArea.getAction(RTextArea.REDO_ACTION), "menu.redo"));
        edit.addSeparator();
        edit.add(item(RTextArea.getAction(RTextArea.CUT_ACTION), "menu.cut"));
        edit.add(item(RTextArea.getAction(RTextArea.COPY_ACTION), "menu.copy"));
        edit.add(item(RTextArea.getAction(RTextArea.PASTE_ACTION), "menu.paste"));
        edit.addSeparator();
        edit.add(item(RTextArea.getAction(RTextArea.SELECT_ALL_ACTION), "menu.selectAll"));
        edit.addSeparator();
        edit.add(item(findAction));
        edit.add(item(replaceAction));
        edit.add(item(goToLineAction));
        bar.add(edit);

        JMenu renderMenu = menu("Render", KeyEvent.VK_R);
        renderMenu.add(item(renderAction));
        renderMenu.add(item(cancelAction));
        renderMenu.addSeparator();
        renderMenu.add(item(regionAction));
        renderMenu.add(item(clearRegionAction));
        renderMenu.add(checkItem(alphaAction));
        renderMenu.addSeparator();
        renderMenu.add(item(settingsAction));
        renderMenu.add(item(clearOverridesAction));
        bar.add(renderMenu);

        JMenu viewMenu = menu("View", KeyEvent.VK_V);
        viewMenu.add(item(fitAction));
        viewMenu.add(item(actualAction));
        viewMenu.add(item(zoomInAction));
        viewMenu.add(item(zoomOutAction));
        viewMenu.addSeparator();
        viewMenu.add(item(togglePanelAction));
        viewMenu.add(checkItem(darkThemeAction));
        bar.add(viewMenu);

        JMenu help = menu("Help", KeyEvent.VK_H);
        help.add(item(action("Keyboard Shortcuts", "menu.shortcuts", KeyStroke.getKeyStroke(KeyEvent.VK_F1, 0), null,
                "List the keyboard and mouse shortcuts", e -> Shortcuts.show(this, shortcutActions()))));
        help.add(item(action("About Raytracer", "menu.about", null, null, "About this program", e -> about())));
        bar.add(help);
        return bar;
    }

    private List<Action> shortcutActions() {
        return List.of(openAction, reloadAction, saveSceneAction, saveImageAction, quitAction, findAction, replaceAction,
                goToLineAction, renderAction, cancelAction, regionAction, clearRegionAction, settingsAction, fitAction,
                actualAction, zoomInAction, zoomOutAction, togglePanelAction);
    }

    private static JMenu menu(String name, int mnemonic) {
        JMenu m = new JMenu(name);
        m.setMnemonic(mnemonic);
        m.setName("menu." + name.toLowerCase(Locale.ROOT));
        return m;
    }

    private static JMenuItem item(Action a) {
        JMenuItem i = new JMenuItem(a);
        i.setName((String) a.getValue(Action.ACTION_COMMAND_KEY));
        i.setIcon(null);
        Object icon = a.getValue(Action.SMALL_ICON);
        if (icon instanceof Icon ic) {
            i.setIcon(ic);
        }
        return i;
    }

    private static JMenuItem checkItem(Action a) {
        javax.swing.JCheckBoxMenuItem i = new javax.swing.JCheckBoxMenuItem(a);
        i.setName((String) a.getValue(Action.ACTION_COMMAND_KEY));
        return i;
    }

    private static JMenuItem item(Action a, String name) {
        JMenuItem i = new JMenuItem(a);
        i.setName(name);
        return i;
    }

    private void fillRecentMenu() {
        recentMenu.removeAll();
        List<Path> files = recent.list();
        int n = 0;
        for (Path p : files) {
            n++;
            JMenuItem i = new JMenuItem((n < 10 ? n + "  " : "") + p.getFileName() + "   —   " + shorten(p.getParent()));
            if (n < 10) {
                i.setMnemonic(KeyEvent.VK_0 + n);
            }
            i.setName("menu.recent." + (n - 1));
            i.setToolTipText(p.toString());
            i.addActionListener(e -> openFile(p));
            recentMenu.add(i);
        }
        if (files.isEmpty()) {
            JMenuItem none = new JMenuItem("No recent scenes");
            none.setEnabled(false);
            recentMenu.add(none);
        } else {
            recentMenu.addSeparator();
            JMenuItem clear = new JMenuItem("Clear Recent");
            clear.setName("menu.recent.clear");
            clear.addActionListener(e -> {
                recent.clear();
                fillRecentMenu();
            });
            recentMenu.add(clear);
        }
    }

    private static String shorten(Path dir) {
        if (dir == null) {
            return "";
        }
        String home = System.getProperty("user.home");
        String s = dir.toString();
        return home != null && s.startsWith(home) ? "~" + s.substring(home.length()) : s;
    }

    private void togglePanel() {
        boolean visible = !sideSplit.isVisible();
        sideSplit.setVisible(visible);
        mainSplit.setDividerSize(visible ? UIManager.getInt("SplitPane.dividerSize") : 0);
        if (visible) {
            mainSplit.setDividerLocation(prefs.getDouble("split.main", 0.55));
        }
        mainSplit.revalidate();
        // the image area's size changes at the next layout: the zoom label follows it then
        SwingUtilities.invokeLater(this::showZoom);
    }

    // -------------------------------------------------------------------------- documents

    /** Opens the bundled default scene (not tied to a file until saved). */
    void openDefaultScene() {
        String text;
        try (InputStream in = MainFrame.class.getResourceAsStream(DEFAULT_SCENE_RESOURCE)) {
            if (in == null) {
                throw new IOException("the resource " + DEFAULT_SCENE_RESOURCE + " is missing");
            }
            text = new String(in.readAllBytes(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            status.message.setText("The default scene could not be read: " + e.getMessage());
            return;
        }
        setDocument(null, text);
        render();
    }

    /** Opens {@code p} in the editor and renders it; asks first if unsaved edits would be lost. */
    void openFile(Path p) {
        if (!confirmDiscard("open another scene")) {
            return;
        }
        String text;
        try {
            // Through the scene language's reader: only a regular file, of bounded size (a pipe or
            // a device would hang or fill the memory).
            text = SceneParser.readText(p);
        } catch (InputException e) {
            if (e.kind() == InputException.Kind.MALFORMED) {
                error("Cannot open " + p.getFileName(), p.getFileName() + " is not a text file: a scene is UTF-8 text"
                        + " (a .scene file).");
                return;
            }
            recent.remove(p);
            error("Cannot open " + p.getFileName(), e.kind() == InputException.Kind.NOT_FOUND ? "The file does not exist."
                    : e.kind() == InputException.Kind.NOT_PERMITTED ? "Permission denied."
                    : "It cannot be read: " + e.getMessage() + ".");
            return;
        }
        if (text.indexOf('\0') >= 0) {
            error("Cannot open " + p.getFileName(), p.getFileName() + " is not a text file: a scene is UTF-8 text"
                    + " (a .scene file).");
            return;
        }
        setDocument(p, text);
        recent.add(p);
        prefs.put("dir.scenes", p.toAbsolutePath().getParent().toString());
        render();
    }

    private void openDropped(Path p) {
        toFront();
        openFile(p);
    }

    private void setDocument(Path p, String text) {
        file = p;
        lastRenderTime = null;
        errorFileName = p == null ? DEFAULT_SCENE_NAME : p.toString();
        editor.load(text);
        editor.showErrors(List.of());
        problems.show(List.of());
        watcher.watch(p);
        reloadAction.setEnabled(p != null);
        updateTitle();
    }

    private void chooseAndOpen() {
        JFileChooser chooser = new JFileChooser(prefs.get("dir.scenes", System.getProperty("user.dir")));
        chooser.setName("openChooser");
        chooser.setDialogTitle("Open Scene");
        FileNameExtensionFilter filter = new FileNameExtensionFilter("Scene files (*.scene)", "scene");
        chooser.addChoosableFileFilter(filter);
        chooser.setFileFilter(filter);
        if (chooser.showOpenDialog(this) == JFileChooser.APPROVE_OPTION && chooser.getSelectedFile() != null) {
            openFile(chooser.getSelectedFile().toPath());
        }
    }

    private void reload() {
        if (file == null) {
            return;
        }
        if (!confirmDiscard("reload the file")) {
            return;
        }
        reloadFromDisk("Reloaded " + file.getFileName());
    }

    private void reloadFromDisk(String message) {
        try {
            String text = SceneParser.readText(file);
            int caret = editor.textArea().getCaretPosition();
            editor.load(text);
            editor.textArea().setCaretPosition(Math.min(caret, text.length()));
            status.message.setText(message);
            render();
        } catch (InputException e) {
            error("Cannot read " + file, "It cannot be read: " + e.getMessage() + ".");
        }
    }

    /** The watched file changed on disk: reload it, asking first if the editor has unsaved edits. */
    private void fileChangedOnDisk() {
        if (file == null) {
            return;
        }
        String onDisk;
        try {
            onDisk = SceneParser.readText(file);
        } catch (InputException e) {
            return; // being replaced, or deleted: wait for the next change
        }
        if (onDisk.equals(editor.text())) {
            if (editor.isDirty()) {
                editor.markSaved();
            }
            return; // our own save, or no change
        }
        if (editor.isDirty()) {
            int answer = JOptionPane.showConfirmDialog(this, file.getFileName()
                            + " was changed by another program.\nReload it and lose the changes made here?",
                    "File Changed on Disk", JOptionPane.YES_NO_OPTION, JOptionPane.WARNING_MESSAGE);
            if (answer != JOptionPane.YES_OPTION) {
                return;
            }
        }
        reloadFromDisk(file.getFileName() + " changed on disk: reloaded");
    }

    /** Saves the scene text (asking for a name if needed or {@code as}) and renders it. */
    boolean saveScene(boolean as) {
        Path target = file;
        if (as || target == null) {
            JFileChooser chooser = new JFileChooser(prefs.get("dir.scenes", System.getProperty("user.dir")));
            chooser.setName("saveSceneChooser");
            chooser.setDialogTitle("Save Scene");
            FileNameExtensionFilter filter = new FileNameExtensionFilter("Scene files (*.scene)", "scene");
            chooser.setFileFilter(filter);
            chooser.setSelectedFile(new java.io.File(file == null ? "untitled.scene" : file.getFileName().toString()));
            if (chooser.showSaveDialog(this) != JFileChooser.APPROVE_OPTION || chooser.getSelectedFile() == null) {
                return false;
            }
            target = chooser.getSelectedFile().toPath();
            if (!target.getFileName().toString().contains(".")) {
                target = target.resolveSibling(target.getFileName() + ".scene");
            }
            if (Files.exists(target) && !target.equals(file) && !confirmOverwrite(target)) {
                return false;
            }
        }
        return saveSceneTo(target);
    }

    /** Saves the scene text as {@code target} (rewriting relative mesh names for a new folder) and renders it. */
    private boolean saveSceneTo(Path target) {
        List<String> rewritten = List.of();
        Path oldDir = file != null ? file.toAbsolutePath().getParent() : Path.of("").toAbsolutePath();
        Path newDir = target.toAbsolutePath().getParent();
        if (!oldDir.equals(newDir)) {
            // relative mesh names are read from the scene's folder: keep them pointing at the same files
            ScenePaths.Rewrite r = ScenePaths.rewrite(editor.text(), oldDir, newDir);
            if (!r.changes().isEmpty()) {
                int caret = editor.textArea().getCaretPosition();
                editor.textArea().setText(r.text());
                editor.textArea().setCaretPosition(Math.min(caret, r.text().length()));
                rewritten = r.changes();
            }
        }
        try {
            AtomicOutput.writeString(target, editor.text());
        } catch (IOException e) {
            error("Cannot save " + target.getFileName(), String.valueOf(e.getMessage()));
            return false;
        }
        if (!target.equals(file)) {
            file = target;
            errorFileName = target.toString();
            watcher.watch(target);
            recent.add(target);
            reloadAction.setEnabled(true);
            prefs.put("dir.scenes", target.toAbsolutePath().getParent().toString());
        }
        editor.markSaved();
        updateTitle();
        render();
        status.message.setText("Saved " + target.getFileName() + (rewritten.isEmpty() ? ""
                : "; " + rewritten.size() + (rewritten.size() == 1 ? " file name" : " file names")
                + " rewritten for the new folder: " + String.join(", ", rewritten)));
        return true;
    }

    /** Asks whether unsaved edits may be lost; offers to save them. */
    private boolean confirmDiscard(String doing) {
        if (!editor.isDirty()) {
            return true;
        }
        Object[] choices = {"Save", "Discard", "Cancel"};
        int answer = JOptionPane.showOptionDialog(this, "The scene has unsaved changes. Save them before you " + doing + "?",
                "Unsaved Changes", JOptionPane.YES_NO_CANCEL_OPTION, JOptionPane.WARNING_MESSAGE, null, choices, choices[0]);
        return switch (answer) {
            case 0 -> saveScene(false);
            case 1 -> true;
            default -> false;
        };
    }

    private boolean confirmOverwrite(Path target) {
        return JOptionPane.showConfirmDialog(this, target.getFileName() + " already exists.\nDo you want to replace it?",
                "Replace File", JOptionPane.YES_NO_OPTION, JOptionPane.WARNING_MESSAGE) == JOptionPane.YES_OPTION;
    }

    private void updateTitle() {
        String name = file == null ? "Default scene" : file.getFileName().toString();
        setTitle((editor.isDirty() ? "• " : "") + name + (settings.hasOverrides() ? " (settings overridden)" : "")
                + (lastRenderTime != null ? " — " + lastRenderTime : "") + " — " + APP_NAME);
    }

    // ----------------------------------------------------------------------------- render

    /** Renders the editor's text with the current settings (cancelling any render in progress). */
    void render() {
        Path base = file != null ? file.toAbsolutePath().getParent() : Path.of("").toAbsolutePath();
        view.armRegion(false);
        Framebuffer kept = null;
        if (region != null && shown != null && shown.finished() && shown.framebuffer() != null) {
            kept = shown.framebuffer();
            if (kept.depth() >= 4) {
                kept = kept.flattened(); // a region over many regions: read through one level only
            }
        }
        latestRequest = controller.submit(new RenderController.Request(editor.text(), errorFileName, base, settings,
                shown != null && shown.finished() ? shown.image : null, region, kept, selected(alphaAction), viewTransform));
        requestFiles.put(latestRequest, errorFileName);
        cancelAction.setEnabled(true);
        if (shown == null || shown.finished()) {
            status.progress.setIndeterminate(true);
            status.progress.setString("");
            status.message.setText("Reading the scene…");
        }
    }

    /**
     * Parses the editor's text on a background thread, without rendering it, and shows its errors
     * (or clears them) if the text has not changed meanwhile.
     */
    private void checkNow() {
        String text = editor.text();
        String name = errorFileName;
        Path base = file != null ? file.toAbsolutePath().getParent() : Path.of("").toAbsolutePath();
        long id = ++checkGeneration;
        checker.execute(() -> {
            List<SceneError> errors;
            try {
                options.compiler().compile(text, name, base);
                errors = List.of();
            } catch (raytracer.lang.SceneException e) {
                errors = e.errors();
            } catch (RuntimeException e) {
                return; // reported when the scene is rendered
            }
            List<SceneError> found = errors;
            SwingUtilities.invokeLater(() -> {
                if (id == checkGeneration && text.equals(editor.text()) && name.equals(errorFileName)) {
                    showErrors(found);
                }
            });
        });
    }

    /** Lists {@code errors} and marks those of the editor's file in it (an empty list clears them). */
    private void showErrors(List<SceneError> errors) {
        problems.show(errors);
        editor.showErrors(errors.stream().filter(e -> e.file().equals(errorFileName)).toList());
        bottomTabs.setTitleAt(0, errors.isEmpty() ? "Problems" : "Problems (" + errors.size() + ")");
    }

    private void cancel() {
        controller.cancel();
        if (shown != null && !shown.finished()) {
            status.message.setText("Cancelling…");
        } else {
            status.progress.setIndeterminate(false);
            cancelAction.setEnabled(false);
            status.message.setText("Cancelled");
        }
    }

    @Override
    public void sceneFailed(long request, List<SceneError> errors) {
        if (request != latestRequest) {
            return;
        }
        reportedRequest = request;
        showErrors(errors);
        bottomTabs.setSelectedComponent(problems);
        renderIdle();
        status.message.setText(errors.size() + (errors.size() == 1 ? " error" : " errors")
                + " in the scene" + (shown != null ? ": the last image is kept" : ""));
        String failed = requestFiles.getOrDefault(request, errorFileName);
        if (shown != null && shownFileName != null && !shownFileName.equals(failed)) {
            view.setBanner("Not this scene's image: this is " + fileName(shownFileName) + "; " + fileName(failed)
                    + " has errors and was not rendered");
        }
    }

    /** The last part of a path given as text. */
    static String fileName(String path) {
        try {
            Path p = Path.of(path).getFileName();
            return p == null ? path : p.toString();
        } catch (java.nio.file.InvalidPathException e) {
            return path;
        }
    }

    @Override
    public void sceneProblem(long request, String message) {
        if (request != latestRequest) {
            return;
        }
        reportedRequest = request;
        renderIdle();
        status.message.setText(message);
        if (shown == null) {
            view.setEmptyText(message.replaceFirst(": ", ":\n"));
        }
    }

    @Override
    public long releasableBytes() {
        return heldBytes;
    }

    @Override
    public void releaseImages() {
        history.clear();
        view.setCompare(null, ImageView.Compare.OFF);
        view.release();
        view.repaint();
        shown = null;
        inspected = null;
        inspector.clear();
        saveImageAction.setEnabled(false);
        updateHeld();
        status.message.setText("Letting go of the last image to make room for the new one…");
    }

    private void updateHeld() {
        long bytes = history.bytes();
        Rendering r = shown;
        if (r != null && !history.entries().isEmpty() && history.entries().get(0).image() == r.image) {
            heldBytes = bytes;
            return;
        }
        if (r != null) {
            bytes += 4L * r.image.getWidth() * r.image.getHeight();
            Framebuffer fb = r.framebuffer();
            if (fb != null) {
                bytes += Framebuffer.bytesFor(fb.part().pixelCount(), fb.hasCoverage());
            }
        }
        heldBytes = bytes;
    }

    private void renderIdle() {
        if (shown == null || shown.finished()) {
            status.progress.setIndeterminate(false);
            status.progress.setValue(0);
            status.progress.setString("");
            cancelAction.setEnabled(false);
        }
    }

    @Override
    public void renderStarted(long request, Rendering r) {
        showErrors(List.of());
        shown = r;
        shownFileName = requestFiles.getOrDefault(request, errorFileName);
        requestFiles.keySet().removeIf(k -> k <= request);
        view.setBanner(null);
        view.setEmptyText("Open a scene (Ctrl+O), or drop a scene file here");
        view.show(r.image, r::activeTiles, r.overPrevious, r.region != null);
        progressSamples.clear();
        updateHeld();
        view.setProgressive(true);
        if (inspected != null && (inspected.x >= r.image.getWidth() || inspected.y >= r.image.getHeight())) {
            inspected = null;
            view.setInspected(null);
            inspector.clear();
        } else {
            view.setInspected(inspected);
        }
        saveImageAction.setEnabled(true);
        cancelAction.setEnabled(true);
        status.progress.setIndeterminate(false);
        status.progress.setValue(0);
        frameTimer.start();
        frame();
    }

    @Override
    public void renderFinished(Rendering r) {
        if (r != shown) {
            return;
        }
        frame();
        frameTimer.stop();
        view.setProgressive(false);
        RenderStats s = r.stats();
        cancelAction.setEnabled(controller.busy());
        if (s.outcome() != RenderStats.Outcome.FAILED && r.framebuffer() != null) {
            history.add(new HistoryStrip.Entry(r.image, r.framebuffer(), String.format(Locale.ROOT, "%s, %d × %d, %s%s",
                    fileName(shownFileName == null ? errorFileName : shownFileName), s.width(), s.height(),
                    seconds(s.nanos()), s.completed() ? "" : " (cancelled)")));
            history.trim((long) (HISTORY_SHARE * Runtime.getRuntime().maxMemory()));
            updateHeld();
            updateHistogram();
        }
        switch (s.outcome()) {
            case COMPLETED -> {
                lastRenderTime = seconds(s.nanos());
                updateTitle();
                status.progress.setValue(status.progress.getMaximum());
                status.progress.setString("100 %");
                status.message.setText(String.format(Locale.ROOT,
                        "Rendered %d × %d in %s  ·  %,d rays  ·  %s rays/s  ·  %d thread%s", s.width(), s.height(),
                        seconds(s.nanos()), s.rays(), millions(s.raysPerSecond()), s.threads(),
                        s.threads() == 1 ? "" : "s"));
                if (inspected != null) {
                    inspect(inspected.x, inspected.y);
                }
            }
            case CANCELLED -> {
                if (reportedRequest == latestRequest) {
                    // cancelled for a request whose errors the status bar already shows
                    status.progress.setValue(0);
                    status.progress.setString("");
                    return;
                }
                int pct = percent(s.tilesDone(), s.tilesTotal());
                // the bar and the message say the same share
                status.progress.setValue((int) Math.round(status.progress.getMaximum() * s.tilesDone() / (double) s.tilesTotal()));
                status.progress.setString(pct + " %");
                status.message.setText(String.format(Locale.ROOT,
                        "Cancelled at %d %% after %s (%d of %d tiles)", pct,
                        seconds(s.nanos()), s.tilesDone(), s.tilesTotal()));
            }
            case FAILED -> {
                status.message.setText("The render failed");
                CompletableFuture.runAsync(() -> {
                    try {
                        r.job().await();
                    } catch (RenderException e) {
                        String why = e.getCause() instanceof OutOfMemoryError
                                ? RenderMemory.outOfMemory("rendering " + r.image.getWidth() + " × " + r.image.getHeight())
                                : String.valueOf(e.getCause());
                        SwingUtilities.invokeLater(() -> status.message.setText("The render failed: " + why));
                    }
                }, inspectorThread);
            }
        }
    }

    /** Called on a timer while a render runs: repaints changed tiles, updates the status bar. */
    private void frame() {
        Rendering r = shown;
        if (r == null) {
            return;
        }
        for (Tile t : r.drainChanged()) {
            view.paintImageArea(t.x(), t.y(), t.width(), t.height());
        }
        long now = System.nanoTime();
        if (r.finished() || now - lastStatusNanos < STATUS_MILLIS * 1_000_000L) {
            return;
        }
        lastStatusNanos = now;
        int done = r.tilesDone(), total = r.tilesTotal();
        double fraction = (double) done / total;
        status.progress.setValue((int) Math.round(fraction * status.progress.getMaximum()));
        status.progress.setString(percent(done, total) + " %");
        long elapsed = r.elapsedNanos();
        long left = timeLeft(now, r.pixelsDone(), r.pixelsTotal());
        String leftText = left >= 0 && elapsed > 300_000_000L ? "  ·  about " + seconds(left) + " left" : "";
        RenderSettings rs = r.scene.settings();
        status.message.setText(String.format(Locale.ROOT, "Rendering %d × %d%s  ·  %s elapsed%s  ·  %d of %d tiles",
                rs.width(), rs.height(), r.region != null ? " (region " + r.region.width() + " × " + r.region.height() + ")" : "",
                seconds(elapsed), leftText, done, total));
    }

    /** Seconds over which the rate of the time-left estimate is measured. */
    static final long RATE_WINDOW_NANOS = 1_500_000_000L;

    /**
     * Nanoseconds left at the rate of the last {@link #RATE_WINDOW_NANOS}, in pixels per second
     * (so that the first, slower tiles of a render, and tiles of other sizes, do not skew it), or
     * -1 while the window is too short to tell.
     */
    private long timeLeft(long now, long pixelsDone, long pixelsTotal) {
        progressSamples.addLast(new long[] {now, pixelsDone});
        while (progressSamples.size() > 2 && now - progressSamples.peekFirst()[0] > RATE_WINDOW_NANOS) {
            progressSamples.removeFirst();
        }
        return estimateLeft(progressSamples.peekFirst(), now, pixelsDone, pixelsTotal);
    }

    /** The estimate of {@link #timeLeft} from the oldest sample of the window. */
    static long estimateLeft(long[] oldest, long now, long pixelsDone, long pixelsTotal) {
        long dt = now - oldest[0], dp = pixelsDone - oldest[1];
        if (dt < 250_000_000L || dp <= 0) {
            return -1;
        }
        return (long) ((pixelsTotal - pixelsDone) * (double) dt / dp);
    }

    private static int percent(int done, int total) {
        return (int) Math.floor(100.0 * done / Math.max(1, total));
    }

    static String seconds(long nanos) {
        double s = nanos / 1e9;
        if (s < 10) {
            return String.format(Locale.ROOT, "%.2f s", s);
        }
        if (s < 120) {
            return String.format(Locale.ROOT, "%.1f s", s);
        }
        long whole = Math.round(s);
        return String.format(Locale.ROOT, "%d min %02d s", whole / 60, whole % 60);
    }

    static String millions(double perSecond) {
        return perSecond >= 1e6 ? String.format(Locale.ROOT, "%.2f M", perSecond / 1e6)
                : String.format(Locale.ROOT, "%.0f k", perSecond / 1e3);
    }

    private void editSettings() {
        RenderSettings written = shown != null ? shown.written : RenderSettings.DEFAULT;
        Optional<WindowSettings> chosen = SettingsDialog.ask(this, settings, written);
        chosen.ifPresent(this::applySettings);
    }

    /** Sets new render settings, remembers them and renders again if they changed. */
    void applySettings(WindowSettings s) {
        if (s.equals(settings)) {
            return;
        }
        settings = s;
        s.save(prefs);
        updateOverrides();
        render();
    }

    /** Uses the scene file's own settings again (keeping the threads). */
    void clearOverrides() {
        if (settings.hasOverrides()) {
            applySettings(settings.withoutOverrides());
        }
    }

    /** Shows the overrides in the status bar and the title while there are some. */
    private void updateOverrides() {
        boolean any = settings.hasOverrides();
        status.overrides.setText(any ? "Overrides: " + settings.describeOverrides() + "  ✕" : " ");
        status.overrides.setVisible(any);
        clearOverridesAction.setEnabled(any);
        updateTitle();
    }

    // ------------------------------------------------------------------ region, view, compare

    private EditorSearch search() {
        if (search == null) {
            search = new EditorSearch(this, editor.textArea());
        }
        return search;
    }

    private void armRegion() {
        if (view.image() == null) {
            return;
        }
        view.armRegion(true);
        status.message.setText("Drag a rectangle on the image to render that part (Shift+drag works at any time)");
    }

    /** Renders only {@code r} from now on (null: the whole image). */
    void setRegion(Region r) {
        region = r;
        view.setRegion(r);
        clearRegionAction.setEnabled(r != null);
        render();
    }

    Region region() {
        return region;
    }

    private void clearRegion() {
        if (region != null) {
            setRegion(null);
        }
    }

    private void setDarkTheme(boolean dark) {
        prefs.putBoolean(DARK_THEME_KEY, dark);
        darkThemeAction.putValue(Action.SELECTED_KEY, dark);
        RaytracerWindow.installLookAndFeel(dark);
        com.formdev.flatlaf.FlatLaf.updateUI();
        editor.applyTheme(dark);
    }

    /** The view's exposure, curve and clipping, from the toolbar. */
    private void updateView() {
        ViewTransform v = new ViewTransform(((Number) exposure.getValue()).doubleValue(), srgbView.isSelected(),
                clipView.isSelected());
        if (v.equals(viewTransform)) {
            return;
        }
        viewTransform = v;
        Rendering r = shown;
        if (r != null) {
            r.setView(v);
            view.imageChanged();
        }
        updateHistogram();
        String d = v.describe();
        status.message.setText(d.isEmpty() ? "View: the model's linear 8-bit values" : "View: " + d + " (display only)");
    }

    /** Sets the view (for tests): exposure in stops, sRGB curve, clipped pixels marked. */
    void setView(double stops, boolean srgb, boolean clipping) {
        srgbView.setSelected(srgb);
        clipView.setSelected(clipping);
        exposure.setValue(stops);
        updateView();
    }

    ViewTransform viewTransform() {
        return viewTransform;
    }

    private void updateHistogram() {
        Rendering r = shown;
        Framebuffer fb = r == null ? null : r.framebuffer();
        if (fb == null) {
            return;
        }
        histogram.show(HistogramPanel.count(fb, viewTransform.stops(), r::rendered));
    }

    HistogramPanel histogram() {
        return histogram;
    }

    HistoryStrip history() {
        return history;
    }

    private void compareWith(HistoryStrip.Entry e, ImageView.Compare mode) {
        Rendering r = shown;
        if (e == null || mode == ImageView.Compare.OFF || r == null) {
            view.setCompare(null, ImageView.Compare.OFF);
            return;
        }
        if (mode == ImageView.Compare.DIFFERENCE) {
            int[] largest = new int[1];
            BufferedImage d = HistoryStrip.difference(e.image(), r.image, largest);
            view.setCompare(d, mode);
            status.message.setText(largest[0] == 0 ? "No difference: the images are identical"
                    : String.format(Locale.ROOT, "Difference: largest %d of 255 in a channel, shown × %.1f", largest[0],
                    255.0 / largest[0]));
        } else {
            view.setCompare(e.image(), mode);
            status.message.setText((mode == ImageView.Compare.SPLIT ? "Left of the line: " : "Shown: ") + e.label());
        }
    }

    WindowSettings settings() {
        return settings;
    }

    // ---------------------------------------------------------------------- image and pixels

    private void saveImage() {
        Rendering r = shown;
        if (r == null || r.framebuffer() == null) {
            return;
        }
        Framebuffer fb = r.framebuffer();
        ImageChooser.Choice choice = ImageChooser.ask(this, lastImagePath != null ? lastImagePath
                : Path.of(prefs.get("dir.images", System.getProperty("user.dir")))
                        .resolve(baseName() + ".png"), fb.hasCoverage());
        if (choice == null) {
            return;
        }
        String problem = choice.options().problemWith(choice.format());
        if (problem != null) {
            error("Cannot save " + choice.path().getFileName(), problem);
            return;
        }
        Path target = choice.path();
        if (Files.exists(target) && !confirmOverwrite(target)) {
            return;
        }
        boolean partial = !r.finished() || !r.stats().completed();
        status.message.setText("Saving " + target.getFileName() + "…");
        CompletableFuture.runAsync(() -> {
            try {
                raytracer.math.Rgb bg = r.scene.background();
                ImageFiles.write(PixelRows.of(fb), target, choice.format(),
                        choice.options().withBackground(bg.r(), bg.g(), bg.b()));
                SwingUtilities.invokeLater(() -> {
                    lastImagePath = target;
                    prefs.put("dir.images", target.toAbsolutePath().getParent().toString());
                    status.message.setText("Saved " + target.getFileName() + " (" + choice.format().name() + ", "
                            + fb.width() + " × " + fb.height() + ", " + choice.options().bitsFor(choice.format()) + "-bit"
                            + (choice.options().alpha() ? ", alpha" : "")
                            + (partial ? ", unfinished render" : "") + ")");
                });
            } catch (IOException | RuntimeException | OutOfMemoryError e) {
                String why = e instanceof OutOfMemoryError ? RenderMemory.outOfMemory("writing the image")
                        : String.valueOf(e.getMessage());
                SwingUtilities.invokeLater(() -> error("Cannot save " + target.getFileName(), why));
            }
        }, inspectorThread);
    }

    private String baseName() {
        if (file == null) {
            return "render";
        }
        String n = file.getFileName().toString();
        int dot = n.lastIndexOf('.');
        return dot > 0 ? n.substring(0, dot) : n;
    }

    /** Puts the divider between the editor and the tabs below it at {@code f} of the height (for screenshots). */
    void setEditorShare(double f) {
        sideSplit.setDividerLocation(f);
    }

    /** Shows pixel (x, y) in the status bar as when the pointer is over it (for screenshots). */
    void showPixelForTests(int x, int y) {
        showPixel(x, y);
    }

    private void showPixel(int x, int y) {
        Rendering r = shown;
        if (x < 0 || r == null) {
            status.pixel.setText(" ");
            return;
        }
        Framebuffer fb = r.framebuffer();
        if (fb == null || !r.rendered(x, y)) {
            status.pixel.setText(String.format(Locale.ROOT, "x %d  y %d  ·  not rendered yet", x, y));
            return;
        }
        int v = fb.rgb8(x, y);
        status.pixel.setText(String.format(Locale.ROOT, "x %d  y %d  ·  RGB %.3f %.3f %.3f  ·  %d %d %d", x, y,
                fb.get(x, y, 0), fb.get(x, y, 1), fb.get(x, y, 2), v >> 16 & 0xFF, v >> 8 & 0xFF, v & 0xFF));
    }

    /** Shows in the inspector how pixel (x, y) of the image shown got its colour. */
    void inspect(int x, int y) {
        Rendering r = shown;
        if (r == null) {
            return;
        }
        inspected = new Point(x, y);
        view.setInspected(inspected);
        bottomTabs.setSelectedComponent(inspector);
        Scene scene = r.scene;
        CompletableFuture.supplyAsync(() -> {
            PrimaryRays camera = new PrimaryRays(scene.camera(), scene.settings().width(), scene.settings().height());
            ShadingTrace trace = new Tracer(r.prepared).explain(camera.through(x + 0.5, y + 0.5));
            Framebuffer fb = r.framebuffer();
            Rgb value = fb != null && r.rendered(x, y) ? new Rgb(fb.get(x, y, 0), fb.get(x, y, 1), fb.get(x, y, 2)) : null;
            return new InspectorReport.Pixel(x, y, value, scene.settings(), trace);
        }, inspectorThread).thenAccept(p -> SwingUtilities.invokeLater(() -> {
            if (shown == r && inspected != null && inspected.x == x && inspected.y == y) {
                inspector.show(p);
            }
        }));
    }

    private void showZoom() {
        if (view.image() == null) {
            status.zoom.setText(" ");
            return;
        }
        int pct = (int) Math.round(view.scale() * 100);
        status.zoom.setText(view.isFit() ? "Fit (" + pct + " %)" : pct + " %");
    }

    private void showCaret() {
        int[] lc = editor.caretLineColumn();
        status.caret.setText("Ln " + lc[0] + ", Col " + lc[1]);
    }

    // --------------------------------------------------------------------------- lifecycle

    private void quit() {
        if (!confirmDiscard("quit")) {
            return;
        }
        saveGeometry();
        close();
    }

    /** Stops everything and closes the window without asking (also for tests). */
    void close() {
        frameTimer.stop();
        checkTimer.stop();
        checker.shutdownNow();
        controller.shutdown();
        watcher.close();
        inspectorThread.shutdownNow();
        // a closed frame can stay reachable (from Swing's static state) for a while: keep its
        // images and framebuffers from staying with it
        view.release();
        shown = null;
        dispose();
    }

    private void saveGeometry() {
        Rectangle b = getBounds();
        prefs.putInt("window.x", b.x);
        prefs.putInt("window.y", b.y);
        prefs.putInt("window.width", b.width);
        prefs.putInt("window.height", b.height);
        prefs.putBoolean("window.maximized", (getExtendedState() & MAXIMIZED_BOTH) == MAXIMIZED_BOTH);
        if (sideSplit.isVisible() && mainSplit.getWidth() > 0) {
            prefs.putDouble("split.main", mainSplit.getDividerLocation() / (double) mainSplit.getWidth());
        }
        if (sideSplit.getHeight() > 0) {
            prefs.putDouble("split.side", sideSplit.getDividerLocation() / (double) sideSplit.getHeight());
        }
    }

    private void restoreGeometry() {
        Dimension screen = Toolkit.getDefaultToolkit().getScreenSize();
        int w = prefs.getInt("window.width", Math.min(1320, screen.width - 40));
        int h = prefs.getInt("window.height", Math.min(820, screen.height - 60));
        setSize(Math.max(640, w), Math.max(420, h));
        int x = prefs.getInt("window.x", Integer.MIN_VALUE), y = prefs.getInt("window.y", Integer.MIN_VALUE);
        if (x == Integer.MIN_VALUE || x > screen.width - 100 || y > screen.height - 100 || x < -50 || y < -50) {
            setLocationRelativeTo(null);
        } else {
            setLocation(x, y);
        }
        if (prefs.getBoolean("window.maximized", false)) {
            setExtendedState(MAXIMIZED_BOTH);
        }
        double main = prefs.getDouble("split.main", 0.55), side = prefs.getDouble("split.side", 0.6);
        SwingUtilities.invokeLater(() -> {
            mainSplit.setDividerLocation(clamp(main));
            sideSplit.setDividerLocation(clamp(side));
        });
    }

    private static double clamp(double f) {
        return Math.max(0.15, Math.min(0.9, f));
    }

    private void about() {
        JLabel text = new JLabel("<html><h2>" + APP_NAME + "</h2><p>A raytracer of the reference shading model:"
                + "<br>directional lights, Phong highlights, shadows and mirror reflections.</p>"
                + "<p><br>Java " + System.getProperty("java.version") + "</p></html>");
        JOptionPane.showMessageDialog(this, text, "About " + APP_NAME, JOptionPane.PLAIN_MESSAGE);
    }

    /** An error dialog whose message repeats its title, which some desktops do not show. */
    private void error(String title, String detail) {
        JOptionPane.showMessageDialog(this, title + "\n" + detail, title, JOptionPane.ERROR_MESSAGE);
    }

    // ------------------------------------------------------------------------ for the tests

    ImageView view() {
        return view;
    }

    SceneEditor editor() {
        return editor;
    }

    ProblemsPanel problems() {
        return problems;
    }

    InspectorPanel inspector() {
        return inspector;
    }

    StatusBar status() {
        return status;
    }

    String bottomTabTitle() {
        return bottomTabs.getTitleAt(0);
    }

    /** The render shown, or null. */
    Rendering shown() {
        return shown;
    }

    Path file() {
        return file;
    }

    RenderController controller() {
        return controller;
    }

    /** Shows the Histogram tab (for screenshots). */
    void showHistogramForTests() {
        bottomTabs.setSelectedComponent(histogram);
    }

    EditorSearch searchForTests() {
        return search();
    }

    /** Save Scene As with {@code target} chosen, as if typed in the dialog (for tests). */
    boolean saveSceneAsForTests(Path target) {
        return saveSceneTo(target);
    }

    // ------------------------------------------------------------------------------ helpers

    private static KeyStroke key(int code) {
        return KeyStroke.getKeyStroke(code, Toolkit.getDefaultToolkit().getMenuShortcutKeyMaskEx());
    }

    private static KeyStroke key(int code, int extra) {
        return KeyStroke.getKeyStroke(code, Toolkit.getDefaultToolkit().getMenuShortcutKeyMaskEx() | extra);
    }

    private static Action toggle(String name, String id, String tip, java.util.function.Consumer<ActionEvent> run) {
        Action a = action(name, id, null, null, tip, run);
        a.putValue(Action.SELECTED_KEY, false);
        return a;
    }

    static boolean selected(Action a) {
        return Boolean.TRUE.equals(a.getValue(Action.SELECTED_KEY));
    }

    private static Action action(String name, String id, KeyStroke key, Icons.Shape icon, String tip,
                                 java.util.function.Consumer<ActionEvent> run) {
        AbstractAction a = new AbstractAction(name) {
            @Override
            public void actionPerformed(ActionEvent e) {
                run.accept(e);
            }
        };
        a.putValue(Action.ACTION_COMMAND_KEY, id);
        a.putValue(Action.SHORT_DESCRIPTION, tip);
        if (key != null) {
            a.putValue(Action.ACCELERATOR_KEY, key);
        }
        if (icon != null) {
            a.putValue(Action.SMALL_ICON, Icons.of(icon));
        }
        return a;
    }
}
