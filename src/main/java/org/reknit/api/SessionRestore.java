package org.reknit.api;

import java.util.ArrayList;
import java.util.List;

import org.reknit.engine.Engine;
import org.reknit.engine.EngineState;
import org.reknit.model.load.LoadResult;
import org.reknit.model.load.ModelDigest;
import org.reknit.repair.Repairer;
import org.reknit.scenario.Scenario;
import org.reknit.script.GraalScriptRuntime;
import org.reknit.script.WorldNotKept;

/**
 * Takes a {@link SessionSnapshot} of a session's parts and puts one back into a fresh session's parts: the engine
 * exports its nodes, whose {@code $this} objects are written with the world so that a slot's value stays the
 * world's own object; a restore rebuilds the world first, then hands the objects to the engine's nodes.
 */
final class SessionRestore {
    private SessionRestore() { }

    static SessionSnapshot snapshot(LoadResult models, Scenario scenario, Engine engine, GraalScriptRuntime runtime,
                                    Repairer repairer, List<Integer> eventsRemaining, int turnsTaken, long stepsTaken,
                                    ReportBuilder report, List<RunReport.BreakdownReport> breakdowns,
                                    org.reknit.script.RunBudget budget) {
        List<ModelDigest> digests;
        try {
            digests = ModelDigest.of(models);
        } catch (IllegalArgumentException e) {
            throw new SnapshotException(e.getMessage());
        }
        List<Object> values = new ArrayList<>();
        EngineState state = engine.exportState(values);
        List<String> labels = engine.valueLabels(state);
        try {
            return new SessionSnapshot(SessionSnapshot.FORMAT, SessionSnapshot.VERSION, digests, scenario, state,
                    runtime.saveWorld(labels, values), repairer.progress(), eventsRemaining, turnsTaken, stepsTaken,
                    report.executed, report.scriptErrors, breakdowns, SessionSnapshot.Budget.of(budget, runtime.budgetUsed(),
                    runtime.policy().timeout()));
        } catch (WorldNotKept e) {
            throw new SnapshotException("the session cannot be snapshot: " + e.getMessage()
                    + " (a snapshot keeps data, the init scripts' objects and functions, and built-ins; docs/SESSIONS.md)");
        }
    }

    /** Refuses models that are not those of the snapshot: the same number, each with the same digest. */
    static void checkModels(LoadResult models, SessionSnapshot snapshot) {
        String mismatch = ModelDigest.mismatch(models, snapshot.models());
        if (mismatch != null) throw new SnapshotException(mismatch);
    }

    /** Puts the snapshot into a session made without starting its goal (the init scripts ran). */
    static void into(SessionSnapshot from, Engine engine, GraalScriptRuntime runtime, Repairer repairer,
                     ScenarioHooks hooks, UserTurns turns, ReportBuilder report,
                     List<RunReport.BreakdownReport> earlierBreakdowns) {
        try {
            List<Object> values = runtime.loadWorld(from.world());
            engine.importState(from.engine(), values);
            repairer.resumeFrom(from.repair());
            hooks.resumeFrom(from.eventsRemaining());
            turns.skip(from.turnsTaken());
            runtime.resumeBudget(from.budget().used());
        } catch (WorldNotKept | IllegalArgumentException | IndexOutOfBoundsException e) {
            throw new SnapshotException("the snapshot could not be restored: " + e.getMessage());
        }
        report.executed.addAll(from.executed());
        report.scriptErrors.addAll(from.scriptErrors());
        earlierBreakdowns.addAll(from.breakdowns());
    }
}
