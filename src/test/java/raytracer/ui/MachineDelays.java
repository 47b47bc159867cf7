package raytracer.ui;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.TimeUnit;

/**
 * A control thread for the window's timing tests: it only sleeps 5 ms at a time and records how
 * late it wakes, which is the machine's doing (other processes, the collector), whatever the
 * window does. A wait the window is responsible for is a measured wait less {@link #lateness}
 * over the same interval. Started by the constructor; {@link #close} stops it.
 */
final class MachineDelays implements AutoCloseable {

    static final long SLEEP_NANOS = TimeUnit.MILLISECONDS.toNanos(5);

    /** One wake-up: slept from {@code start}, woke at {@code end}, {@code late} ns later than asked. */
    private record Wake(long start, long end, long late) {
    }

    private final List<Wake> wakes = Collections.synchronizedList(new ArrayList<>());
    private final Thread control;

    MachineDelays() {
        control = new Thread(() -> {
            while (!Thread.currentThread().isInterrupted()) {
                long t0 = System.nanoTime();
                try {
                    TimeUnit.NANOSECONDS.sleep(SLEEP_NANOS);
                } catch (InterruptedException e) {
                    return;
                }
                long t1 = System.nanoTime();
                wakes.add(new Wake(t0, t1, Math.max(0, t1 - t0 - SLEEP_NANOS)));
            }
        }, "control");
        control.start();
    }

    /** The most the control thread woke late during a sleep overlapping {@code [from, to]} (ns). */
    long lateness(long from, long to) {
        long machine = 0;
        synchronized (wakes) {
            for (Wake w : wakes) {
                if (w.end >= from && w.start <= to) {
                    machine = Math.max(machine, w.late);
                }
            }
        }
        return machine;
    }

    @Override
    public void close() throws InterruptedException {
        control.interrupt();
        control.join();
    }
}
