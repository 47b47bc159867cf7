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
import raytracer.scene.Animation;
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
            return new Options(Preferences.userRoot().node("raytracer/window"), RenderController.SceneCompiler::standard);
        }
    }

    static final String APP_NAME = "Raytracer";
    /** The preference that keeps the dark theme on. */
    static final String DARK_THEME_KEY = "view.dark";
    /** Share of the heap the history of renders may hold. */
    static final double HISTORY_SHARE = 0.25;
    /**
     * The share of the side's height the editor takes until the user moves the divider: the tabs
     * below it (Problems, Pixel Inspector, Histogram) get a fifth, enough for a few errors.
     */
    static final double EDITOR_SHARE = 0.8;

    /** The Problems list shows at most this many errors, then how many more there are. */
    static final int MAX_PROBLEMS_SHOWN = ProblemsPanel.MAX_SHOWN;
    static final String DEFAULT_SCENE_NAME = "showcase.scene";
    static final String DEFAULT_SCENE_RESOURCE = "/raytracer/ui/showcase.scene";
    /** Interval of the progressive display's updates (20 per second). */
    private static final int FRAME_MILLIS = 50;
    /**
     * Interval of the updates until a render's first tile is shown: its first tile is on screen
     * within a few milliseconds of being done rather than up to a whole frame later.
     */
    private static final int FIRST_FRAME_MILLIS = 5;
    /**
     * {@code -Draytracer.timing=true}: the window prints on standard error how long each render
     * took from the request (Render, opening a file) to its first tile on screen
     * (docs/performance.md measures it so).
     */
    private static final boolean TIMING = Boolean.getBoolean("raytracer.timing");
    /** When the latest render was asked for, and whether its first tile has been drawn. */
    private long requestNanos;
    private boolean firstTileDrawn = true;
    private Rendering timed;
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
    /** The frame bar under the image, shown for an animated scene. */
    private final FrameBar frameBar;
    private final JMenu recentMenu = new JMenu("Open Recent");
    private final Timer frameTimer = new Timer(FRAME_MILLIS, e -> frame());
    /** Checks the text for errors once typing pauses for this long. */
    static final int CHECK_DELAY_MILLIS = 600;
    private final Timer checkTimer = new Timer(CHECK_DELAY_MILLIS, e -> checkNow());
    /** The check of the editor's text in progress or waiting, interrupted by the next one (on the event thread). */
    private java.util.concurrent.Future<?> runningCheck;
    private final ExecutorService checker = Executors.newSingleThreadExecutor(r -> {
        Thread t = new Thread(r, "scene-checker");
        t.setDaemon(true);
        return t;
    });
    private volatile long checkGeneration;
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
    /** The frames of the animation rendered, kept to be shown, played and exported. */
    private final FrameStore frames = new FrameStore();
    /** The frames of the editor's scene as last read ({@link Animation#STILL}: no frame bar). */
    private Animation animation = Animation.STILL;
    /** The frame the frame bar is on, from 1. */
    private int currentFrame = 1;
    /** What each request renders from, to tell whether its frame joins the frames kept. */
    private final java.util.Map<Long, FrameStore.Key> requestKeys = new java.util.HashMap<>();
    /** What the render shown was rendered from (to explain its pixels once its scene is let go of). */
    private FrameStore.Key shownKey;
    /** Whether the render shown joins the frames kept once it completes (a whole frame of their scene). */
    private boolean keepShown;
    /** Whether the render shown is a frame of a Render Animation. */
    private boolean shownByRun;
    /** The Render Animation in progress, or null. */
    private AnimationRun run;
    /** A Render Animation stopped by Esc while its frame still renders: said when that frame ends. */
    private AnimationRun stoppedRun;
    /** Steps through the frames rendered while playing. */
    private final Timer playTimer = new Timer(1000, e -> playNext());
    /** Bytes held by the frames kept (read by the loader thread). */
    private volatile long keptBytes;
    /** What the frames kept hold, for a message that a render does not fit (read by the loader thread). */
    private volatile String keptNote = "";
    /** The scene prepared again to explain a pixel of a frame whose scene was let go of (inspector thread). */
    private Rendering explainedFor;
    /** Counts the pixels asked to be explained, so that a request overtaken by a newer one is dropped. */
    private final java.util.concurrent.atomic.AtomicLong explanations = new java.util.concurrent.atomic.AtomicLong();
    private raytracer.render.PreparedScene explainedScene;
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
            "Render the scene as it is in the editor (of an animation, the frame shown)", e -> render());
    final Action renderAnimationAction = action("Render Animation", "menu.renderAnimation",
            key(KeyEvent.VK_R, InputEvent.SHIFT_DOWN_MASK), Icons.Shape.RENDER_ANIMATION,
            "Render every frame not rendered yet, one after the other (Esc stops, keeping the frames done)",
            e -> renderAnimation());
    final Action playAction = action("Play", "menu.play", key(KeyEvent.VK_P), Icons.Shape.PLAY,
            "Play the frames rendered at the scene's frames per second, looping; again to pause", e -> togglePlay());
    final Action previousFrameAction = action("Previous Frame", "menu.previousFrame",
            KeyStroke.getKeyStroke(KeyEvent.VK_LEFT, InputEvent.ALT_DOWN_MASK), Icons.Shape.PREVIOUS,
            "Show the frame before", e -> stepFrame(-1));
    final Action nextFrameAction = action("Next Frame", "menu.nextFrame",
            KeyStroke.getKeyStroke(KeyEvent.VK_RIGHT, InputEvent.ALT_DOWN_MASK), Icons.Shape.NEXT,
            "Show the frame after", e -> stepFrame(1));
    final Action firstFrameAction = action("First Frame", "menu.firstFrame",
            KeyStroke.getKeyStroke(KeyEvent.VK_HOME, InputEvent.ALT_DOWN_MASK), Icons.Shape.FIRST,
            "Show the first frame", e -> chooseFrame(1));
    final Action lastFrameAction = action("Last Frame", "menu.lastFrame",
            KeyStroke.getKeyStroke(KeyEvent.VK_END, InputEvent.ALT_DOWN_MASK), Icons.Shape.LAST,
            "Show the last frame", e -> chooseFrame(animation.frames()));
    final Action exportAnimationAction = action("Export Animation…", "menu.exportAnimation", null, null,
            "Save the frames rendered as numbered image files or as an animated GIF", e -> exportAnimation());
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
        problems.onSelect(this::goToError);

        bottomTabs.addTab("Problems", problems);
        bottomTabs.addTab("Pixel Inspector", inspector);
        bottomTabs.addTab("Histogram", histogram);
        bottomTabs.setName("bottomTabs");
        sideSplit = new JSplitPane(JSplitPane.VERTICAL_SPLIT, editor, bottomTabs);
        sideSplit.setResizeWeight(0.75);
        sideSplit.setBorder(null);
        sideSplit.setContinuousLayout(true);
        frameBar = new FrameBar(new Action[] {firstFrameAction, previousFrameAction, playAction, nextFrameAction,
                lastFrameAction}, renderAction, renderAnimationAction);
        frameBar.onChoose(this::chooseFrame);
        JPanel viewPanel = new JPanel(new BorderLayout());
        viewPanel.add(view, BorderLayout.CENTER);
        JPanel underImage = new JPanel(new BorderLayout());
        underImage.add(frameBar, BorderLayout.NORTH);
        underImage.add(history, BorderLayout.SOUTH);
        viewPanel.add(underImage, BorderLayout.SOUTH);
        history.onCompare(this::compareWith);
        // on the image, as in a timeline: Space plays, the arrows step, Home and End go to the ends
        bindKey(view, KeyEvent.VK_SPACE, playAction);
        bindKey(view, KeyEvent.VK_LEFT, previousFrameAction);
        bindKey(view, KeyEvent.VK_RIGHT, nextFrameAction);
        bindKey(view, KeyEvent.VK_HOME, firstFrameAction);
        bindKey(view, KeyEvent.VK_END, lastFrameAction);
        bindKey(frameBar.slider(), KeyEvent.VK_SPACE, playAction);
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
        playTimer.setCoalesce(true);
        updateAnimationActions();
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
        fileMenu.add(item(exportAnimationAction));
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
        renderMenu.add(item(renderAnimationAction));
        renderMenu.add(item(cancelAction));
        renderMenu.addSeparator();
        renderMenu.add(item(regionAction));
        renderMenu.add(item(clearRegionAction));
        renderMenu.add(checkItem(alphaAction));
        renderMenu.addSeparator();
        renderMenu.add(item(settingsAction));
        renderMenu.add(item(clearOverridesAction));
        bar.add(renderMenu);

        JMenu animationMenu = menu("Animation", KeyEvent.VK_A);
        animationMenu.add(item(playAction));
        animationMenu.addSeparator();
        animationMenu.add(item(previousFrameAction));
        animationMenu.add(item(nextFrameAction));
        animationMenu.add(item(firstFrameAction));
        animationMenu.add(item(lastFrameAction));
        animationMenu.addSeparator();
        animationMenu.add(item(renderAnimationAction, "menu.animation.renderAnimation"));
        animationMenu.add(item(exportAnimationAction, "menu.animation.exportAnimation"));
        bar.add(animationMenu);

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
                goToLineAction, renderAction, renderAnimationAction, cancelAction, regionAction, clearRegionAction,
                settingsAction, playAction, previousFrameAction, nextFrameAction, firstFrameAction, lastFrameAction,
                fitAction, actualAction, zoomInAction, zoomOutAction, togglePanelAction);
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

    /** {@code key} without modifiers does {@code a} while {@code c} has the focus. */
    private static void bindKey(javax.swing.JComponent c, int key, Action a) {
        String id = "frames." + a.getValue(Action.ACTION_COMMAND_KEY);
        c.getInputMap(javax.swing.JComponent.WHEN_FOCUSED).put(KeyStroke.getKeyStroke(key, 0), id);
        c.getActionMap().put(id, a);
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

    /** Shows an error in the editor: in the editor's file, or in the included file it is in, which is opened. */
    private void goToError(SceneError err) {
        if (!err.file().equals(errorFileName)) {
            Path p = Path.of(err.file());
            if (!Files.isRegularFile(p)) {
                return;
            }
            openFile(p);
            if (!err.file().equals(errorFileName)) {
                return; // not opened (the edits of the scene were kept)
            }
        }
        editor.goTo(err.line(), err.column(), err.length());
    }

    private void openDropped(Path p) {
        toFront();
        openFile(p);
    }

    private void setDocument(Path p, String text) {
        file = p;
        lastRenderTime = null;
        // another scene: its frames are its own
        endRun();
        discardFrames();
        currentFrame = 1;
        setAnimation(Animation.STILL);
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
            // the files the scene names may have changed too: its frames are rendered again
            endRun();
            discardFrames();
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

    /**
     * Renders the editor's text with the current settings (cancelling any render in progress):
     * of an animation, the frame the frame bar is on.
     */
    void render() {
        endRun();
        stoppedRun = null;
        stopPlaying();
        Path base = baseDir();
        view.armRegion(false);
        raytracer.scene.Frame f = frameToRender(currentFrame);
        boolean showsThisFrame = shown != null && shown.finished() && shown.frame.number() == f.number();
        Framebuffer kept = null;
        if (region != null && showsThisFrame && shown.framebuffer() != null) {
            kept = shown.framebuffer();
            if (kept.depth() >= 4) {
                kept = kept.flattened(); // a region over many regions: read through one level only
            }
        }
        // outside a region, another frame's pixels are not kept: the region is rendered over a checkerboard
        BufferedImage previous = shown != null && shown.finished() && (region == null || kept != null) ? shown.image : null;
        FrameStore.Key key = currentKey();
        boolean replaces = !frames.isEmpty() && !frames.matches(key);
        requestNanos = System.nanoTime();
        firstTileDrawn = false;
        latestRequest = controller.submit(new RenderController.Request(editor.text(), errorFileName, base, settings,
                previous, region, kept, selected(alphaAction), viewTransform, f, 1, replaces));
        requestFiles.put(latestRequest, errorFileName);
        requestKeys.put(latestRequest, key);
        cancelAction.setEnabled(true);
        if (shown == null || shown.finished()) {
            status.progress.setIndeterminate(true);
            status.progress.setString("");
            status.message.setText(replaces ? "Reading the scene… (the frames rendered before the changes are let go)"
                    : "Reading the scene…");
        }
    }

    /** The folder the scene's file names are read from. */
    private Path baseDir() {
        return file != null ? file.toAbsolutePath().getParent() : Path.of("").toAbsolutePath();
    }

    /** What a render of the editor's text would be rendered from now. */
    private FrameStore.Key currentKey() {
        return new FrameStore.Key(editor.text(), errorFileName, baseDir(), settings, selected(alphaAction));
    }

    /** Frame {@code n} of the scene as last read ({@link raytracer.scene.Frame#STILL} for a still). */
    private raytracer.scene.Frame frameToRender(int n) {
        return animation.isStill() ? raytracer.scene.Frame.STILL
                : animation.frame(Math.max(1, Math.min(n, animation.frames())));
    }

    // -------------------------------------------------------------------------- animation

    /** A Render Animation in progress: the frames it renders, one after the other, from one text. */
    private static final class AnimationRun {
        final FrameStore.Key key;
        final WindowSettings settings;
        Animation animation;
        List<Integer> todo;
        /** The place in {@link #todo} of the frame rendering. */
        int index;
        /** Whether the frames kept (of another text) go when its first frame starts. */
        final boolean replaces;
        final long startNanos = System.nanoTime();
        int done;
        long rays;

        AnimationRun(FrameStore.Key key, WindowSettings settings, Animation animation, List<Integer> todo, boolean replaces) {
            this.key = key;
            this.settings = settings;
            this.animation = animation;
            this.todo = todo;
            this.replaces = replaces;
        }

        int frame() {
            return todo.get(Math.min(index, todo.size() - 1));
        }
    }

    /**
     * Renders, one after the other, every frame that is not rendered yet from the editor's text
     * and settings (all of them after an edit), showing each as it renders and keeping it when
     * it completes. Esc stops it; the frames done stay.
     */
    void renderAnimation() {
        if (animation.isStill()) {
            return;
        }
        endRun();
        stopPlaying();
        FrameStore.Key key = currentKey();
        List<Integer> todo = frames.matches(key) ? frames.missing(animation.frames()) : allFrames(animation.frames());
        if (todo.isEmpty()) {
            status.message.setText("All " + animation.frames() + " frames are rendered: Render Frame (Ctrl+R) renders"
                    + " the one shown again; after an edit, Render Animation renders them all again");
            return;
        }
        view.armRegion(false);
        run = new AnimationRun(key, settings, animation, todo, !frames.isEmpty() && !frames.matches(key));
        updateAnimationActions();
        submitRunFrame();
    }

    private static List<Integer> allFrames(int count) {
        List<Integer> all = new java.util.ArrayList<>(count);
        for (int k = 1; k <= count; k++) {
            all.add(k);
        }
        return all;
    }

    /** Starts the render of the run's next frame. */
    private void submitRunFrame() {
        AnimationRun a = run;
        int k = a.frame();
        currentFrame = k;
        frameBar.setFrame(k);
        frameBar.setRendering(k);
        BufferedImage previous = shown != null && shown.finished() ? shown.image : null;
        boolean first = a.index == 0 && a.done == 0;
        latestRequest = controller.submit(new RenderController.Request(a.key.source(), a.key.fileName(),
                a.key.baseDir(), a.settings, previous, null, null, a.key.coverage(), viewTransform,
                a.animation.frame(k), first ? a.todo.size() : 1, first && a.replaces));
        requestFiles.put(latestRequest, a.key.fileName());
        requestKeys.put(latestRequest, a.key);
        cancelAction.setEnabled(true);
        if (shown == null || shown.finished()) {
            status.progress.setIndeterminate(true);
            status.message.setText(String.format(Locale.ROOT, "Reading frame %d (%d of %d)…", k, a.index + 1,
                    a.todo.size()));
        }
    }

    /** Ends the Render Animation in progress, if any (its frame rendering is not stopped here). */
    private void endRun() {
        if (run != null) {
            run = null;
            frameBar.setRendering(-1);
            updateAnimationActions();
        }
    }

    private String runStopped(AnimationRun a) {
        return String.format(Locale.ROOT, "Render Animation stopped at frame %d: %d of %d frames are rendered and kept",
                a.frame(), frames.count(), a.animation.frames());
    }

    /** The run's frame has completed (and is kept): the next one, or the end. */
    private void runFrameDone(AnimationRun a, RenderStats s) {
        a.done++;
        a.rays += s.rays();
        a.index++;
        if (a.index < a.todo.size()) {
            submitRunFrame();
            return;
        }
        endRun();
        long nanos = System.nanoTime() - a.startNanos;
        double secs = nanos / 1e9;
        lastRenderTime = seconds(nanos);
        updateTitle();
        status.progress.setValue(status.progress.getMaximum());
        status.progress.setString("100 %");
        status.message.setText(String.format(Locale.ROOT,
                "Rendered %d frame%s of %d × %d in %s  ·  %.1f frames per minute  ·  %s rays/s  ·  %d of %d frames rendered",
                a.done, a.done == 1 ? "" : "s", s.width(), s.height(), seconds(nanos), secs > 0 ? 60 * a.done / secs : 0,
                millions(secs > 0 ? a.rays / secs : 0), frames.count(), a.animation.frames()));
    }

    /**
     * What the scene's text says of its frames, from a render or from checking the text: shows
     * the frame bar for an animation, hides it for a still.
     */
    private void setAnimation(Animation a) {
        if (a.equals(animation)) {
            return;
        }
        animation = a;
        boolean animated = !a.isStill();
        if (animated) {
            currentFrame = Math.max(1, Math.min(currentFrame, a.frames()));
            frameBar.setAnimation(a.frames(), a.fps());
            frameBar.setFrame(currentFrame);
            updateFrameMarks();
            if (playTimer.isRunning()) {
                playTimer.setDelay(playDelay(a.fps()));
            }
        } else {
            stopPlaying();
            currentFrame = 1;
        }
        if (frameBar.isVisible() != animated) {
            frameBar.setVisible(animated);
            frameBar.getParent().revalidate();
        }
        renderAction.putValue(Action.NAME, animated ? "Render Frame" : "Render");
        updateAnimationActions();
    }

    Animation animation() {
        return animation;
    }

    /** Enables what applies: playing and stepping for an animation, not while it renders; export with frames. */
    private void updateAnimationActions() {
        boolean animated = !animation.isStill(), running = run != null;
        for (Action a : new Action[] {playAction, previousFrameAction, nextFrameAction, firstFrameAction,
                lastFrameAction, renderAnimationAction}) {
            a.setEnabled(animated && !running);
        }
        exportAnimationAction.setEnabled(!frames.isEmpty() && !running);
        frameBar.setScrubbing(!running);
    }

    /** Marks on the slider the frames kept. */
    private void updateFrameMarks() {
        frameBar.setRendered(frames.numbers());
        updateHeld();
        updateAnimationActions();
    }

    /** Lets go of the frames kept. */
    private void discardFrames() {
        stopPlaying();
        if (frames.key() != null) {
            frames.clear();
            updateFrameMarks();
        }
    }

    /** The frames kept (for tests). */
    FrameStore frames() {
        return frames;
    }

    FrameBar frameBar() {
        return frameBar;
    }

    /** The frame the frame bar is on. */
    int currentFrame() {
        return currentFrame;
    }

    boolean playing() {
        return playTimer.isRunning();
    }

    /** Whether a Render Animation is in progress. */
    boolean renderingAnimation() {
        return run != null;
    }

    /** Goes to frame {@code n} (the slider, the frame number typed, the first and last frame). */
    void chooseFrame(int n) {
        if (animation.isStill() || run != null) {
            frameBar.setFrame(currentFrame);
            return;
        }
        n = Math.max(1, Math.min(n, animation.frames()));
        if (controller.busy()) {
            // a frame rendering alone gives way to the frame asked for
            controller.cancel();
        }
        currentFrame = n;
        frameBar.setFrame(n);
        showFrame(n);
    }

    private void stepFrame(int by) {
        chooseFrame(currentFrame + by);
    }

    /** Shows frame {@code n} if it is kept; else says that it is not rendered over the image shown. */
    private void showFrame(int n) {
        Rendering k = frames.get(n);
        if (k != null) {
            display(k);
            return;
        }
        if (shown != null) {
            view.setBanner(String.format(Locale.ROOT, "Frame %d is not rendered (this is frame %d): Render Frame (%s)"
                    + " renders it", n, shown.frame.number(), Shortcuts.describe((KeyStroke) renderAction.getValue(
                    Action.ACCELERATOR_KEY))));
        }
        status.message.setText(String.format(Locale.ROOT, "Frame %d of %d is not rendered yet", n, animation.frames()));
    }

    /** Shows the kept frame {@code k} in place of the render shown. */
    private void display(Rendering k) {
        Rendering before = shown;
        stoppedRun = null;
        setShown(k, frames.key());
        if (before != null && !before.finished()) {
            // its render was cancelled: its end is not shown
            frameTimer.stop();
            renderIdle();
        }
        if (!k.view().equals(viewTransform)) {
            k.setView(viewTransform);
        }
        view.show(k.image, null, false, true);
        view.setProgressive(false);
        view.setBanner(null);
        saveImageAction.setEnabled(true);
        if (inspected != null && (inspected.x >= k.image.getWidth() || inspected.y >= k.image.getHeight())) {
            inspected = null;
            inspector.clear();
        }
        view.setInspected(inspected);
        if (!playTimer.isRunning() && !frameBar.slider().getValueIsAdjusting()) {
            // while the slider is dragged or the frames play, the inspector and histogram wait
            shownFrameSettled();
        }
        updateHeld();
    }

    /** The frame shown stays: the inspector, the histogram and the comparison follow it. */
    private void shownFrameSettled() {
        updateHistogram();
        if (history.selected() != null) {
            compareWith(history.selected(), history.mode());
        }
        if (inspected != null) {
            explain(inspected.x, inspected.y, false);
        }
        if (shown != null && !animation.isStill()) {
            RenderStats st = shown.stats();
            status.message.setText(String.format(Locale.ROOT, "Frame %d of %d%s", shown.frame.number(),
                    animation.frames(), st != null && st.completed() ? "  ·  rendered in " + seconds(st.nanos()) : ""));
        }
    }

    /** Makes {@code r} the render shown; a kept frame no longer shown lets go of its scene. */
    private void setShown(Rendering r, FrameStore.Key key) {
        Rendering old = shown;
        shown = r;
        shownKey = key;
        if (old != null && old != r && frames.contains(old)) {
            old.letGoOfScene();
        }
    }

    private static int playDelay(double fps) {
        return (int) Math.max(1, Math.round(1000 / fps));
    }

    /** Plays the frames rendered, or pauses. */
    private void togglePlay() {
        if (playTimer.isRunning()) {
            stopPlaying();
            return;
        }
        if (animation.isStill() || run != null) {
            return;
        }
        if (frames.isEmpty()) {
            status.message.setText("No frame is rendered yet: Render Animation ("
                    + Shortcuts.describe((KeyStroke) renderAnimationAction.getValue(Action.ACCELERATOR_KEY))
                    + ") renders them");
            return;
        }
        if (controller.busy()) {
            controller.cancel();
        }
        if (!frames.has(currentFrame)) {
            currentFrame = frames.first();
            frameBar.setFrame(currentFrame);
        }
        display(frames.get(currentFrame));
        int delay = playDelay(animation.fps());
        playTimer.setDelay(delay);
        playTimer.setInitialDelay(delay);
        playTimer.start();
        playAction.putValue(Action.NAME, "Pause");
        playAction.putValue(Action.SMALL_ICON, Icons.of(Icons.Shape.PAUSE));
        status.message.setText(String.format(Locale.ROOT, "Playing %d rendered frame%s at %s fps, looping",
                frames.count(), frames.count() == 1 ? "" : "s", FrameBar.fpsText(animation.fps())));
    }

    private void stopPlaying() {
        if (!playTimer.isRunning()) {
            return;
        }
        playTimer.stop();
        playAction.putValue(Action.NAME, "Play");
        playAction.putValue(Action.SMALL_ICON, Icons.of(Icons.Shape.PLAY));
        if (shown != null && frames.contains(shown)) {
            shownFrameSettled();
        }
    }

    /** The play timer's step: the next frame rendered, going round. */
    private void playNext() {
        int n = frames.next(currentFrame);
        if (n < 0 || animation.isStill()) {
            stopPlaying();
            return;
        }
        currentFrame = n;
        frameBar.setFrame(n);
        display(frames.get(n));
    }

    /** Export Animation: the frames rendered as numbered files or a GIF, chosen in a dialog. */
    private void exportAnimation() {
        if (frames.isEmpty()) {
            return;
        }
        int count = frames.animation().frames();
        Path dir = Path.of(prefs.get("dir.images", System.getProperty("user.dir")));
        AnimationExport.Target target;
        try {
            target = AnimationExport.ask(this, dir.resolve(baseName() + "-####.png"), count);
        } catch (IllegalArgumentException e) {
            error("Cannot export the animation", e.getMessage());
            return;
        }
        if (target == null) {
            return;
        }
        List<Integer> numbers = frames.inOrder().stream().map(r -> r.frame.number()).toList();
        List<Path> existing = AnimationExport.existing(target, numbers);
        if (!existing.isEmpty()) {
            String what = existing.size() == 1 ? existing.get(0).getFileName() + " already exists."
                    : existing.size() + " of the files already exist (" + existing.get(0).getFileName() + ", …).";
            if (JOptionPane.showConfirmDialog(this, what + "\nDo you want to replace "
                            + (existing.size() == 1 ? "it" : "them") + "?", "Replace Files", JOptionPane.YES_NO_OPTION,
                    JOptionPane.WARNING_MESSAGE) != JOptionPane.YES_OPTION) {
                return;
            }
        }
        exportAnimationTo(target);
    }

    /** Writes the frames kept to {@code target} on a background thread; completes when written. */
    CompletableFuture<Void> exportAnimationTo(AnimationExport.Target target) {
        List<Rendering> list = frames.inOrder();
        int count = frames.animation().frames();
        double fps = frames.animation().fps();
        String first = target.file(list.get(0).frame.number()).getFileName().toString();
        String last = target.file(list.get(list.size() - 1).frame.number()).getFileName().toString();
        status.message.setText("Exporting " + list.size() + " frames…");
        return CompletableFuture.runAsync(() -> {
            try {
                AnimationExport.write(list, target, fps, n -> SwingUtilities.invokeLater(() -> status.message.setText(
                        String.format(Locale.ROOT, "Exporting frame %d of %d…", Math.min(n + (target.gif() ? 1 : 0),
                                list.size()), list.size()))));
                SwingUtilities.invokeLater(() -> {
                    Path parent = target.path().toAbsolutePath().getParent();
                    if (parent != null) {
                        prefs.put("dir.images", parent.toString());
                    }
                    String missing = list.size() < count ? " (" + (count - list.size()) + " of the " + count
                            + " frames are not rendered)" : "";
                    status.message.setText(target.gif()
                            ? String.format(Locale.ROOT, "Exported %s: %d frames at %s fps%s", first, list.size(),
                                    FrameBar.fpsText(fps), missing)
                            : String.format(Locale.ROOT, "Exported %d frames: %s … %s (%s, 8-bit)%s", list.size(), first,
                                    last, target.format().name(), missing));
                });
            } catch (IOException | RuntimeException | OutOfMemoryError e) {
                String why = e instanceof OutOfMemoryError ? RenderMemory.outOfMemory("writing the frames")
                        : String.valueOf(e.getMessage());
                SwingUtilities.invokeLater(() -> {
                    status.message.setText("The animation was not exported: " + why);
                    error("Cannot export the animation", why);
                });
                throw new java.util.concurrent.CompletionException(e);
            }
        }, inspectorThread);
    }

    /**
     * Parses the editor's text on a background thread, without rendering it, and shows its errors
     * (or clears them) if the text has not changed meanwhile.
     */
    private void checkNow() {
        String text = editor.text();
        String name = errorFileName;
        Path base = baseDir();
        raytracer.scene.Frame frame = frameToRender(currentFrame);
        long id = ++checkGeneration;
        java.util.concurrent.Future<?> previous = runningCheck;
        if (previous != null) {
            previous.cancel(true); // a program that runs long stops at its next statement or value
        }
        runningCheck = checker.submit(() -> {
            if (id != checkGeneration) {
                return; // the text has changed since: only the newest text is checked
            }
            List<SceneError> errors;
            Animation read = null;
            try {
                read = options.compiler().compile(text, name, base, frame).settings().animation();
                errors = List.of();
            } catch (raytracer.lang.SceneException e) {
                errors = e.errors();
            } catch (RuntimeException e) {
                return; // reported when the scene is rendered
            }
            List<SceneError> found = errors;
            Animation frames = read;
            SwingUtilities.invokeLater(() -> {
                if (id == checkGeneration && text.equals(editor.text()) && name.equals(errorFileName)) {
                    showErrors(found);
                    if (frames != null && run == null) {
                        setAnimation(frames);
                    }
                }
            });
        });
    }

    /**
     * Lists {@code errors} and marks those of the editor's file in it, and those of the files it
     * includes at the include (or macro call) that led to them (an empty list clears them).
     */
    private void showErrors(List<SceneError> errors) {
        problems.show(errors);
        editor.showErrors(errors.stream().map(e -> e.seenFrom(errorFileName)).filter(java.util.Objects::nonNull).toList());
        bottomTabs.setTitleAt(0, errors.isEmpty() ? "Problems" : "Problems (" + errors.size() + ")");
    }

    private void cancel() {
        AnimationRun a = run;
        endRun();
        controller.cancel();
        if (shown != null && !shown.finished()) {
            stoppedRun = a;
            status.message.setText("Cancelling…");
        } else {
            status.progress.setIndeterminate(false);
            cancelAction.setEnabled(false);
            if (a != null) {
                status.progress.setValue(0);
                status.progress.setString("");
            }
            status.message.setText(a != null ? runStopped(a) : "Cancelled");
        }
    }

    @Override
    public void sceneFailed(long request, List<SceneError> errors) {
        if (request != latestRequest) {
            return;
        }
        reportedRequest = request;
        AnimationRun a = run;
        endRun();
        showErrors(errors);
        bottomTabs.setSelectedComponent(problems);
        renderIdle();
        status.message.setText((a != null ? "Render Animation stopped at frame " + a.frame() + ": " : "")
                + errors.size() + (errors.size() == 1 ? " error" : " errors")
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
        AnimationRun a = run;
        endRun();
        renderIdle();
        if (a != null) {
            String m = Character.toLowerCase(message.charAt(0)) + message.substring(1);
            message = a.done == 0 ? "Render Animation not started: " + m
                    : "Render Animation stopped at frame " + a.frame() + ": " + m;
        }
        status.message.setText(message);
        if (shown == null) {
            view.setEmptyText(message.replaceFirst(": ", ":\n"));
        }
    }

    @Override
    public long releasableBytes(RenderController.Request request) {
        return heldBytes + (request.replacesKept() ? keptBytes : 0);
    }

    @Override
    public String heldNote(RenderController.Request request) {
        return request.replacesKept() ? "" : keptNote;
    }

    @Override
    public void releaseImages(RenderController.Request request) {
        if (request.replacesKept()) {
            discardFrames();
        }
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
        // what the frames hold is counted once, as theirs
        java.util.Set<BufferedImage> keptImages = frames.images();
        long bytes = 0;
        boolean shownCounted = false;
        Rendering r = shown;
        for (HistoryStrip.Entry e : history.entries()) {
            if (!keptImages.contains(e.image())) {
                bytes += e.bytes();
            }
            shownCounted |= r != null && e.image() == r.image;
        }
        long kept = frames.bytes();
        keptBytes = kept;
        keptNote = frames.isEmpty() ? "" : String.format(Locale.ROOT, ". The window keeps %d rendered frame%s (%s):"
                + " export them (File > Export Animation…); rendering an edited scene lets them go", frames.count(),
                frames.count() == 1 ? "" : "s", RenderMemory.size(kept));
        if (r != null && !shownCounted && !keptImages.contains(r.image)) {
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
        FrameStore.Key key = requestKeys.get(request);
        requestKeys.keySet().removeIf(k -> k <= request);
        stopPlaying();
        Animation a = r.settings.animation();
        if (a.isStill()) {
            discardFrames();
            keepShown = false;
        } else {
            // a whole frame joins the frames of its text; a region only over that very frame kept
            Rendering same = frames.matches(key) ? frames.get(r.frame.number()) : null;
            keepShown = key != null && (r.region == null || same != null && r.base == same.framebuffer());
            if (key != null && !frames.matches(key)) {
                frames.reset(key, a);
            }
            if (run != null && run.animation.frames() != a.frames()) {
                // the text has another number of frames than was known when the run began
                run.animation = a;
                run.todo = allFrames(a.frames());
                run.index = r.frame.number() - 1;
            }
        }
        shownByRun = run != null;
        setAnimation(a);
        if (!a.isStill()) {
            currentFrame = r.frame.number();
            frameBar.setFrame(currentFrame);
            frameBar.setRendering(run != null ? currentFrame : -1);
            updateFrameMarks();
        }
        setShown(r, key);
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
        timed = firstTileDrawn ? null : r;
        frameTimer.setInitialDelay(FIRST_FRAME_MILLIS);
        frameTimer.setDelay(FIRST_FRAME_MILLIS);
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
        if (s.completed() && keepShown && frames.matches(shownKey) && !r.settings.animation().isStill()) {
            frames.put(r);
            updateFrameMarks();
        }
        frameBar.setRendering(-1);
        AnimationRun a = run;
        if (a != null && shownByRun) {
            if (s.completed()) {
                updateHistogram();
                runFrameDone(a, s);
                return;
            }
            endRun();
        }
        if (s.outcome() != RenderStats.Outcome.FAILED && r.framebuffer() != null && !shownByRun) {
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
                if (stoppedRun != null) {
                    AnimationRun stopped = stoppedRun;
                    stoppedRun = null;
                    status.progress.setValue(0);
                    status.progress.setString("");
                    status.message.setText(runStopped(stopped));
                    return;
                }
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
        boolean anyDone = r.tilesDone() > 0;
        for (Tile t : r.drainChanged()) {
            view.paintImageArea(t.x(), t.y(), t.width(), t.height());
        }
        if (anyDone && frameTimer.getDelay() != FRAME_MILLIS) {
            frameTimer.setDelay(FRAME_MILLIS); // the first finished tile is drawn: back to 20 updates a second
        }
        if (anyDone && !firstTileDrawn && r == timed) {
            firstTileDrawn = true;
            if (TIMING) {
                System.err.printf(Locale.ROOT, "first tile on screen %.3f s after the request, %.3f s after the JVM's start%n",
                        (System.nanoTime() - requestNanos) / 1e9,
                        java.lang.management.ManagementFactory.getRuntimeMXBean().getUptime() / 1e3);
            }
        }
        long now = System.nanoTime();
        if (r.finished() || now - lastStatusNanos < STATUS_MILLIS * 1_000_000L) {
            return;
        }
        lastStatusNanos = now;
        int done = r.tilesDone(), total = r.tilesTotal();
        double fraction = (double) done / total;
        RenderSettings rs = r.settings;
        AnimationRun a = run;
        if (a != null && shownByRun) {
            // the bar and the time left are the whole run's: frames done, and the share of this one
            double f = (a.index + fraction) / a.todo.size();
            status.progress.setValue((int) Math.round(f * status.progress.getMaximum()));
            status.progress.setString((int) Math.floor(100 * f) + " %");
            long elapsed = now - a.startNanos;
            String leftText = f > 0 && elapsed > 300_000_000L
                    ? "  ·  about " + seconds((long) (elapsed * (1 - f) / f)) + " left" : "";
            status.message.setText(String.format(Locale.ROOT, "Rendering frame %d (%d of %d)  ·  %d × %d  ·  %s elapsed%s",
                    r.frame.number(), a.index + 1, a.todo.size(), rs.width(), rs.height(), seconds(elapsed), leftText));
            return;
        }
        status.progress.setValue((int) Math.round(fraction * status.progress.getMaximum()));
        status.progress.setString(percent(done, total) + " %");
        long elapsed = r.elapsedNanos();
        long left = timeLeft(now, r.pixelsDone(), r.pixelsTotal());
        String leftText = left >= 0 && elapsed > 300_000_000L ? "  ·  about " + seconds(left) + " left" : "";
        status.message.setText(String.format(Locale.ROOT, "Rendering %s%d × %d%s  ·  %s elapsed%s  ·  %d of %d tiles",
                r.frame.count() > 1 ? "frame " + r.frame.number() + " of " + r.frame.count() + "  ·  " : "",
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
                raytracer.math.Rgb bg = r.background;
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
        explain(x, y, true);
    }

    /** As {@link #inspect}; {@code showTab}: brings the inspector's tab to the front. */
    private void explain(int x, int y, boolean showTab) {
        Rendering r = shown;
        if (r == null) {
            return;
        }
        inspected = new Point(x, y);
        view.setInspected(inspected);
        if (showTab) {
            bottomTabs.setSelectedComponent(inspector);
        }
        FrameStore.Key key = shownKey;
        long asked = explanations.incrementAndGet();
        CompletableFuture.supplyAsync(() -> {
            if (asked != explanations.get()) {
                return null; // another pixel or frame was asked for since: not worth building a frame for
            }
            raytracer.render.PreparedScene prepared = preparedFor(r, key);
            Scene scene = prepared.scene();
            PrimaryRays camera = new PrimaryRays(scene.camera(), scene.settings().width(), scene.settings().height());
            ShadingTrace trace = new Tracer(prepared).explain(camera.through(x + 0.5, y + 0.5));
            Framebuffer fb = r.framebuffer();
            Rgb value = fb != null && r.rendered(x, y) ? new Rgb(fb.get(x, y, 0), fb.get(x, y, 1), fb.get(x, y, 2)) : null;
            return new InspectorReport.Pixel(x, y, value, scene.settings(), trace);
        }, inspectorThread).thenAccept(p -> SwingUtilities.invokeLater(() -> {
            if (p != null && shown == r && inspected != null && inspected.x == x && inspected.y == y) {
                inspector.show(p);
            }
        })).exceptionally(e -> {
            Throwable cause = e instanceof java.util.concurrent.CompletionException && e.getCause() != null ? e.getCause() : e;
            String why = cause instanceof raytracer.lang.SceneException se && !se.errors().isEmpty()
                    ? se.errors().get(0).message() : String.valueOf(cause.getMessage());
            SwingUtilities.invokeLater(() -> status.message.setText("The pixel cannot be explained: " + why));
            return null;
        });
    }

    /**
     * The prepared scene of {@code r}, or, once {@code r} has let go of it (a frame kept among
     * many), the same frame built and prepared again from what it was rendered from, {@code key}.
     * On the inspector thread.
     */
    private raytracer.render.PreparedScene preparedFor(Rendering r, FrameStore.Key key) {
        raytracer.render.PreparedScene p = r.prepared();
        if (p != null) {
            return p;
        }
        if (explainedFor == r) {
            return explainedScene;
        }
        if (key == null) {
            throw new IllegalStateException("the scene of this image is no longer known");
        }
        try {
            Scene s = options.compiler().compile(key.source(), key.fileName(), key.baseDir(), r.frame);
            s = s.withSettings(key.settings().applyTo(s.settings()));
            explainedScene = new raytracer.render.PreparedScene(s);
            explainedFor = r;
            return explainedScene;
        } catch (raytracer.lang.SceneException e) {
            throw new java.util.concurrent.CompletionException(e);
        }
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
        playTimer.stop();
        run = null;
        checkTimer.stop();
        checker.shutdownNow();
        controller.shutdown();
        watcher.close();
        inspectorThread.shutdownNow();
        // a closed frame can stay reachable (from Swing's static state) for a while: keep its
        // images and framebuffers from staying with it
        view.release();
        shown = null;
        frames.clear();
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
        double main = prefs.getDouble("split.main", 0.55), side = prefs.getDouble("split.side", EDITOR_SHARE);
        SwingUtilities.invokeLater(() -> {
            mainSplit.setDividerLocation(clamp(main));
            sideSplit.setDividerLocation(clamp(side));
        });
    }

    private static double clamp(double f) {
        return Math.max(0.15, Math.min(0.9, f));
    }

    private void about() {
        JLabel text = new JLabel("<html><h2>" + APP_NAME + "</h2><p>A Whitted raytracer: spheres, planes, meshes, boxes,"
                + "<br>cylinders, cones, discs, tori, CSG and instances; directional, point, spot"
                + "<br>and area lights; shadows, Phong highlights, mirror reflections and glass.</p>"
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
