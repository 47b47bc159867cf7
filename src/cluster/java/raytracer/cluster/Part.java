package raytracer.cluster;

import java.io.Serializable;

/**
 * One task's work: the rows {@code firstRow} to {@code endRow - 1} of frame {@code frame} (a whole
 * frame of an animation, or a band of tile rows of a still). Immutable.
 *
 * @param target where the task writes the frame itself (a URI of a file system the executors
 *               share), or null to send its pixels back to the driver
 */
public record Part(int frame, int firstRow, int endRow, String target) implements Serializable {
}
