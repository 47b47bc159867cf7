package raytracer.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import javax.swing.SwingUtilities;
import javax.swing.text.BadLocationException;
import org.junit.jupiter.api.Test;
import raytracer.lang.SceneError;

/**
 * Checking as one types a scene of 10,000 lines (names, a macro, loops and thousands of
 * statements) does not delay the typing: the text is parsed on a background thread, and each key
 * typed, while a check of the text before it runs, is handled at once. As in
 * {@link WindowResponsivenessTest}, a control thread ({@link MachineDelays}) measures how late the machine itself wakes
 * threads, and only the delay beyond it counts against the window. A key that waited for a check
 * would wait as long as the check takes: the longest wait must stay under half of that (and
 * under 100 ms when a check is quick), and the typical wait under 20 ms.
 */
class WindowLargeSceneTest extends WindowTestSupport {

    private static final long LIMIT_MILLIS = 100;

    /** A scene of {@code lines} lines, most of them statements; its last line is an error. */
    static String largeScene(int lines) {
        StringBuilder sb = new StringBuilder("""
                image { width 64  height 48 }
                camera { position <0, 40, 120>  look_at <0, 0, 0>  fov 50 }
                light directional { direction <1, 2, 1>  intensity 0.9 }
                material clay { color rgb(0.8, 0.5, 0.3)  kd 0.8 }
                let r = 0.2
                macro bead(x, y) { sphere { center <x, y, 0>  radius r  material clay } }
                for i in 0 .. 99 { bead(i - 50, 10) }
                """);
        int n = 7;
        while (n < lines - 1) {
            int i = n;
            sb.append(i % 3 == 0 ? "bead(" + (i % 100 - 50) + ", " + (i / 100 - 50) + ")\n"
                    : "sphere { center <" + (i % 100 - 50) + ", " + (i / 100 - 50) + ", -2>  radius r * 1.5  material clay }\n");
            n++;
        }
        sb.append("sphere { center <0, 0, 0>  radius -1 }\n");
        return sb.toString();
    }

    @Test
    void typingInATenThousandLineSceneIsNotDelayedByTheCheck() throws Exception {
        String text = largeScene(10_000);
        assertThat(text.split("\n")).hasSize(10_000);
        open(scene("large.scene", text));
        await("the scene's error to be listed", () -> edt(() -> frame.problems().count()) == 1, RENDER_TIMEOUT);
        assertThat(edt(() -> frame.problems().errorList().getModel().getElementAt(0).line())).isEqualTo(10_000);
        run(() -> frame.cancelAction.actionPerformed(null));
        long checkStart = System.nanoTime();
        assertThat(org.junit.jupiter.api.Assertions.assertThrows(raytracer.lang.SceneException.class,
                () -> raytracer.lang.SceneParser.parse(text, "large.scene", dir)).errors()).hasSize(1);
        long checkMillis = TimeUnit.NANOSECONDS.toMillis(System.nanoTime() - checkStart);

        MachineDelays machine = new MachineDelays();

        // Bursts of keys with pauses longer than the check's delay, so that checks of the text run
        // while the next keys are typed: each key is a change of the document on the event thread.
        List<long[]> keys = new ArrayList<>();
        String typed = "sphere { center <1, 2, 3>  radius 0.5  material clay }\n";
        int at = text.indexOf("sphere { center <0, 0, 0>  radius -1 }");
        try {
            for (int k = 0; k < typed.length(); k++) {
                char c = typed.charAt(k);
                int offset = at + k;
                AtomicLong handled = new AtomicLong();
                java.util.concurrent.CountDownLatch done = new java.util.concurrent.CountDownLatch(1);
                long posted = System.nanoTime();
                SwingUtilities.invokeLater(() -> {
                    try {
                        frame.editor().textArea().getDocument().insertString(offset, String.valueOf(c), null);
                    } catch (BadLocationException e) {
                        throw new IllegalStateException(e);
                    }
                    handled.set(System.nanoTime());
                    done.countDown();
                });
                assertThat(done.await(10, TimeUnit.SECONDS)).as("key handled").isTrue();
                keys.add(new long[] {posted, handled.get()});
                Thread.sleep(k % 12 == 11 ? MainFrame.CHECK_DELAY_MILLIS + 150 : 40);
            }
        } finally {
            machine.close();
        }

        long worst = 0, worstRaw = 0;
        List<Long> waits = new ArrayList<>();
        for (long[] key : keys) {
            long late = machine.lateness(key[0], key[1]);
            worst = Math.max(worst, key[1] - key[0] - late);
            worstRaw = Math.max(worstRaw, key[1] - key[0]);
            waits.add(key[1] - key[0] - late);
        }
        waits.sort(null);
        assertThat(TimeUnit.NANOSECONDS.toMillis(waits.get(waits.size() / 2)))
                .as("typical wait of a key beyond the machine's own delays, in ms").isLessThan(20);
        assertThat(TimeUnit.NANOSECONDS.toMillis(worst))
                .as("longest wait of a key beyond the machine's own delays, in ms, over %d keys (longest raw wait %d ms), "
                        + "a check taking %d ms", keys.size(), TimeUnit.NANOSECONDS.toMillis(worstRaw), checkMillis)
                .isLessThan(Math.max(LIMIT_MILLIS, checkMillis / 2));

        // the check of the final text comes: the error has moved down one line
        await("the final text to be checked", () -> edt(() -> {
            if (frame.problems().count() != 1) {
                return false;
            }
            SceneError e = frame.problems().errorList().getModel().getElementAt(0);
            return e.line() == 10_001;
        }), RENDER_TIMEOUT);
    }
}
