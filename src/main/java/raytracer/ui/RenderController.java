package raytracer.ui;

import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicInteger;
import javax.swing.SwingUtilities;
import raytracer.lang.SceneError;
import raytracer.lang.SceneException;
import raytracer.render.PreparedScene;
import raytracer.render.RenderException;
import raytracer.render.RenderJob;
import raytracer.render.Renderer;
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

    /** Parses scene text; {@code SceneParser::parse} in the program. */
    interface SceneCompiler {
        Scene compile(String source, String fileName, Path baseDir) throws SceneException;
    }

    /**
     * What to render.
     *
     * @param shown the image on screen now, shown dimmed under the new render's first tiles
     */
    record Request(String source, String fileName, Path baseDir, WindowSettings settings,
                   java.awt.image.BufferedImage shown) {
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
        if (stale(id)) {
            return;
        }
        Scene scene;
        try {
            scene = compiler.compile(request.source(), request.fileName(), request.baseDir());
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
        PreparedScene prepared;
        try {
            prepared = new PreparedScene(s);
        } catch (RuntimeException e) {
            post(() -> events.sceneProblem(id, "the scene could not be prepared: " + e));
            return;
        }
        int threads = request.settings().threads();
        Rendering rendering = new Rendering(s, scene.settings(), prepared, threads, request.shown(),
                events::renderFinished);
        synchronized (lock) {
            if (id != generation) {
                return;
            }
            // posted before the workers start, so that it reaches the event thread before the end
            post(() -> events.renderStarted(id, rendering));
            RenderJob job = Renderer.start(prepared, threads, rendering);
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
