package org.reknit.script;

import java.time.Duration;

/**
 * How much a model's scripts may do. Untrusted (the default): no Java, no files, no exit, no threads.
 * Trusted: host access as in Disco ({@code Packages}, {@code java.lang.System...}). Every call is bounded
 * by {@code timeout}, and a run by {@code budget} (see {@link RunBudget}). Trust comes from the person
 * running Reknit (the command line, the API's options), never from a model or scenario file.
 *
 * @param trusted   whether scripts may use Java
 * @param timeout   the bound of one call
 * @param budget    the bound of a run (null: none)
 * @param snapshots whether the runtime can write and read its world for a snapshot
 *                  ({@link GraalScriptRuntime#saveWorld}). It costs every runtime that has it: the built-ins are
 *                  captured before any model script and the world the init scripts made is walked
 *                  (docs/SESSIONS.md, "What a snapshot costs"), so it is off unless asked for.
 */
public record ScriptPolicy(boolean trusted, Duration timeout, RunBudget budget, boolean snapshots) {
    public static final Duration DEFAULT_TIMEOUT = Duration.ofSeconds(2);

    public ScriptPolicy {
        budget = budget == null ? RunBudget.UNBOUNDED : budget;
    }

    /** A policy without snapshots. */
    public ScriptPolicy(boolean trusted, Duration timeout, RunBudget budget) {
        this(trusted, timeout, budget, false);
    }

    /** A policy without a run budget and without snapshots: only each call is bounded. */
    public ScriptPolicy(boolean trusted, Duration timeout) {
        this(trusted, timeout, RunBudget.UNBOUNDED);
    }

    public static ScriptPolicy sandboxed() {
        return new ScriptPolicy(false, DEFAULT_TIMEOUT);
    }

    public static ScriptPolicy trusting() {
        return new ScriptPolicy(true, DEFAULT_TIMEOUT);
    }

    /**
     * This policy with or without snapshots.
     *
     * @param on whether the runtime can write and read its world
     * @return the policy
     */
    public ScriptPolicy withSnapshots(boolean on) {
        return new ScriptPolicy(trusted, timeout, budget, on);
    }
}
