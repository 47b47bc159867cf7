package raytracer.ui;

import java.io.IOException;
import java.nio.file.ClosedWatchServiceException;
import java.nio.file.FileSystems;
import java.nio.file.Path;
import java.nio.file.StandardWatchEventKinds;
import java.nio.file.WatchEvent;
import java.nio.file.WatchKey;
import java.nio.file.WatchService;
import javax.swing.SwingUtilities;
import javax.swing.Timer;

/**
 * Watches one scene file for changes made by other programs and reports them on the event
 * thread, once per burst of changes (editors often write a file in several steps). A daemon
 * thread waits on the folder's {@link WatchService}; {@link #watch} and {@link #close} are
 * called on the event thread.
 */
final class FileWatcher implements AutoCloseable {

    private static final int SETTLE_MILLIS = 150;

    private final Runnable onChange;
    private final Timer settle;
    private WatchService service;
    private Thread thread;
    private volatile Path file;

    /** @param onChange run on the event thread when the watched file has changed */
    FileWatcher(Runnable onChange) {
        this.onChange = onChange;
        this.settle = new Timer(SETTLE_MILLIS, e -> {
            if (file != null) {
                onChange.run();
            }
        });
        settle.setRepeats(false);
    }

    /** Watches {@code f} instead of the previous file (null: nothing). */
    void watch(Path f) {
        stop();
        if (f == null) {
            return;
        }
        Path absolute = f.toAbsolutePath().normalize();
        Path dir = absolute.getParent();
        if (dir == null) {
            return;
        }
        try {
            WatchService ws = FileSystems.getDefault().newWatchService();
            dir.register(ws, StandardWatchEventKinds.ENTRY_MODIFY, StandardWatchEventKinds.ENTRY_CREATE);
            service = ws;
            file = absolute;
            Path name = absolute.getFileName();
            thread = new Thread(() -> loop(ws, name), "scene-file-watcher");
            thread.setDaemon(true);
            thread.start();
        } catch (IOException | UnsupportedOperationException e) {
            service = null; // no watching on this file system: reloading stays manual (F5)
        }
    }

    private void loop(WatchService ws, Path name) {
        try {
            while (true) {
                WatchKey key = ws.take();
                boolean ours = false;
                for (WatchEvent<?> e : key.pollEvents()) {
                    if (e.kind() == StandardWatchEventKinds.OVERFLOW || name.equals(e.context())) {
                        ours = true;
                    }
                }
                if (ours) {
                    SwingUtilities.invokeLater(settle::restart);
                }
                if (!key.reset()) {
                    return;
                }
            }
        } catch (InterruptedException | ClosedWatchServiceException e) {
            // stopped
        }
    }

    private void stop() {
        file = null;
        settle.stop();
        if (service != null) {
            try {
                service.close();
            } catch (IOException e) {
                // nothing more to release
            }
            service = null;
        }
        thread = null;
    }

    @Override
    public void close() {
        stop();
    }
}
