package raytracer.scene;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;
import raytracer.image.AnimatedGif;
import raytracer.image.FrameFiles;

/** The frame as an input of scene building, the names of frame files, the GIF's frame delay. */
class FrameTest {

    @Test
    void theClockRunsFromZeroAtTheFirstFrameToOneAtTheLast() {
        assertEquals(0.0, Frame.STILL.clock());
        assertEquals(0.0, new Frame(1, 48).clock());
        assertEquals(1.0, new Frame(48, 48).clock());
        assertEquals(0.5, new Frame(13, 25).clock()); // 12 / 24
        assertEquals(0.25, new Frame(2, 5).clock()); // 1 / 4
        assertEquals(new Frame(3, 12), new Animation(12, 24).frame(3));
        assertThrows(IllegalArgumentException.class, () -> new Frame(0, 4));
        assertThrows(IllegalArgumentException.class, () -> new Frame(5, 4));
        assertThrows(IllegalArgumentException.class, () -> new Animation(0, 24));
        assertThrows(IllegalArgumentException.class, () -> new Animation(4, 0));
        assertEquals(Animation.STILL, RenderSettings.DEFAULT.animation());
    }

    @Test
    void everyRunOfHashSignsBecomesTheZeroPaddedFrameNumber() {
        assertEquals("out/frame-0007.png", FrameFiles.name("out/frame-####.png", 7));
        assertEquals("f48.png", FrameFiles.name("f#.png", 48));
        assertEquals("f12345.png", FrameFiles.name("f###.png", 12345));
        assertEquals("run-003/f003.png", FrameFiles.name("run-###/f###.png", 3));
        assertEquals("plain.png", FrameFiles.name("plain.png", 3));
        assertEquals(true, FrameFiles.isPattern("a#.png"));
        assertEquals(false, FrameFiles.isPattern("a.png"));
    }

    @Test
    void theGifDelayIsAHundredthsOfASecondPerFrameRounded() {
        assertEquals(4, AnimatedGif.delayCentiseconds(24)); // 100 / 24 = 4.17
        assertEquals(4, AnimatedGif.delayCentiseconds(25));
        assertEquals(10, AnimatedGif.delayCentiseconds(10));
        assertEquals(3, AnimatedGif.delayCentiseconds(30)); // 3.33
        assertEquals(1, AnimatedGif.delayCentiseconds(1000)); // no faster than a hundredth
    }
}
