package raytracer.ui;

import java.awt.Component;
import java.awt.image.BufferedImage;
import java.io.File;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.AbstractList;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.function.IntConsumer;
import javax.swing.JFileChooser;
import javax.swing.filechooser.FileFilter;
import javax.swing.filechooser.FileNameExtensionFilter;
import raytracer.image.AnimatedGif;
import raytracer.image.FrameFiles;
import raytracer.image.ImageFiles;
import raytracer.image.ImageFormat;

/**
 * Export Animation: the frames rendered written as numbered image files
 * ({@code frame-0001.png}, ...) or as one animated GIF, as the command line writes them
 * ({@code render SCENE -o frame-####.png} or {@code -o anim.gif}): 8-bit, the model's values,
 * each file written atomically ({@link raytracer.image.AtomicOutput}). The dialog offers one filter
 * per format of numbered files and one for GIF. Stateless; {@link #ask} on the event thread,
 * {@link #write} on any.
 */
final class AnimationExport {

    /** Where the frames go: a pattern of numbered files in {@code format}, or a GIF ({@code format} null). */
    record Target(Path path, ImageFormat format) {
        boolean gif() {
            return format == null;
        }

        /** The file of frame {@code n}: the pattern's {@code #} signs replaced, or the GIF. */
        Path file(int n) {
            return gif() ? path : FrameFiles.path(path, n);
        }
    }

    /** The formats of numbered frames: all but PFM, which holds a single image's linear floats. */
    static final List<ImageFormat> FRAME_FORMATS = List.of(ImageFormat.PNG, ImageFormat.TIFF, ImageFormat.JPEG,
            ImageFormat.BMP, ImageFormat.TGA, ImageFormat.PPM);

    private AnimationExport() {
    }

    /**
     * The target for a name typed with a filter chosen ({@code filter} null: GIF). A name that
     * ends in {@code .gif} is a GIF; a name of an image format is numbered files of that format,
     * any other the filter's, with its extension added; numbered files without {@code #} signs get
     * {@code -####} before the extension (as many {@code #} as the last frame's digits, at least 4).
     *
     * @throws IllegalArgumentException for PFM, which numbered frames are not written as
     */
    static Target choose(Path typed, ImageFormat filter, boolean gifFilter, int frames) {
        String name = typed.getFileName() == null ? "frames" : typed.getFileName().toString();
        if (AnimatedGif.isGif(typed)) {
            return new Target(typed, null);
        }
        Optional<ImageFormat> byName = ImageFormat.of(typed);
        if (byName.isPresent() && byName.get() == ImageFormat.PFM) {
            throw new IllegalArgumentException("numbered frames are written as 8-bit images: PFM is for Export Image");
        }
        if (byName.isEmpty() && gifFilter) {
            return new Target(typed.resolveSibling(name + ".gif"), null);
        }
        ImageFormat f = byName.orElse(filter != null ? filter : ImageFormat.PNG);
        if (byName.isEmpty()) {
            name = name + "." + f.extension();
        }
        if (!FrameFiles.isPattern(name)) {
            int dot = name.lastIndexOf('.');
            String hashes = "#".repeat(Math.max(4, Integer.toString(frames).length()));
            name = name.substring(0, dot) + "-" + hashes + name.substring(dot);
        }
        return new Target(typed.resolveSibling(name), f);
    }

    /** The files of {@code numbers} that exist already. */
    static List<Path> existing(Target t, List<Integer> numbers) {
        List<Path> out = new ArrayList<>();
        if (t.gif()) {
            if (Files.exists(t.path())) {
                out.add(t.path());
            }
            return out;
        }
        for (int n : numbers) {
            Path p = t.file(n);
            if (Files.exists(p)) {
                out.add(p);
            }
        }
        return out;
    }

