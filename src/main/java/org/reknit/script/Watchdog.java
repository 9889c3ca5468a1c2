package org.reknit.script;

import java.time.Duration;
import java.util.concurrent.TimeoutException;
import java.util.concurrent.atomic.AtomicLong;
import org.graalvm.polyglot.Context;
import org.graalvm.polyglot.PolyglotException;

/**
 * Stops a script that runs past its budget. The calling thread only publishes a ticket per call (a
 * release store) and takes it back with one compare-and-set: no clock read, no hand-off, no allocation.
 * One daemon thread polls the ticket every few milliseconds with its own clock; a ticket it has seen
 * running for a whole budget is claimed and its context interrupted. So a call is stopped after between
 * one budget and one budget plus a tick. The compare-and-set makes the race "call ends while the
 * watchdog fires" harmless: whoever wins decides, and the caller waits for an interrupt in flight
 * before it starts the next call, so an interrupt never lands on a later call.
 */
final class Watchdog implements AutoCloseable {
    private static final long IDLE = 0;
    private static final long INTERRUPTING = -1;
    private static final Duration INTERRUPT_PATIENCE = Duration.ofSeconds(5);

    private final Context context;
    private final long budgetNanos;
    private final long tickMillis;
    private final AtomicLong running = new AtomicLong(IDLE);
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
        running.setRelease(ticket);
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
        long seen = IDLE;
        long seenSince = 0;
        while (!closed) {
            try {
                Thread.sleep(tickMillis);
            } catch (InterruptedException e) {
                return;
            }
            long ticket = running.getAcquire();
            long now = System.nanoTime();
            if (ticket <= 0) {
                seen = IDLE;
            } else if (ticket != seen) {
                seen = ticket;
                seenSince = now;
            } else if (now - seenSince >= budgetNanos && running.compareAndSet(ticket, INTERRUPTING)) {
                interruptUntilStopped();
                running.set(IDLE);
                seen = IDLE;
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
