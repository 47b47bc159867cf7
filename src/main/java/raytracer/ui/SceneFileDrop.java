package raytracer.ui;

import java.awt.datatransfer.DataFlavor;
import java.awt.datatransfer.Transferable;
import java.awt.datatransfer.UnsupportedFlavorException;
import java.io.File;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.function.Consumer;
import javax.swing.JComponent;
import javax.swing.JFrame;
import javax.swing.TransferHandler;

/**
 * Opens a scene file dropped onto the window. On a text component the handler wraps the
 * component's own, so that dragging text inside the editor still works. Used on the event thread.
 */
final class SceneFileDrop extends TransferHandler {

    private final Consumer<Path> open;
    private final TransferHandler fallback;

    SceneFileDrop(Consumer<Path> open, TransferHandler fallback) {
        this.open = open;
        this.fallback = fallback;
    }

    /** Installs the drop on the frame and each of {@code targets}. */
    static void install(JFrame frame, Consumer<Path> open, JComponent... targets) {
        frame.setTransferHandler(new SceneFileDrop(open, null));
        for (JComponent c : targets) {
            c.setTransferHandler(new SceneFileDrop(open, c.getTransferHandler()));
        }
    }

    @Override
    public boolean canImport(TransferSupport support) {
        if (support.isDataFlavorSupported(DataFlavor.javaFileListFlavor)) {
            if (support.isDrop() && (support.getSourceDropActions() & COPY) != 0) {
                support.setDropAction(COPY);
            }
            return true;
        }
        return fallback != null && fallback.canImport(support);
    }

    @Override
    public boolean importData(TransferSupport support) {
        if (support.isDataFlavorSupported(DataFlavor.javaFileListFlavor)) {
            Path p = firstFile(support.getTransferable());
            if (p == null) {
                return false;
            }
            open.accept(p);
            return true;
        }
        return fallback != null && fallback.importData(support);
    }

    /** The first regular file of a file list, or null. */
    static Path firstFile(Transferable t) {
        try {
            List<?> files = (List<?>) t.getTransferData(DataFlavor.javaFileListFlavor);
            for (Object o : files) {
                if (o instanceof File f && f.isFile()) {
                    return f.toPath();
                }
            }
        } catch (UnsupportedFlavorException | IOException | ClassCastException e) {
            // not a list of files after all
        }
        return null;
    }

    // Copy, cut and paste of text go to the component's own handler.

    @Override
    public int getSourceActions(JComponent c) {
        return fallback != null ? fallback.getSourceActions(c) : NONE;
    }

    @Override
    public void exportToClipboard(JComponent comp, java.awt.datatransfer.Clipboard clip, int action) {
        if (fallback != null) {
            fallback.exportToClipboard(comp, clip, action);
        }
    }

    @Override
    public void exportAsDrag(JComponent comp, java.awt.event.InputEvent e, int action) {
        if (fallback != null) {
            fallback.exportAsDrag(comp, e, action);
        }
    }
}
