package org.reknit.api;

import java.io.OutputStream;
import java.time.Duration;

import org.reknit.engine.EngineOptions;
import org.reknit.script.RunBudget;
import org.reknit.script.ScriptPolicy;
import org.reknit.scenario.RepairSettings;

/**
 * How to run: whether the model's scripts are trusted with Java (only the person running Reknit decides
 * that; a scenario can only ask for less), the time budget of one script call and of the whole run, and
 * repair settings that override the scenario's ({@code null}: the scenario's own, or the defaults).
 *
 * @param trustScripts        whether the model's scripts may use Java
 * @param scriptTimeout       the time budget of one script call
 * @param repairOverride      repair settings over the scenario's, or null
 * @param engine              the engine's options
 * @param solveEveryCandidate whether repair asks the planner about every candidate
 * @param budget              the run's budget (never null: null given becomes the defaults)
 * @param scriptOutput        where the session's scripts print ({@code print}, {@code console.log}); null for
 *                            standard error, so that standard output stays the host's (a {@code --json} report)
 * @param snapshots           whether the session can be snapshot ({@link Session#snapshot()}); off by default, because
 *                            it costs every session open (docs/SESSIONS.md, "What a snapshot costs")
 */
public record RunOptions(boolean trustScripts, Duration scriptTimeout, RepairSettings repairOverride,
                         EngineOptions engine, boolean solveEveryCandidate, RunBudget budget, OutputStream scriptOutput,
                         boolean snapshots) {
    /**
     * Options as given; a null budget becomes the defaults ({@link RunBudget#defaults()}).
     *
     * @param trustScripts        whether the model's scripts may use Java
     * @param scriptTimeout       the time budget of one script call
     * @param repairOverride      repair settings over the scenario's, or null
     * @param engine              the engine's options
     * @param solveEveryCandidate whether repair asks the planner about every candidate
     * @param budget              the run's budget, null for the defaults
     * @param scriptOutput        where scripts print, null for standard error
     * @param snapshots           whether the session can be snapshot
     */
    public RunOptions {
        budget = budget == null ? RunBudget.defaults() : budget;
    }

    /**
     * Without snapshots.
     *
     * @param trustScripts        whether the model's scripts may use Java
     * @param scriptTimeout       the time budget of one script call
     * @param repairOverride      repair settings over the scenario's, or null
     * @param engine              the engine's options
     * @param solveEveryCandidate whether repair asks the planner about every candidate
     * @param budget              the run's budget, null for the defaults
     * @param scriptOutput        where scripts print, null for standard error
     */
    public RunOptions(boolean trustScripts, Duration scriptTimeout, RepairSettings repairOverride,
                      EngineOptions engine, boolean solveEveryCandidate, RunBudget budget, OutputStream scriptOutput) {
        this(trustScripts, scriptTimeout, repairOverride, engine, solveEveryCandidate, budget, scriptOutput, false);
    }

    /**
     * Scripts printing to standard error.
     *
     * @param trustScripts        whether the model's scripts may use Java
     * @param scriptTimeout       the time budget of one script call
     * @param repairOverride      repair settings over the scenario's, or null
     * @param engine              the engine's options
     * @param solveEveryCandidate whether repair asks the planner about every candidate
     * @param budget              the run's budget, null for the defaults
     */
    public RunOptions(boolean trustScripts, Duration scriptTimeout, RepairSettings repairOverride,
                      EngineOptions engine, boolean solveEveryCandidate, RunBudget budget) {
        this(trustScripts, scriptTimeout, repairOverride, engine, solveEveryCandidate, budget, null);
    }

    /**
     * With the default run budget ({@link RunBudget#defaults()}).
     *
     * @param trustScripts        whether the model's scripts may use Java
     * @param scriptTimeout       the time budget of one script call
     * @param repairOverride      repair settings over the scenario's, or null
     * @param engine              the engine's options
     * @param solveEveryCandidate whether repair asks the planner about every candidate
     */
    public RunOptions(boolean trustScripts, Duration scriptTimeout, RepairSettings repairOverride,
                      EngineOptions engine, boolean solveEveryCandidate) {
        this(trustScripts, scriptTimeout, repairOverride, engine, solveEveryCandidate, RunBudget.defaults());
    }

    /** {@return sandboxed scripts, the default script time budget, the scenario's repair settings, default engine options} */
    public static RunOptions defaults() {
        return new RunOptions(false, ScriptPolicy.DEFAULT_TIMEOUT, null, EngineOptions.defaults(), false);
    }

    /**
     * These options, trusting the model's scripts or not.
     *
     * @param trust whether the model's scripts may use Java (only the person running decides this)
     * @return these options with that trust
     */
    public RunOptions withTrust(boolean trust) {
        return new RunOptions(trust, scriptTimeout, repairOverride, engine, solveEveryCandidate, budget, scriptOutput, snapshots);
    }

    /**
     * These options with other repair settings.
     *
     * @param settings repair settings that replace the scenario's; {@code null} keeps the scenario's
     * @return these options with those settings
     */
    public RunOptions withRepair(RepairSettings settings) {
        return new RunOptions(trustScripts, scriptTimeout, settings, engine, solveEveryCandidate, budget, scriptOutput, snapshots);
    }

    /**
     * These options, asking the planner about every candidate or not.
     *
     * @param on whether repair asks the planner about every candidate goal instead of stopping at the first plan
     *           (the evaluation's survey mode)
     * @return these options with that mode
     */
    public RunOptions withSolveEveryCandidate(boolean on) {
        return new RunOptions(trustScripts, scriptTimeout, repairOverride, engine, on, budget, scriptOutput, snapshots);
    }

    /**
     * These options with another time budget for one script call.
     *
     * @param timeout the time budget of one script call
     * @return these options with that budget
     */
    public RunOptions withScriptTimeout(Duration timeout) {
        return new RunOptions(trustScripts, timeout, repairOverride, engine, solveEveryCandidate, budget, scriptOutput, snapshots);
    }

    /**
     * These options with another budget for the whole run.
     *
     * @param runBudget the run's wall time and total script time ({@link RunBudget}; zero: that one is off)
     * @return these options with that budget
     */
    public RunOptions withBudget(RunBudget runBudget) {
        return new RunOptions(trustScripts, scriptTimeout, repairOverride, engine, solveEveryCandidate, runBudget, scriptOutput, snapshots);
    }

    /**
     * These options with another place for what the session's scripts print. JavaScript's {@code print} and
     * {@code console.log} go there, per session; Java's {@code System.out} under trusted scripts is the JVM's own
     * stream, shared by every session of the JVM (the command line swaps it for the run's duration).
     *
     * @param out where scripts print; null for standard error
     * @return these options with that output
     */
    public RunOptions withScriptOutput(OutputStream out) {
        return new RunOptions(trustScripts, scriptTimeout, repairOverride, engine, solveEveryCandidate, budget, out, snapshots);
    }

    /**
     * These options with or without snapshots. With them, the session can be written to a file and restored
     * ({@link Session#snapshot()}); each session open then costs more: the script runtime captures the built-ins
     * before the first model script and walks the world the init scripts made (docs/SESSIONS.md, "What a snapshot
     * costs"). {@link Session#restore} has them on whatever these say, so that the restored session can be
     * snapshot again.
     *
     * @param on whether the session can be snapshot
     * @return these options with that setting
     */
    public RunOptions withSnapshots(boolean on) {
        return new RunOptions(trustScripts, scriptTimeout, repairOverride, engine, solveEveryCandidate, budget, scriptOutput, on);
    }
}
