package raytracer.cluster;

import java.io.Serializable;
import raytracer.image.ImageFormat;
import raytracer.lang.FrameScenes;
import raytracer.scene.Frame;
import raytracer.scene.SettingsOverrides;

/**
 * Everything the executors need besides their {@link Part}: sent once to each executor as a
 * Spark broadcast. Immutable.
 *
 * @param scenes     the scene, which must be serializable ({@link ShippedScene})
 * @param frameCount the frames of the animation, 1 for a still
 * @param overrides  the command line's settings
 * @param format     the format of the files executors write themselves (for parts with a target)
 * @param hadoopConf the driver's Hadoop configuration ({@link HadoopFiles#serialize}), by which
 *                   executors reach the shared file system
 */
record Job(FrameScenes scenes, int frameCount, SettingsOverrides overrides, ImageFormat format, byte[] hadoopConf)
        implements Serializable {

    Job {
        if (!(scenes instanceof Serializable)) {
            throw new IllegalArgumentException("the scenes of a cluster render must be serializable: " + scenes);
        }
    }

    Frame frame(int k) {
        return frameCount == 1 ? Frame.STILL : new Frame(k, frameCount);
    }
}
