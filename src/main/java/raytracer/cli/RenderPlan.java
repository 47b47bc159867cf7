package raytracer.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import raytracer.image.AnimatedGif;
import raytracer.image.FrameFiles;
import raytracer.image.ImageFormat;
import raytracer.lang.FrameScenes;
import raytracer.input.Printable;
import raytracer.lang.ErrorReport;
import raytracer.lang.SceneException;
import raytracer.scene.Animation;
import raytracer.scene.Frame;
import raytracer.scene.Scene;
import raytracer.scene.SettingsOverrides;

/**
 * What a render command is asked to do, checked before anything is rendered: which frames of which
 * scene, with which settings, to which files. Shared by the render on this machine and the render
 * on a cluster, so that both accept the same commands and refuse them with the same messages.
 * Immutable.
 */
public final class RenderPlan {

    /** How the output is written. */
    public enum Kind {
        /** One image file: a still. */
        IMAGE,
        /** One file per frame, named by the pattern's {@code #} signs. */
        FRAMES,
        /** One animated GIF of all the frames. */
        GIF
    }

    /** A command that cannot be carried out: the lines to print and the exit code. */
    public static final class PlanException extends Exception {
        private static final long serialVersionUID = 1L;
        private final transient List<String> lines;
        private final int exitCode;

        PlanException(int exitCode, List<String> lines) {
            super(String.join("\n", lines));
            this.exitCode = exitCode;
            this.lines = List.copyOf(lines);
        }

        PlanException(String line) {
            this(Main.SCENE_ERROR, List.of("error: " + line));
        }

        public List<String> lines() {
            return lines;
        }

        public int exitCode() {
            return exitCode;
        }
    }

    private final FrameScenes scenes;
    private final String sceneName;
    private final Animation animation;
    private final Kind kind;
    private final String output;
    private final ImageFormat format;
    private final List<Integer> frames;
    private final SettingsOverrides overrides;
    /** The scene built for {@link Frame#STILL} when the plan was made: a still is built once. */
    private final Scene still;

    private RenderPlan(FrameScenes scenes, String sceneName, Animation animation, Kind kind, String output,
                       ImageFormat format, List<Integer> frames, SettingsOverrides overrides, Scene still) {
        this.still = still;
        this.scenes = scenes;
        this.sceneName = sceneName;
        this.animation = animation;
        this.kind = kind;
        this.output = output;
        this.format = format;
        this.frames = frames;
        this.overrides = overrides;
    }

    /**
     * The plan of rendering {@code scenes} (reported as {@code sceneName}) as {@code options} ask.
     *
     * @throws PlanException if the scene has errors or the options do not fit it
     */
    public static RenderPlan make(FrameScenes scenes, String sceneName, RenderOptions options) throws PlanException {
        String out = options.output;
        boolean gif = AnimatedGif.isGif(Path.of(fileName(out)));
        boolean pattern = FrameFiles.isPattern(fileName(out));
        ImageFormat format = null;
        if (!gif) {
            Optional<ImageFormat> f = ImageFormat.of(Path.of(fileName(out)));
            if (f.isEmpty()) {
                throw new PlanException("cannot tell the image format of '" + out + "': use one of the extensions "
                        + ImageFormat.supported() + ", or gif for an animation");
            }
            format = f.get();
            if (format == ImageFormat.PFM) {
                throw new PlanException("numbered frames and cluster renders are written as 8-bit images: "
                        + "PFM is for a single image of raytracer render");
            }
        }
        Scene still;
        try {
            still = scenes.scene(Frame.STILL);
        } catch (SceneException e) {
            throw sceneErrors(e, sceneName, null);
        }
        Animation animation = still.settings().animation();
        FrameRange range;
        if (options.frames != null) {
            try {
                range = FrameRange.parse(options.frames);
            } catch (IllegalArgumentException e) {
                throw new PlanException(e.getMessage());
            }
            if (animation.isStill() && !(range.first() == 1 && range.last() == 1)) {
                throw new PlanException(sceneName + " is a still, not an animation (it has no animation statement):"
                        + " --frames " + options.frames + " asks for frames it does not have");
            }
            if (range.last() > animation.frames()) {
                throw new PlanException("--frames " + options.frames + ": " + sceneName + " has frames 1 to "
                        + animation.frames());
            }
        } else {
            range = new FrameRange(1, animation.frames());
        }
        Kind kind = gif ? Kind.GIF : pattern ? Kind.FRAMES : Kind.IMAGE;
        if (kind == Kind.IMAGE && !animation.isStill()) {
            throw new PlanException("'" + out + "' names one image, and " + sceneName + " is an animation of "
                    + animation.frames() + " frames: put # signs in the name for the frame number (for example "
                    + "out/frame-####.png), or write a .gif");
        }
        if (kind == Kind.GIF && options.resume) {
            throw new PlanException("--resume skips frames already written to numbered files (a name with # signs);"
                    + " a GIF is written whole");
        }
        List<Integer> frames = new ArrayList<>();
        for (int k = range.first(); k <= range.last(); k++) {
            frames.add(k);
        }
        return new RenderPlan(scenes, sceneName, animation, kind, out, format, List.copyOf(frames), options.overrides(), still);
    }

