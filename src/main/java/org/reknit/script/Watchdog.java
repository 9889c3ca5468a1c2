package org.reknit.script;

import java.time.Duration;
import java.util.concurrent.TimeoutException;
import java.util.concurrent.atomic.AtomicLong;
import org.graalvm.polyglot.Context;
import org.graalvm.polyglot.PolyglotException;

/**
 * Stops a script that runs past its budget. The calling thread only publishes a deadline and a ticket
 * (a volatile write and a compare-and-set per call, no hand-off); one daemon thread polls them every
 * few milliseconds and interrupts the context when a deadline has passed. The ticket makes the race
 * "call ends while the watchdog fires" harmless: whoever wins the compare-and-set decides the outcome,
 * and the caller waits for an interrupt in flight before it starts the next call.
 */
final class Watchdog implements AutoCloseable {
    private static final long IDLE = 0;
    private static final long INTERRUPTING = -1;
    private static final Duration INTERRUPT_PATIENCE = Duration.ofSeconds(5);

    private final Context context;
    private final long budgetNanos;
    private final long tickMillis;
    private final AtomicLong running = new AtomicLong(IDLE);
    private volatile long deadline;
    private volatile boolean closed;
    private long nextTicket = 1;
    private final Thread thread;

    Watchdog(Context context, Duration budget, String name) {
        this.context = context;
        this.budgetNanos = budget.toNanos();
        this.tickMillis = Math.max(1, Math.min(10, budget.toMillis() / 50));
        this.thread = new Thread(this::watch, name);
        thread.setDaemon(true);
        thread.start();
    }

    /** Starts the clock for one call; returns the ticket to give back to {@link #finish}. */
    long start() {
        long ticket = nextTicket++;
        deadline = System.nanoTime() + budgetNanos;
        running.set(ticket);
        return ticket;
    }

    /** Stops the clock; false when the watchdog had already claimed this call as overdue. */
    boolean finish(long ticket) {
        if (running.compareAndSet(ticket, IDLE)) {
            return true;
        }
        while (running.get() == INTERRUPTING) {
            Thread.onSpinWait();
        }
        return false;
    }

    private void watch() {
        while (!closed) {
            try {
                Thread.sleep(tickMillis);
            } catch (InterruptedException e) {
                return;
            }
            long ticket = running.get();
            if (ticket > 0 && System.nanoTime() - deadline > 0 && running.compareAndSet(ticket, INTERRUPTING)) {
                interruptUntilStopped();
                running.set(IDLE);
            }
        }
    }

    private void interruptUntilStopped() {
        while (!closed) {
            try {
                context.interrupt(INTERRUPT_PATIENCE);
                return;
            } catch (TimeoutException e) {
                // The script sits in host code that ignores interrupts (trusted mode only): try again.
            } catch (IllegalStateException | PolyglotException e) {
                return; // the context was closed meanwhile
            }
        }
    }

    @Override
    public void close() {
        closed = true;
        thread.interrupt();
        running.set(IDLE);
    }
}
