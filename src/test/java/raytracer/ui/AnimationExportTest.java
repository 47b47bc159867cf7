package raytracer.ui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import raytracer.image.ImageFormat;
import raytracer.lang.SceneParser;
import raytracer.render.PreparedScene;
import raytracer.render.Renderer;
import raytracer.scene.Animation;
import raytracer.scene.Frame;
import raytracer.scene.Scene;

/** Export Animation's names and files, and the frames kept (no display needed). */
class AnimationExportTest {

    @TempDir
    Path dir;

    @Test
    void namesWithoutHashSignsGetAFrameNumberBeforeTheExtension() {
        assertThat(AnimationExport.choose(Path.of("out/walk.png"), ImageFormat.PNG, false, 24).path())
                .isEqualTo(Path.of("out/walk-####.png"));
        assertThat(AnimationExport.choose(Path.of("walk"), ImageFormat.TIFF, false, 24).path())
                .isEqualTo(Path.of("walk-####.tif"));
        // the extension typed wins over the filter; the # signs typed are kept
        assertThat(AnimationExport.choose(Path.of("f-##.jpg"), ImageFormat.PNG, false, 24))
                .isEqualTo(new AnimationExport.Target(Path.of("f-##.jpg"), ImageFormat.JPEG));
        // as many # as the last frame's digits, at least 4
        assertThat(AnimationExport.choose(Path.of("a.png"), ImageFormat.PNG, false, 123456).path())
                .isEqualTo(Path.of("a-######.png"));
        AnimationExport.Target gif = AnimationExport.choose(Path.of("clip"), null, true, 24);
        assertThat(gif.gif()).isTrue();
        assertThat(gif.path()).isEqualTo(Path.of("clip.gif"));
        assertThat(AnimationExport.choose(Path.of("clip.GIF"), ImageFormat.PNG, false, 24).gif()).isTrue();
        assertThatThrownBy(() -> AnimationExport.choose(Path.of("x.pfm"), ImageFormat.PNG, false, 24))
                .hasMessageContaining("8-bit");
        assertThat(new AnimationExport.Target(Path.of("d/f-####.png"), ImageFormat.PNG).file(7))
                .isEqualTo(Path.of("d/f-0007.png"));
        assertThat(AnimationExport.withExtension("walk-####.png", "gif")).isEqualTo("walk-####.gif");
        assertThat(AnimationExport.withExtension("walk", "tif")).isEqualTo("walk.tif");
    }

    /** Frame {@code k} of 3: a grey background whose level is 40 k of 255, rendered as the window does. */
    static Rendering frame(int k) throws Exception {
        Scene s = SceneParser.parse("image { width 5  height 4 }\nanimation { frames 3  fps 4 }\nbackground rgb("
                + 40 * k / 255.0 + ", 0, 0)\n", "f.scene", Path.of("."));
        CountDownLatch done = new CountDownLatch(1);
        PreparedScene p = new PreparedScene(s);
        Rendering r = new Rendering(s, s.settings(), p, 1, null, null, null, ViewTransform.IDENTITY, new Frame(k, 3),
                x -> done.countDown());
        r.attach(Renderer.start(p, 1, r));
        r.job().await();
        assertThat(done.await(10, TimeUnit.SECONDS)).isTrue();
        return r;
    }

    @Test
    void framesAreWrittenAsNumberedFilesAndAsAGif() throws Exception {
        List<Rendering> frames = new ArrayList<>();
        for (int k = 1; k <= 3; k++) {
            frames.add(frame(k));
        }
        List<Integer> heard = new ArrayList<>();
        AnimationExport.Target numbered = new AnimationExport.Target(dir.resolve("out/f-###.png"), ImageFormat.PNG);
        AnimationExport.write(frames, numbered, 4, heard::add);
        assertThat(heard).containsExactly(1, 2, 3);
        for (int k = 1; k <= 3; k++) {
            BufferedImage read = ImageIO.read(dir.resolve("out/f-00" + k + ".png").toFile());
            assertThat(read.getRGB(2, 1) & 0xFFFFFF).isEqualTo(40 * k << 16);
        }
        assertThat(AnimationExport.existing(numbered, List.of(1, 2, 3, 4))).hasSize(3);

        AnimationExport.Target gif = new AnimationExport.Target(dir.resolve("a.gif"), null);
        AnimationExport.write(frames, gif, 4, n -> { });
        try (ImageInputStream in = ImageIO.createImageInputStream(dir.resolve("a.gif").toFile())) {
            ImageReader reader = ImageIO.getImageReaders(in).next();
            reader.setInput(in);
            assertThat(reader.getNumImages(true)).isEqualTo(3);
            // three colours: the palette of each frame holds its one colour exactly
            for (int k = 1; k <= 3; k++) {
                assertThat(reader.read(k - 1).getRGB(4, 3) & 0xFFFFFF).isEqualTo(40 * k << 16);
            }
            reader.dispose();
        }
    }

    @Test
    void theStoreKeepsTheFramesOfOneKey() throws Exception {
        FrameStore store = new FrameStore();
        FrameStore.Key key = new FrameStore.Key("text", "f.scene", Path.of("."), WindowSettings.DEFAULT.withThreads(3), false);
        // the threads do not change a pixel: the same key
        assertThat(key).isEqualTo(new FrameStore.Key("text", "f.scene", Path.of("."), WindowSettings.DEFAULT, false));
        assertThat(store.matches(key)).isFalse();
        store.reset(key, new Animation(3, 4));
        Rendering one = frame(1), three = frame(3);
        store.put(three);
        store.put(one);
        assertThat(store.inOrder()).containsExactly(one, three);
        assertThat(store.missing(3)).containsExactly(2);
        assertThat(store.next(1)).isEqualTo(3);
        assertThat(store.next(3)).isEqualTo(1);
        assertThat(store.numbers().stream().boxed().toList()).containsExactly(1, 3);
        // 5 x 4 pixels: 24 bytes each in the framebuffer, 4 in the image
        assertThat(store.bytes()).isEqualTo(2 * 20 * (24 + 4));
        one.letGoOfScene();
        assertThat(one.prepared()).isNull();
        assertThat(one.scene()).isNull();
        assertThat(one.framebuffer().get(0, 0, 0)).isEqualTo(40 / 255.0);
        assertThat(store.matches(new FrameStore.Key("text ", "f.scene", Path.of("."), WindowSettings.DEFAULT, false)))
                .isFalse();
        store.clear();
        assertThat(store.isEmpty()).isTrue();
        assertThat(store.key()).isNull();
    }
}