    /** The last name of {@code output}, a path or a URI. */
    private static String fileName(String output) {
        int slash = output.lastIndexOf('/');
        return slash < 0 ? output : output.substring(slash + 1);
    }

    /** The report of a scene's errors, as the user reads it: one line per error, then the count. */
    public static PlanException sceneErrors(SceneException e, String sceneName, Integer frame) {
        List<String> lines = new ArrayList<>(ErrorReport.toString(e.errors(), e.count()).lines().toList());
        long n = e.count();
        lines.add(n + (n == 1 ? " error" : " errors") + " in " + Printable.escape(sceneName)
                + (frame == null ? "" : " (frame " + frame + ")"));
        return new PlanException(Main.SCENE_ERROR, lines);
    }

    public Kind kind() {
        return kind;
    }

    public Animation animation() {
        return animation;
    }

    /** The frames to render, in order (from 1; {@code [1]} for a still). */
    public List<Integer> frames() {
        return frames;
    }

    /** The output as given. */
    public String output() {
        return output;
    }

    /** The format of the image files (null for a GIF). */
    public ImageFormat format() {
        return format;
    }

    /** Where frame {@code k} is written: the output, its # signs replaced for numbered frames. */
    public String output(int k) {
        return kind == Kind.FRAMES ? FrameFiles.name(output, k) : output;
    }

    public SettingsOverrides overrides() {
        return overrides;
    }

    public FrameScenes scenes() {
        return scenes;
    }

    public String sceneName() {
        return sceneName;
    }

    /** Frame {@code k} as the scene is built for it. */
    public Frame frame(int k) {
        return animation.isStill() ? Frame.STILL : animation.frame(k);
    }

    /**
     * The scene of frame {@code k} with the command line's settings.
     *
     * @throws PlanException if the frame has errors or the settings are not valid for it
     */
    public Scene scene(int k) throws PlanException {
        Scene s;
        try {
            s = animation.isStill() ? still : scenes.scene(frame(k));
        } catch (SceneException e) {
            throw sceneErrors(e, sceneName, animation.isStill() ? null : k);
        }
        try {
            return overrides.apply(s);
        } catch (IllegalArgumentException e) {
            throw new PlanException(e.getMessage());
        }
    }

    /**
     * Builds every frame of {@code toRender}, so that a scene error is reported before anything is
     * rendered (an error may show in one frame only).
     *
     * @throws PlanException for the first frame that has errors
     */
    public void check(List<Integer> toRender) throws PlanException {
        for (int k : toRender) {
            scene(k);
        }
    }
}
