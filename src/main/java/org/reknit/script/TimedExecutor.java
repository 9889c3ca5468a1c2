package org.reknit.script;

import org.graalvm.polyglot.Context;
import org.graalvm.polyglot.PolyglotException;
import org.graalvm.polyglot.Source;
import org.graalvm.polyglot.Value;

/**
 * The timed part of {@link GraalScriptRuntime}: the one way into the script world, under each call's time
 * budget and the run's ({@link Watchdog}), with whatever a call throws translated into a {@link ScriptFailure}.
 */
final class TimedExecutor {
    private final Context context;
    private final FailureTranslator failures;
    /** Null when neither a per-call timeout nor a run budget is set. */
    private final Watchdog watchdog;
    private int depth;
    private final OneThreadAtATime confinement = new OneThreadAtATime("this session (and its script runtime)");
    /** Volatile: another thread may close the runtime while a script runs (that stops the script). */
    private volatile boolean closed;
    /** Evaluates a {@link Source} (the first argument) in the global scope. */
    final Access eval = this::evalSource;

    TimedExecutor(Context context, FailureTranslator failures, Watchdog watchdog) {
        this.context = context;
        this.failures = failures;
        this.watchdog = watchdog;
    }

    /**
     * One touch of the script world: {@code run(target, a, b)}. The accesses are constants that capture
     * nothing, so a call allocates nothing of its own.
     */
    @FunctionalInterface
    interface Access {
        Value run(Value target, Object a, Object b);
    }

    static final Access EXECUTE = (function, arguments, none) -> function.execute((Object[]) arguments);
    static final Access CALL1 = (function, a, none) -> function.execute(a);
    static final Access CALL2 = (function, a, b) -> function.execute(a, b);
    static final Access GET = (object, key, none) -> object.getMember((String) key);
    static final Access PUT = (object, key, value) -> {
        object.putMember((String) key, value);
        return null;
    };
    static final Access REMOVE = (object, key, none) -> {
        object.removeMember((String) key);
        return null;
    };

    /**
     * The one way into the script world: every script, every read or write of a slot, every helper that
     * looks at a value runs here, under the call's time budget and the run's, and whatever it throws
     * becomes a {@link ScriptFailure} of {@code origin} (or {@link RunBudgetSpent}, {@link ScriptRuntimeClosed}).
     * A failure is translated while the call's ticket still runs, because describing a thrown value may
     * run a Proxy's trap. Re-entrant calls (a trusted script calling Java that calls the runtime) run under
     * the outer call's budget.
     * <p>
     * The hot path: a volatile read for closed, a CAS to enter (none when the thread is inside already, as in
     * a session's run), a release store and a CAS for the clock, a release store to leave. Everything else is
     * in methods of its own, so that this one stays small enough for the JIT to inline into its callers:
     * there {@code access} is a constant, and the call through it is direct instead of megamorphic.
     */
    Value timed(String origin, int userLines, Access access, Value target, Object a, Object b) {
        // requireOpen() without its confinement check: enter() refuses another thread the same way.
        if (closed) throw new ScriptRuntimeClosed();
        boolean entered = confinement.enter();
        try {
            long ticket = startClock();
            Value result;
            depth++;
            try {
                result = access.run(target, a, b);
            } catch (RuntimeException e) {
                throw failed(e, ticket, origin, userLines, access, a);
            } catch (Error e) {
                stopClockAfter(ticket);
                throw e;
            } finally {
                depth--;
            }
            stopClock(ticket, null, origin, access, a);
            return result;
        } finally {
            confinement.leave(entered);
        }
    }

    /** Calls a compiled script's function: every condition and every script the engine runs. */
    Value call(String origin, Value function, Object[] arguments) {
        return timed(origin, Integer.MAX_VALUE, EXECUTE, function, arguments, null);
    }

    /** No ticket: the call is not clocked (no watchdog, or it runs inside an outer call, under its clock). */
    private static final long UNCLOCKED = 0;

    /** Starts the clock of an outermost call, refusing it when the run's budget is spent. */
    private long startClock() {
        if (watchdog == null || depth > 0) return UNCLOCKED;
        if (watchdog.anySpent()) throw budgetSpent();
        return watchdog.start();
    }

    /**
     * Stops the call's clock. When the watchdog had claimed the call as overdue (it interrupted it, or is
     * about to), the call ends in what ran out, whatever it returned or threw ({@code failure}, or null).
     */
    private void stopClock(long ticket, RuntimeException failure, String origin, Access access, Object a) {
        if (ticket == UNCLOCKED || watchdog.finish(ticket)) return;
        if (closed) throw new ScriptRuntimeClosed();
        if (watchdog.anySpent()) throw budgetSpent();
        throw failure instanceof ScriptFailure f && f.reason() == ScriptFailure.Reason.TIMEOUT ? f
                : failures.timeout(who(origin, access, a));
    }

