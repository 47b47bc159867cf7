package raytracer.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Test;

/**
 * The event thread never waits on rendering: while a large image renders on every core, events
 * posted to the event queue are handled within 100 ms (95 in 100 of them; none waits half a
 * second).
 *
 * <p>On a machine shared with other work, the operating system alone can keep any thread off
 * the processor for a while, whatever the window does. A control thread ({@link MachineDelays}), which only sleeps 5 ms
 * at a time, measures that: how late it wakes up is the machine's doing. An event's wait counts
 * against the window only beyond the control thread's lateness over the same interval. A window
 * that blocked its event thread on the render (an {@code await()}, a lock held by workers)
 * would fail by seconds, since the control thread would keep waking on time.
 */
class WindowResponsivenessTest extends WindowTestSupport {

    private static final long LIMIT_NANOS = TimeUnit.MILLISECONDS.toNanos(100);
    /**
     * The longest any one event may wait: a collection of the heap or the paint of a large image
     * on a loaded machine may take a little over {@link #LIMIT_NANOS} once, a window blocked on the
     * render waits for seconds.
     */
    private static final long WORST_NANOS = TimeUnit.MILLISECONDS.toNanos(500);
    /** One event: posted at {@code posted}, run at {@code handled}. */
    private record Event(long posted, long handled) {
        long delay() {
            return handled - posted;
        }
    }

    @Test
    void eventsAreHandledWithin100MillisecondsDuringALargeRender() throws Exception {
        Rendering before = edt(frame::shown);
        open(scene("heavy.scene", HEAVY));
        await("the render to be under way", () -> edt(() -> {
            Rendering r = frame.shown();
            return r != null && r != before && r.tilesDone() >= 1;
        }), RENDER_TIMEOUT);
        Rendering r = edt(frame::shown);

        MachineDelays machine = new MachineDelays();

        List<Event> events = new ArrayList<>();
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(3);
        try {
            while (System.nanoTime() < end && !r.finished()) {
                AtomicLong handled = new AtomicLong();
                CountDownLatch latch = new CountDownLatch(1);
                long posted = System.nanoTime();
                SwingUtilities.invokeLater(() -> {
                    handled.set(System.nanoTime());
                    latch.countDown();
                });
                assertThat(latch.await(10, TimeUnit.SECONDS)).as("event handled").isTrue();
                events.add(new Event(posted, handled.get()));
                Thread.sleep(20);
            }
        } finally {
            machine.close();
        }
        boolean stillRendering = !r.finished();
        run(() -> frame.cancelAction.actionPerformed(null));
        await("the render to stop", r::finished, RENDER_TIMEOUT);

        assertThat(stillRendering).as("the render lasted the whole measurement").isTrue();
        assertThat(events).hasSizeGreaterThan(50);
        List<Long> waits = new ArrayList<>();
        long worstRaw = 0;
        for (Event e : events) {
            long late = machine.lateness(e.posted, e.handled);
            waits.add(Math.max(0, e.delay() - late));
            worstRaw = Math.max(worstRaw, e.delay());
        }
        java.util.Collections.sort(waits);
        long p95 = waits.get((int) Math.ceil(0.95 * waits.size()) - 1), worst = waits.get(waits.size() - 1);
        String what = String.format(java.util.Locale.ROOT, " over %d events (longest raw wait %d ms)", events.size(),
                TimeUnit.NANOSECONDS.toMillis(worstRaw));
        assertThat(TimeUnit.NANOSECONDS.toMillis(p95))
                .as("the 95th percentile of the waits of events beyond the machine's own delays, in ms" + what)
                .isLessThan(TimeUnit.NANOSECONDS.toMillis(LIMIT_NANOS));
        assertThat(TimeUnit.NANOSECONDS.toMillis(worst))
                .as("the longest wait of an event beyond the machine's own delays, in ms" + what)
                .isLessThan(TimeUnit.NANOSECONDS.toMillis(WORST_NANOS));
    }
}
