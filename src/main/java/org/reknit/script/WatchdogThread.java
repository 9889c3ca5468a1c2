package org.reknit.script;

import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.SynchronousQueue;
import java.util.concurrent.ThreadPoolExecutor;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.locks.LockSupport;

/**
 * The JVM's one watchdog thread: it ticks every {@link Watchdog} that is open, so a thousand live sessions
 * hold one sleeping thread, not a thousand. It wakes at the shortest tick any open watchdog asks for (so
 * each is checked at least as often as it would be by a thread of its own) and is woken at once when a
 * watchdog is opened. Interrupting an overdue context can block (a trusted script inside Java code that
 * ignores interrupts), so that is handed to a short-lived thread: one stuck script never delays the
 * clocks of the others. With no open watchdog the thread ends after {@link #LINGER_MILLIS}, and is started
 * again by the next one.
 */
final class WatchdogThread {
    static final String NAME = "reknit-script-watchdog";
    static final long LINGER_MILLIS = 1_000;

    private static final Set<Watched> OPEN = ConcurrentHashMap.newKeySet();
    private static final Object LOCK = new Object();
    /** Guarded by LOCK. */
    private static Thread thread;

    private static final ThreadPoolExecutor INTERRUPTERS = new ThreadPoolExecutor(0, Integer.MAX_VALUE,
            1, TimeUnit.SECONDS, new SynchronousQueue<>(), r -> {
                Thread t = new Thread(r, "reknit-script-interrupt");
                t.setDaemon(true);
                return t;
            });

    /** What the thread ticks: a {@link Watchdog}. */
    interface Watched {
        /** How often it wants to be ticked. */
        long tickMillis();

        /** One tick, at {@code now} ({@link System#nanoTime()}), on the watchdog thread. */
        void tick(long now);
    }

    private WatchdogThread() {
    }

    static void open(Watched watchdog) {
        OPEN.add(watchdog);
        synchronized (LOCK) {
            if (thread == null) {
                thread = new Thread(WatchdogThread::run, NAME);
                thread.setDaemon(true);
                thread.start();
            } else {
                LockSupport.unpark(thread);
            }
        }
    }

    static void close(Watched watchdog) {
        OPEN.remove(watchdog);
    }

    /** Runs an interrupt off the watchdog thread. */
    static void interruptLater(Runnable interrupt) {
        INTERRUPTERS.execute(interrupt);
    }

    private static void run() {
        long idleSince = 0;
        while (true) {
            long tickMillis = Long.MAX_VALUE;
            for (Watched w : OPEN) tickMillis = Math.min(tickMillis, w.tickMillis());
            if (tickMillis == Long.MAX_VALUE) {
                long now = System.nanoTime();
                if (idleSince == 0) idleSince = now;
                if (now - idleSince >= TimeUnit.MILLISECONDS.toNanos(LINGER_MILLIS) && stopIfIdle()) return;
                LockSupport.parkNanos(TimeUnit.MILLISECONDS.toNanos(LINGER_MILLIS));
                continue;
            }
            idleSince = 0;
            LockSupport.parkNanos(TimeUnit.MILLISECONDS.toNanos(tickMillis));
            long now = System.nanoTime();
            for (Watched w : OPEN) w.tick(now);
        }
    }

    private static boolean stopIfIdle() {
        synchronized (LOCK) {
            if (!OPEN.isEmpty()) return false;
            thread = null;
            return true;
        }
    }
}
