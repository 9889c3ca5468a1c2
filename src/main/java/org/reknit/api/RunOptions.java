package org.reknit.api;

import java.time.Duration;

import org.reknit.engine.EngineOptions;
import org.reknit.script.ScriptPolicy;

/**
 * How to run: whether the model's scripts are trusted with Java, their time budget, and repair settings
 * that override the scenario's ({@code null}: the scenario's own, or the defaults).
 */
public record RunOptions(boolean trustScripts, Duration scriptTimeout, RepairSettings repairOverride,
                         EngineOptions engine, boolean solveEveryCandidate) {
    public static RunOptions defaults() {
        return new RunOptions(false, ScriptPolicy.DEFAULT_TIMEOUT, null, EngineOptions.defaults(), false);
    }

    public RunOptions withTrust(boolean trust) {
        return new RunOptions(trust, scriptTimeout, repairOverride, engine, solveEveryCandidate);
    }

    public RunOptions withRepair(RepairSettings settings) {
        return new RunOptions(trustScripts, scriptTimeout, settings, engine, solveEveryCandidate);
    }

    public RunOptions withSolveEveryCandidate(boolean on) {
        return new RunOptions(trustScripts, scriptTimeout, repairOverride, engine, on);
    }

    public RunOptions withScriptTimeout(Duration timeout) {
        return new RunOptions(trustScripts, timeout, repairOverride, engine, solveEveryCandidate);
    }
}
