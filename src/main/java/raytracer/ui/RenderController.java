package raytracer.ui;

import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicInteger;
import javax.swing.SwingUtilities;
import raytracer.input.InputFiles;
import raytracer.lang.SceneError;
import raytracer.lang.SceneException;
import raytracer.lang.SceneFiles;
import raytracer.lang.SceneParser;
import raytracer.render.Framebuffer;
import raytracer.render.PreparedScene;
import raytracer.render.Region;
import raytracer.render.RenderMemory;
import raytracer.render.RenderException;
import raytracer.render.RenderJob;
import raytracer.render.Renderer;
import raytracer.scene.Animation;
import raytracer.scene.Frame;
import raytracer.scene.RenderSettings;
import raytracer.scene.Scene;

/**
 * Turns scene text into a render without ever blocking the event thread: parsing, preparing the
 * scene and waiting for the previous render to stop all happen on one background thread, and
 * the outcome comes back to the event thread through {@link Events}. Each request cancels the
 * render in progress before its own starts; a request overtaken by a newer one is dropped at the
 * next step. Called on the event thread; the lock guards the hand-over to render workers.
 */
final class RenderController {

    /** Builds a frame of the scene written in some text; {@link #standard} in the program. */
    @FunctionalInterface
    interface SceneCompiler {
        /**
         * Frame {@code frame} of the scene written in {@code source} ({@link Frame#STILL} for a
         * still, or when the number of frames is not known yet).
         */
        Scene compile(String source, String fileName, Path baseDir, Frame frame) throws SceneException;

        /** The scene language, reading the files the scene names from {@code baseDir}. */
        static Scene standard(String source, String fileName, Path baseDir, Frame frame) throws SceneException {
            return SceneParser.parse(source, fileName, SceneFiles.folder(baseDir, new InputFiles()), frame);
        }
    }

    /**
     * What to render.
     *
     * @param shown    the image on screen now, shown dimmed under the new render's first tiles
     * @param region   the pixels to render (null: all); the rest keeps {@code base}
     * @param base     the framebuffer of the image on screen, kept outside the region (or null)
     * @param coverage whether to measure coverage (alpha)
     * @param view     how linear values are shown
     * @param frame    the frame to render, numbered among the frames the window believes the
     *                 scene has; when the scene has another number of frames, it is built again
     *                 for the same frame number (or its last frame) of its own count
     * @param keep     how many frames of this size the window is about to keep, this one
     *                 included (a whole animation: all of them), checked against the memory
     *                 before anything is rendered; 1 for one render
     * @param replacesKept whether the frames the window keeps go once this render starts (they
     *                 are another scene's), so that their memory counts as free
     */
    record Request(String source, String fileName, Path baseDir, WindowSettings settings,
                   java.awt.image.BufferedImage shown, Region region, Framebuffer base, boolean coverage,
                   ViewTransform view, Frame frame, int keep, boolean replacesKept) {
        Request {
            if (keep < 1) {
                throw new IllegalArgumentException("keep must be at least 1: " + keep);
            }
        }

        Request(String source, String fileName, Path baseDir, WindowSettings settings, java.awt.image.BufferedImage shown) {
            this(source, fileName, baseDir, settings, shown, null, null, false, ViewTransform.IDENTITY, Frame.STILL, 1,
                    false);
        }
    }

    /** Outcomes, delivered on the event thread with the request's number. */
    interface Events {
        /** The scene has errors; nothing is rendered. */
        void sceneFailed(long request, List<SceneError> errors);

        /** The scene could not be rendered for another reason (settings out of range...). */
        void sceneProblem(long request, String message);

        /** The scene is good and its render is starting. */
        void renderStarted(long request, Rendering rendering);

        /** A render has ended, completely or not. */
        void renderFinished(Rendering rendering);

        /** Bytes that {@link #releaseImages} would free for {@code request} (read from the loader thread). */
        default long releasableBytes(Request request) {
            return 0;
        }

        /**
         * Lets go of the images kept (shown, history, and the frames kept when the request
         * replaces them) so that a new render fits in memory. Event thread.
         */
        default void releaseImages(Request request) {
        }

        /**
         * What the window keeps in memory beyond the image shown and will keep through
         * {@code request}, for a message that says a render does not fit (". The window keeps 12
         * rendered frames (103 MB): ..."), or "" (read from the loader thread).
         */
        default String heldNote(Request request) {
            return "";
        }
    }

    private final SceneCompiler compiler;
    private final Events events;
    private final ExecutorService loader = Executors.newSingleThreadExecutor(r -> {
        Thread t = new Thread(r, "scene-loader");
        t.setDaemon(true);
        return t;
    });
    private final Object lock = new Object();
    private final AtomicInteger pending = new AtomicInteger();
    private long generation;
    private Rendering current;

    RenderController(SceneCompiler compiler, Events events) {
        this.compiler = compiler;
        this.events = events;
    }

    /** Cancels what is in progress and starts on {@code request}; returns its number. */
    long submit(Request request) {
        long id;
        synchronized (lock) {
            id = ++generation;
            cancelCurrent();
        }
        pending.incrementAndGet();
        loader.execute(() -> {
            try {
                load(id, request);
            } finally {
                pending.decrementAndGet();
            }
        });
        return id;
    }

    /** Stops the render in progress (it keeps what it drew) and drops any pending request. */
    void cancel() {
        synchronized (lock) {
            generation++;
            cancelCurrent();
        }
    }

    /** Whether {@code request} is the latest one. */
    boolean isLatest(long request) {
        synchronized (lock) {
            return request == generation;
        }
    }

