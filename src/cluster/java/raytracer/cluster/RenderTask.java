package raytracer.cluster;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.Serializable;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.Map;
import org.apache.spark.TaskContext;
import org.apache.spark.broadcast.Broadcast;
import raytracer.lang.SceneError;
import raytracer.lang.SceneException;
import raytracer.render.Framebuffer;
import raytracer.render.PreparedScene;
import raytracer.render.Region;
import raytracer.render.RenderJob;
import raytracer.render.Renderer;
import raytracer.render.TileListener;
import raytracer.scene.Scene;
import scala.collection.Iterator;
import scala.runtime.AbstractFunction1;

/**
 * What an executor does with the parts of one Spark partition: builds the frame's scene from the
 * shipped text and files, renders the part's rows on {@code spark.task.cpus} threads with the
 * same renderer as the desktop program, and sends the pixels back, or writes the frame to the
 * shared file system. Runs on the executors.
 */
final class RenderTask extends AbstractFunction1<Iterator<Part>, ArrayList<Rendered>> implements Serializable {

    private static final long serialVersionUID = 1L;

    private final Broadcast<Job> job;

    RenderTask(Broadcast<Job> job) {
        this.job = job;
    }

    @Override
    public ArrayList<Rendered> apply(Iterator<Part> parts) {
        TaskContext context = TaskContext.get();
        int threads = context == null ? 1 : Math.max(1, context.cpus());
        ArrayList<Rendered> out = new ArrayList<>();
        while (parts.hasNext()) {
            out.add(render(job.value(), job.id(), parts.next(), threads));
        }
        return out;
    }

    static Rendered render(Job job, long jobId, Part part, int threads) {
        long t0 = System.nanoTime();
        PreparedScene prepared = ScenesOfThisExecutor.get(jobId + ":" + part.frame(), () -> prepare(job, part.frame()));
        long t1 = System.nanoTime();
        int width = prepared.scene().settings().width();
        Region rows = new Region(0, part.firstRow(), width, part.endRow());
        RenderJob.Result result = Renderer.start(prepared, threads, TileListener.NONE,
                Renderer.Options.WHOLE.withRegion(rows)).await();
        if (!result.stats().completed()) {
            throw new IllegalStateException("the render of frame " + part.frame() + " did not complete: "
                    + result.stats().outcome());
        }
        Framebuffer fb = result.framebuffer();
        // The part's 8-bit pixels, row by row.
        int[] rgb = new int[width * (part.endRow() - part.firstRow())];
        for (int y = part.firstRow(); y < part.endRow(); y++) {
            for (int x = 0; x < width; x++) {
                rgb[(y - part.firstRow()) * width + x] = fb.rgb8(x, y);
            }
        }
        byte[] pixels = null;
        if (part.target() != null) {
            try {
                BufferedImage image = new BufferedImage(width, part.endRow() - part.firstRow(), BufferedImage.TYPE_INT_RGB);
                image.setRGB(0, 0, width, image.getHeight(), rgb, 0, width);
                HadoopFiles.write(part.target(), HadoopFiles.encode(image, job.format()),
                        HadoopFiles.deserialize(job.hadoopConf()));
            } catch (IOException e) {
                throw new UncheckedIOException("cannot write " + part.target() + ": " + e.getMessage(), e);
            }
        } else {
            pixels = Pixels.pack(rgb);
        }
        return new Rendered(part, width, pixels, System.nanoTime() - t0, t1 - t0, result.stats().rays(),
                Rendered.thisRuntime());
    }

    private static PreparedScene prepare(Job job, int frame) {
        Scene scene;
        try {
            scene = job.scenes().scene(job.frame(frame));
        } catch (SceneException e) {
            // The driver built every frame before the job started: this is no scene error of the user's.
            StringBuilder why = new StringBuilder("frame " + frame + " cannot be built on this executor:");
            for (SceneError error : e.errors()) {
                why.append('\n').append(error.format());
            }
            throw new IllegalStateException(why.toString());
        }
        return new PreparedScene(job.overrides().apply(scene));
    }

    /**
     * The scenes last prepared in this executor's JVM, so that the bands of a still that land on
     * one executor build its scene and acceleration structure once. Holds two at most.
     */
    static final class ScenesOfThisExecutor {
        private static final int KEPT = 2;
        private static final Map<String, PreparedScene> SCENES = new LinkedHashMap<>(4, 0.75f, true) {
            @Override
            protected boolean removeEldestEntry(Map.Entry<String, PreparedScene> eldest) {
                return size() > KEPT;
            }
        };

        private ScenesOfThisExecutor() {
        }

        static synchronized PreparedScene get(String key, java.util.function.Supplier<PreparedScene> build) {
            PreparedScene s = SCENES.get(key);
            if (s == null) {
                s = build.get();
                SCENES.put(key, s);
            }
            return s;
        }
    }
}
