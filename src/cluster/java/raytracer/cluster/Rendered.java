package raytracer.cluster;

import java.io.Serializable;

/**
 * What a task sends back to the driver. Immutable.
 *
 * @param part    the work done
 * @param width   the image width
 * @param pixels  the rows' 8-bit pixels ({@link Pixels#pack}), or null when the task wrote the frame
 *                to {@link Part#target()} itself
 * @param nanos   the time the task spent building the scene and rendering, in nanoseconds
 * @param buildNanos the part of it spent building and preparing the scene
 * @param rays    the rays traced
 * @param runtime the executor's Java runtime and architecture, on which bit-identity depends
 */
public record Rendered(Part part, int width, byte[] pixels, long nanos, long buildNanos, long rays, String runtime)
        implements Serializable {

    /** This machine's Java runtime and architecture. */
    public static String thisRuntime() {
        return System.getProperty("java.vm.vendor") + " " + System.getProperty("java.vm.name") + " "
                + System.getProperty("java.runtime.version") + " " + System.getProperty("os.arch");
    }
}