    /** Whether a render is running. */
    boolean rendering() {
        synchronized (lock) {
            return current != null && !current.finished();
        }
    }

    /** Whether a request is being prepared or a render is running. */
    boolean busy() {
        return pending.get() > 0 || rendering();
    }

    void shutdown() {
        cancel();
        loader.shutdownNow();
    }

    private void cancelCurrent() {
        if (current != null && current.job() != null) {
            current.job().cancel();
        }
    }

    private boolean stale(long id) {
        return !isLatest(id);
    }

    private void load(long id, Request request) {
        try {
            loadOrFail(id, request);
        } catch (OutOfMemoryError e) {
            // whatever was allocated for this request is garbage now: say so, keep the window usable
            String message = RenderMemory.outOfMemory("preparing the render");
            post(() -> events.sceneProblem(id, Character.toUpperCase(message.charAt(0)) + message.substring(1)));
        }
    }

    /** Bytes the window allocates for a render of {@code s}: the framebuffer of its pixels and the display image. */
    static long bytesFor(RenderSettings s, Region region, boolean coverage) {
        long all = (long) s.width() * s.height();
        long part = region != null ? region.pixelCount() : all;
        return RenderMemory.framebuffer(part, coverage) + Rendering.bytesPerDisplayedPixel() * all;
    }

    private void loadOrFail(long id, Request request) {
        if (stale(id)) {
            return;
        }
        Scene scene;
        Frame frame = request.frame();
        try {
            scene = compiler.compile(request.source(), request.fileName(), request.baseDir(), frame);
            Animation animation = scene.settings().animation();
            if (animation.frames() != frame.count()) {
                // the text has another number of frames than the window knew: build the frame of its own count
                frame = animation.isStill() ? Frame.STILL : animation.frame(Math.min(frame.number(), animation.frames()));
                scene = compiler.compile(request.source(), request.fileName(), request.baseDir(), frame);
            }
        } catch (SceneException e) {
            post(() -> events.sceneFailed(id, e.errors()));
            return;
        } catch (RuntimeException e) {
            post(() -> events.sceneProblem(id, "the scene could not be read: " + e));
            return;
        }
        RenderSettings settings;
        try {
            settings = request.settings().applyTo(scene.settings());
        } catch (IllegalArgumentException e) {
            post(() -> events.sceneProblem(id, e.getMessage()));
            return;
        }
        Scene s = scene.withSettings(settings);
        waitForPrevious();
        if (stale(id)) {
            return;
        }
        Region region = request.region();
        Framebuffer base = request.base();
        java.awt.image.BufferedImage shown = request.shown();
        if (region != null && !region.fits(settings.width(), settings.height())) {
            region = null;
        }
        if (base != null && (base.width() != settings.width() || base.height() != settings.height() || region == null)) {
            base = null;
        }
        int keep = request.keep();
        // a whole animation: every frame it keeps, of the size of this one (each is a render of its own)
        long needed = keep > 1 ? keep * bytesFor(settings, null, request.coverage()) : bytesFor(settings, region,
                request.coverage());
        RenderMemory.Estimate estimate = RenderMemory.checkCollecting(needed);
        if (!estimate.fits()) {
            String what = keep > 1
                    ? String.format(java.util.Locale.ROOT, "Keeping %d frames of %d × %d", keep, settings.width(), settings.height())
                    : String.format(java.util.Locale.ROOT, "A %d × %d render", settings.width(), settings.height());
            if (needed + RenderMemory.margin(estimate.max()) > estimate.available() + events.releasableBytes(request)) {
                String message = estimate.message(what) + events.heldNote(request);
                post(() -> events.sceneProblem(id, message));
                return;
            }
            // the images kept would not leave room for the new one: let them go first
            try {
                SwingUtilities.invokeAndWait(() -> events.releaseImages(request));
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return;
            } catch (java.lang.reflect.InvocationTargetException e) {
                // nothing released: the check below says so
            }
            shown = null;
            base = null;
            region = null;
            needed = keep > 1 ? keep * bytesFor(settings, null, request.coverage())
                    : bytesFor(settings, null, request.coverage());
            estimate = RenderMemory.checkCollecting(needed);
            if (!estimate.fits()) {
                String message = estimate.message(what) + events.heldNote(request);
                post(() -> events.sceneProblem(id, message));
                return;
            }
        }
        if (stale(id)) {
            return;
        }
        PreparedScene prepared;
        try {
            prepared = new PreparedScene(s);
        } catch (RuntimeException e) {
            post(() -> events.sceneProblem(id, "the scene could not be prepared: " + e));
            return;
        }
        int threads = request.settings().threads();
        Rendering rendering = new Rendering(s, scene.settings(), prepared, threads, shown, region, base,
                request.view(), frame, events::renderFinished);
        Renderer.Options options = Renderer.Options.WHOLE.withRegion(region).withBase(base)
                .withCoverage(request.coverage());
        synchronized (lock) {
            if (id != generation) {
                return;
            }
            // posted before the workers start, so that it reaches the event thread before the end
            post(() -> events.renderStarted(id, rendering));
            RenderJob job = Renderer.start(prepared, threads, rendering, options);
            rendering.attach(job);
            current = rendering;
        }
    }

    /** Waits (on the loader thread) until the previous render's workers have stopped. */
    private void waitForPrevious() {
        Rendering previous;
        synchronized (lock) {
            previous = current;
        }
        if (previous != null && previous.job() != null) {
            try {
                previous.job().await();
            } catch (RenderException e) {
                // its failure was reported when it ended
            }
        }
    }

    private static void post(Runnable r) {
        SwingUtilities.invokeLater(r);
    }
}
