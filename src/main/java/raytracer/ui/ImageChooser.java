package raytracer.ui;

import java.awt.Component;
import java.io.File;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import javax.swing.JFileChooser;
import javax.swing.filechooser.FileFilter;
import javax.swing.filechooser.FileNameExtensionFilter;
import raytracer.image.ImageFormat;

/**
 * The Save Image dialog: a file chooser with one filter per {@link ImageFormat}. The format is
 * the one the file name's extension names; a name without a known extension gets the extension
 * of the chosen filter. Switching filters changes the extension of the name typed. Used on the
 * event thread.
 */
final class ImageChooser {

    /** The file to write and its format. */
    record Choice(Path path, ImageFormat format) {
    }

    private ImageChooser() {
    }

    /** Shows the dialog, starting at {@code suggested}; null if cancelled. */
    static Choice ask(Component parent, Path suggested) {
        JFileChooser chooser = new JFileChooser();
        chooser.setName("saveImageChooser");
        chooser.setDialogTitle("Save Image As");
        chooser.setAcceptAllFileFilterUsed(false);
        Map<FileFilter, ImageFormat> filters = new LinkedHashMap<>();
        for (ImageFormat f : ImageFormat.values()) {
            FileNameExtensionFilter filter = new FileNameExtensionFilter(
                    f.description() + " (*." + f.extension() + ")", f.extension());
            filters.put(filter, f);
            chooser.addChoosableFileFilter(filter);
        }
        ImageFormat initial = ImageFormat.of(suggested).orElse(ImageFormat.PNG);
        filters.forEach((filter, f) -> {
            if (f == initial) {
                chooser.setFileFilter(filter);
            }
        });
        Path dir = suggested.toAbsolutePath().getParent();
        if (dir != null) {
            chooser.setCurrentDirectory(dir.toFile());
        }
        chooser.setSelectedFile(suggested.toAbsolutePath().toFile());
        chooser.addPropertyChangeListener(JFileChooser.FILE_FILTER_CHANGED_PROPERTY, e -> {
            ImageFormat f = filters.get(chooser.getFileFilter());
            String typed = typedName(chooser);
            if (f != null && typed != null && !typed.isBlank()) {
                chooser.setSelectedFile(new File(chooser.getCurrentDirectory(), withExtension(typed, f)));
            }
        });
        if (chooser.showSaveDialog(parent) != JFileChooser.APPROVE_OPTION || chooser.getSelectedFile() == null) {
            return null;
        }
        return choose(chooser.getSelectedFile().toPath(), filters.get(chooser.getFileFilter()));
    }

    /**
     * The file and format for a name typed with a filter chosen: the extension's format if it
     * names one, otherwise the filter's, with its extension added.
     */
    static Choice choose(Path typed, ImageFormat filter) {
        Optional<ImageFormat> byName = ImageFormat.of(typed);
        if (byName.isPresent()) {
            return new Choice(typed, byName.get());
        }
        ImageFormat f = filter != null ? filter : ImageFormat.PNG;
        return new Choice(typed.resolveSibling(typed.getFileName() + "." + f.extension()), f);
    }

    /** {@code name} with its image extension replaced by (or, if none, completed with) {@code f}'s. */
    static String withExtension(String name, ImageFormat f) {
        if (ImageFormat.of(Path.of(name)).isPresent()) {
            int dot = name.lastIndexOf('.');
            return name.substring(0, dot + 1) + f.extension();
        }
        return name.toLowerCase(Locale.ROOT).endsWith("." + f.extension()) ? name : name + "." + f.extension();
    }

    private static String typedName(JFileChooser chooser) {
        File f = chooser.getSelectedFile();
        return f == null ? null : f.getName();
    }
}
