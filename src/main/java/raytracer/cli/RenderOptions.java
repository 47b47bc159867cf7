package raytracer.cli;

import java.nio.file.Path;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import raytracer.scene.SettingsOverrides;

/**
 * The options of a render that every rendering command shares, on one machine or on a cluster:
 * the scene, the output, the frames, and the settings that replace the scene's.
 */
public final class RenderOptions {

    @Parameters(index = "0", paramLabel = "SCENE", description = "The scene file.")
    public Path scene;

    @Option(names = {"-o", "--output"}, required = true, paramLabel = "OUT",
            description = {"The image to write: *.png or *.ppm (binary P6). For an animation, a name with #",
                    "signs, which stand for the zero-padded frame number (out/frame-####.png), or *.gif",
                    "(one looping animated GIF)."})
    public String output;

    @Option(names = "--frames", paramLabel = "A-B|N",
            description = "The frames of the animation to render, from 1 (default: all of them).")
    public String frames;

    @Option(names = "--resume", description = "Skip the frames whose files are already written completely.")
    public boolean resume;

    @Option(names = "--width", paramLabel = "W", description = "Image width in pixels (default: the scene's).")
    public Integer width;

    @Option(names = "--height", paramLabel = "H", description = "Image height in pixels (default: the scene's).")
    public Integer height;

    @Option(names = "--depth", paramLabel = "N", description = "Reflection bound: mirror bounces per path, 0 for none (default: the scene's).")
    public Integer depth;

    @Option(names = "--samples", paramLabel = "N", description = "N x N stratified samples per pixel (default: the scene's).")
    public Integer samples;

    @Option(names = "--adaptive", paramLabel = "T",
            description = {"Adaptive sampling: refine a pixel to --max-samples where its colour differs from a",
                    "neighbour's by more than T (0 to 1 of full scale, e.g. 0.05) or where it sees other",
                    "objects or shadows; 0 turns it off (default: the scene's)."})
    public Double adaptive;

    @Option(names = "--max-samples", paramLabel = "N",
            description = "N x N samples in a pixel that adaptive sampling refines (default: the scene's, else 4).")
    public Integer maxSamples;

    @Option(names = "--cutoff", paramLabel = "auto|off|W",
            description = {"Stop following reflections whose weight (the product of ks C along the path) falls",
                    "below W; 'auto' derives W from the scene so that no channel loses half an 8-bit",
                    "step; 'off' follows every path to the depth bound (default: the scene's, else auto)."})
    public String cutoff;

    @Option(names = "--quiet", description = "Print nothing but errors.")
    public boolean quiet;

    /** The settings given on the command line. */
    public SettingsOverrides overrides() {
        return new SettingsOverrides(width, height, depth, samples, adaptive, maxSamples, cutoff);
    }
}