    /**
     * Writes {@code frames} (finished renders, in order) to {@code t}: each frame's file, or one
     * GIF that shows them {@code fps} times a second. {@code progress} hears how many are written
     * (for a GIF, encoded).
     *
     * @throws IOException if a file cannot be written (the files written before it stay, each whole)
     */
    static void write(List<Rendering> frames, Target t, double fps, IntConsumer progress) throws IOException {
        if (t.gif()) {
            // converted one at a time, as the writer asks for them: never all at once in memory
            List<BufferedImage> images = new AbstractList<>() {
                @Override
                public BufferedImage get(int i) {
                    progress.accept(i);
                    return ImageFiles.toImage(frames.get(i).framebuffer());
                }

                @Override
                public int size() {
                    return frames.size();
                }
            };
            AnimatedGif.write(images, fps, t.path());
            progress.accept(frames.size());
            return;
        }
        int done = 0;
        for (Rendering r : frames) {
            Path p = t.file(r.frame.number());
            Path dir = p.toAbsolutePath().getParent();
            if (dir != null) {
                Files.createDirectories(dir);
            }
            ImageFiles.write(ImageFiles.toImage(r.framebuffer()), p, t.format());
            progress.accept(++done);
        }
    }

    /**
     * Shows the dialog, starting at {@code suggested} (a name of numbered files or a GIF); null
     * if cancelled.
     *
     * @throws IllegalArgumentException if the name typed cannot be written (PFM)
     */
    static Target ask(Component parent, Path suggested, int frames) {
        JFileChooser chooser = new JFileChooser();
        chooser.setName("exportAnimationChooser");
        chooser.setDialogTitle("Export Animation");
        chooser.setAcceptAllFileFilterUsed(false);
        Map<FileFilter, ImageFormat> filters = new LinkedHashMap<>();
        for (ImageFormat f : FRAME_FORMATS) {
            FileNameExtensionFilter filter = new FileNameExtensionFilter(
                    "Numbered " + f.name() + " files (name-####." + f.extension() + ")", f.extension());
            filters.put(filter, f);
            chooser.addChoosableFileFilter(filter);
        }
        FileNameExtensionFilter gif = new FileNameExtensionFilter("Animated GIF (*.gif)", "gif");
        chooser.addChoosableFileFilter(gif);
        if (AnimatedGif.isGif(suggested)) {
            chooser.setFileFilter(gif);
        } else {
            ImageFormat initial = ImageFormat.of(suggested).orElse(ImageFormat.PNG);
            filters.forEach((filter, f) -> {
                if (f == initial) {
                    chooser.setFileFilter(filter);
                }
            });
        }
        Path dir = suggested.toAbsolutePath().getParent();
        if (dir != null) {
            chooser.setCurrentDirectory(dir.toFile());
        }
        chooser.setSelectedFile(suggested.toAbsolutePath().toFile());
        chooser.addPropertyChangeListener(JFileChooser.FILE_FILTER_CHANGED_PROPERTY, e -> {
            String typed = typedName(chooser);
            if (typed == null || typed.isBlank()) {
                return;
            }
            String ext = chooser.getFileFilter() == gif ? "gif" : filters.get(chooser.getFileFilter()) != null
                    ? filters.get(chooser.getFileFilter()).extension() : null;
            if (ext == null) {
                return;
            }
            String name = withExtension(typed, ext);
            chooser.setSelectedFile(new File(chooser.getCurrentDirectory(), name));
            if (chooser.getUI() instanceof javax.swing.plaf.basic.BasicFileChooserUI ui) {
                ui.setFileName(name);
            }
        });
        if (chooser.showSaveDialog(parent) != JFileChooser.APPROVE_OPTION || chooser.getSelectedFile() == null) {
            return null;
        }
        return choose(chooser.getSelectedFile().toPath(), filters.get(chooser.getFileFilter()),
                chooser.getFileFilter() == gif, frames);
    }

    /** {@code name} with its image or GIF extension replaced by (or, if none, completed with) {@code ext}. */
    static String withExtension(String name, String ext) {
        int dot = name.lastIndexOf('.');
        if (dot > 0) {
            String old = name.substring(dot + 1).toLowerCase(Locale.ROOT);
            if (old.equals("gif") || ImageFormat.of(Path.of("x." + old)).isPresent()) {
                return name.substring(0, dot + 1) + ext;
            }
        }
        return name + "." + ext;
    }

    private static String typedName(JFileChooser chooser) {
        if (chooser.getUI() instanceof javax.swing.plaf.basic.BasicFileChooserUI ui) {
            String t = ui.getFileName();
            if (t != null && !t.isBlank()) {
                return Path.of(t).getFileName() == null ? t : Path.of(t).getFileName().toString();
            }
        }
        File f = chooser.getSelectedFile();
        return f == null ? null : f.getName();
    }
}
