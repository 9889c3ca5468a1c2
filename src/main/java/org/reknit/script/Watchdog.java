package org.reknit.script;

import java.time.Duration;
import java.util.concurrent.TimeoutException;
import java.util.concurrent.atomic.AtomicLong;
import org.graalvm.polyglot.Context;
import org.graalvm.polyglot.PolyglotException;

/**
 * Stops a script that runs past its budget. The calling thread only publishes a ticket per call (a
 * release store) and takes it back with one compare-and-set: no clock read, no hand-off, no allocation.
 * The JVM's one {@link WatchdogThread} ticks every open watchdog every few milliseconds with its own clock;
 * a ticket seen running for a whole budget is claimed and its context interrupted. So a call is stopped
 * after between one budget and one budget plus a tick. The compare-and-set makes the race "call ends while
 * the watchdog fires" harmless: whoever wins decides, and the caller waits for an interrupt in flight
 * before it starts the next call, so an interrupt never lands on a later call.
 * <p>
 * The same ticks keep the run's budget ({@link RunBudget}): the time scripts ran is summed from them
 * (each tick that finds a call running adds the time since the previous tick: a sample, whose
 * expected value is the true total, so the calls themselves still read no clock), and the wall clock is
 * compared with the run's deadline. When either is spent, the running call is stopped and {@link #spent()}
 * says which, for good.
 */
final class Watchdog implements AutoCloseable, WatchdogThread.Watched {
    private static final long IDLE = 0;
    private static final long INTERRUPTING = -1;
    private static final Duration INTERRUPT_PATIENCE = Duration.ofSeconds(5);

    private final Context context;
    private final long budgetNanos;
    private final long scriptLimitNanos;
    private final long wallLimitNanos;
    private final long tickMillis;
    private final AtomicLong running = new AtomicLong(IDLE);
    private volatile boolean closed;
    private volatile long deadline;
    private volatile RunBudget.Kind spent;
    private volatile long scriptNanos;
    /** Script time spent before a restore, less what restoring spent: scriptNanos plus this is the run's total. */
    private volatile long carriedScriptNanos;
    private long nextTicket = 1;
    /** The ticker's own state: only the watchdog thread reads and writes these. */
    private long seen = IDLE;
    private long seenSince;
    private long lastTick;

    /** @param perCall zero or negative: calls are not bounded one by one (only the run's budget, if any) */
    Watchdog(Context context, Duration perCall, RunBudget run) {
        this.context = context;
        long perCallNanos = perCall == null ? 0 : perCall.toNanos();
        this.budgetNanos = perCallNanos > 0 ? perCallNanos : Long.MAX_VALUE;
        this.scriptLimitNanos = Math.max(0, run.scripts().toNanos());
        this.wallLimitNanos = Math.max(0, run.wall().toNanos());
        long shortest = Math.min(budgetNanos, Math.min(positive(scriptLimitNanos), positive(wallLimitNanos)));
        this.tickMillis = Math.max(1, Math.min(10, shortest / 50_000_000L));
        this.lastTick = System.nanoTime();
        WatchdogThread.open(this);
    }

    @Override
    public long tickMillis() {
        return tickMillis;
    }

    private static long positive(long nanos) {
        return nanos > 0 ? nanos : Long.MAX_VALUE;
    }

    /** Starts the run's wall clock (if the budget has one) now, with {@code usedNanos} of it spent already. */
    void startRunClock(long usedNanos) {
        if (wallLimitNanos > 0) {
            long at = System.nanoTime() + wallLimitNanos - usedNanos;
            deadline = at == 0 ? 1 : at;
        }
    }

    /** Stops the run's wall clock: a pause between two runs spends none of it. */
    void stopRunClock() {
        deadline = 0;
    }

    /** Goes on from a snapshot: the run's scripts had run {@code totalNanos} (restoring counts in it, not on top). */
    void carryScriptTime(long totalNanos) {
        carriedScriptNanos = totalNanos - scriptNanos;
        // A restored run may end before the first tick: say at once when what it carries already spends the budget.
        if (spent == null && scriptLimitNanos > 0 && totalNanos >= scriptLimitNanos) {
            spent = RunBudget.Kind.SCRIPT_TIME;
        }
    }

    /** Which run budget is spent, or null. */
    RunBudget.Kind spent() {
        return spent;
    }

    /**
     * Whether a run budget is spent: what every call asks. A boolean, not the kind, because the JIT does not
     * inline a method whose return type is not loaded yet, and {@link RunBudget.Kind} is loaded only once spent.
     */
    boolean anySpent() {
        return spent != null;
    }

    long limitMillis(RunBudget.Kind kind) {
        return (kind == RunBudget.Kind.WALL_TIME ? wallLimitNanos : scriptLimitNanos) / 1_000_000L;
    }

    /** The time scripts ran so far, as sampled by the ticks. */
    long scriptNanos() {
        return scriptNanos + carriedScriptNanos;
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

    @Override
    public void tick(long now) {
        if (closed) return;
        long ticket = running.getAcquire();
        if (ticket > 0) {
            scriptNanos += now - lastTick;
        }
        lastTick = now;
        if (spent == null) {
            if (scriptLimitNanos > 0 && scriptNanos + carriedScriptNanos >= scriptLimitNanos) {
                spent = RunBudget.Kind.SCRIPT_TIME;
            } else if (deadline != 0 && now - deadline >= 0) {
                spent = RunBudget.Kind.WALL_TIME;
            }
        }
        if (ticket <= 0) {
            seen = IDLE;
        } else if (ticket != seen) {
            seen = ticket;
            seenSince = now;
        }
        boolean overdue = ticket > 0 && (spent != null || now - seenSince >= budgetNanos);
        if (overdue && running.compareAndSet(ticket, INTERRUPTING)) {
            seen = IDLE;
            WatchdogThread.interruptLater(() -> {
                interruptUntilStopped();
                running.set(IDLE);
            });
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
        WatchdogThread.close(this);
        running.set(IDLE);
    }
}