    /** Stops the clock of a call that ends in a throwable passed on as it is. */
    private void stopClockAfter(long ticket) {
        if (ticket != UNCLOCKED) watchdog.finish(ticket);
    }

    /** What a call that threw {@code e} ends in; the clock is stopped after the failure was described. */
    private RuntimeException failed(RuntimeException e, long ticket, String origin, int userLines, Access access, Object a) {
        RuntimeException failure;
        if (e instanceof PolyglotException p) {
            failure = closed ? new ScriptRuntimeClosed() : translated(p, who(origin, access, a), userLines);
        } else if (e instanceof UnsupportedOperationException) {
            failure = new ScriptFailure(ScriptFailure.Reason.THREW, who(origin, access, a), refusedChange(access, a));
        } else if (e instanceof IllegalStateException refused && !closed) {
            stopClockAfter(ticket);
            return OneThreadAtATime.isGraalMultiThreadRefusal(refused) ? confinement.refusal() : refused;
        } else if (e instanceof IllegalStateException) {
            failure = new ScriptRuntimeClosed();
        } else {
            stopClockAfter(ticket);
            return e;
        }
        stopClock(ticket, failure, origin, access, a);
        return failure;
    }

    /** Whose failure it is: the script's origin, or for a slot access what was done to which key. */
    private static String who(String origin, Access access, Object a) {
        return access == GET || access == PUT || access == REMOVE ? origin + " '" + a + "'" : origin;
    }

    private ScriptFailure translated(PolyglotException e, String origin, int userLines) {
        try {
            return failures.translate(e, origin, origin, userLines);
        } catch (PolyglotException describing) {
            // Showing what was thrown ran a Proxy trap that threw or was stopped in its turn.
            return e.isInterrupted() || describing.isInterrupted() ? failures.timeout(origin)
                    : new ScriptFailure(ScriptFailure.Reason.THREW, origin, "threw a value that cannot be shown");
        }
    }

    private static String refusedChange(Access access, Object key) {
        String what = access == REMOVE ? "delete" : "set";
        return "cannot " + what + " '" + key + "': the object is frozen or sealed, or the property is read-only";
    }

    private Value evalSource(Value none, Object source, Object nothing) {
        return context.eval((Source) source);
    }

    /** The failure for a spent run budget (budgetSpentKind() not null). */
    RunBudgetSpent budgetSpent() {
        RunBudget.Kind kind = watchdog.spent();
        return new RunBudgetSpent(kind, watchdog.limitMillis(kind));
    }

    /** When the run's call began ({@link System#nanoTime()}), 0 between calls; only the session's thread uses these. */
    private long runStartedAt;
    /** Wall time spent in the run's earlier calls (and before a restore). */
    private long wallUsedNanos;

    /** Starts the wall clock of the run's budget ({@link ScriptPolicy#budget()}), going on from what it spent. */
    void startRunClock() {
        runStartedAt = System.nanoTime();
        if (watchdog != null) watchdog.startRunClock(wallUsedNanos);
    }

    /** Stops the run's wall clock at the end of a call of the run: the pause after it is not counted. */
    void stopRunClock() {
        if (runStartedAt != 0) wallUsedNanos += System.nanoTime() - runStartedAt;
        runStartedAt = 0;
        if (watchdog != null) watchdog.stopRunClock();
    }

    /** What the run spent of its budget so far. */
    RunBudget.Used budgetUsed() {
        long wall = wallUsedNanos + (runStartedAt == 0 ? 0 : System.nanoTime() - runStartedAt);
        return new RunBudget.Used(wall / 1_000_000L, scriptMillis());
    }

    /** Goes on from a snapshot's budget: its wall and script time count as spent. */
    void resumeBudget(RunBudget.Used used) {
        wallUsedNanos = used.wallMillis() * 1_000_000L;
        if (watchdog != null) watchdog.carryScriptTime(used.scriptMillis() * 1_000_000L);
    }

    /** Which of the run's budgets is spent, or null. */
    RunBudget.Kind budgetSpentKind() {
        return watchdog == null ? null : watchdog.spent();
    }

    /** About how long scripts ran so far (sampled; 0 without a watchdog). */
    long scriptMillis() {
        return watchdog == null ? 0 : watchdog.scriptNanos() / 1_000_000L;
    }

    void requireOpen() {
        if (closed) {
            throw new ScriptRuntimeClosed();
        }
        confinement.check();
    }

    /**
     * The thread confinement of this runtime: while a thread is inside it (a session enters it for a whole
     * run), every call from another thread is refused at once, and the thread inside is never disturbed.
     */
    OneThreadAtATime confinement() {
        return confinement;
    }

    boolean isClosed() {
        return closed;
    }

    /** Stops the clock; the caller then closes the context, which ends a script still running. */
    void close() {
        closed = true;
        if (watchdog != null) {
            watchdog.close();
        }
    }
}
