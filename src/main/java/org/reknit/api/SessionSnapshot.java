package org.reknit.api;

import java.nio.file.Path;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;

import org.reknit.engine.EngineState;
import org.reknit.engine.SnapshotFile;
import org.reknit.model.load.ModelDigest;
import org.reknit.repair.Repairer;
import org.reknit.scenario.Scenario;
import org.reknit.script.RunBudget;

/**
 * The whole state of a {@link Session} between two steps, as JSON (docs/SESSIONS.md, "Snapshot and restore"):
 * the models it belongs to (each named by the SHA-256 of its text), the scenario, the task tree, the JavaScript
 * world, the repair bookkeeping, the scenario's progress and what the report has gathered so far.
 * {@link Session#restore} goes on from it in a fresh session, in this JVM or another, without running a grounding
 * script or a scenario event again.
 *
 * @param format          always {@link #FORMAT}, so that another JSON file is refused at once
 * @param version         the format's version ({@link #VERSION}); another is refused
 * @param models          the models, in load order, with their digests
 * @param scenario        the scenario the session runs (its goal, inputs, events, turns, repair settings)
 * @param engine          the task tree and the engine's counters
 * @param world           the JavaScript world: the model's globals, the nodes' {@code $this} objects and the
 *                        objects they share, as a table
 * @param repair          repair attempts and repairs made
 * @param eventsRemaining how often each scenario event may still fire, in the scenario's order
 * @param turnsTaken      how many of the scenario's user turns were taken
 * @param stepsTaken      engine steps the session took (through every run and resume)
 * @param executed        the report's primitives so far
 * @param scriptErrors    the report's script errors so far
 * @param breakdowns      the report's breakdowns so far
 * @param budget          the run's budget and what it spent of it (wall time in its calls, script time); null in a
 *                        snapshot written before budgets were kept, read as the defaults with nothing spent
 */
public record SessionSnapshot(String format, int version, List<ModelDigest> models, Scenario scenario,
                              EngineState engine, JsonNode world, Repairer.Progress repair,
                              List<Integer> eventsRemaining, int turnsTaken, long stepsTaken, List<String> executed,
                              List<String> scriptErrors, List<RunReport.BreakdownReport> breakdowns,
                              Budget budget) {
    /** The value of {@code format}. */
    public static final String FORMAT = "reknit-session-snapshot";
    /** The version this Reknit writes and reads; raised when a field is removed or changes meaning. */
    public static final int VERSION = 1;

    /**
     * Copies the lists, so that a snapshot does not change after it is made.
     *
     * @param format          {@link #FORMAT}
     * @param version         {@link #VERSION}
     * @param models          the models, in load order, with their digests
     * @param scenario        the scenario as the session ran it
     * @param engine          the task tree and the engine's counters
     * @param world           the JavaScript world as a table of objects
     * @param repair          repair attempts and repairs made
     * @param eventsRemaining how often each scenario event may still fire
     * @param turnsTaken      how many user turns were taken
     * @param stepsTaken      engine steps taken
     * @param executed        the report's primitives so far
     * @param scriptErrors    the report's script errors so far
     * @param breakdowns      the report's breakdowns so far
     * @param budget          the run's budget and what it spent, null for the defaults and nothing spent
     */
    public SessionSnapshot {
        budget = budget == null ? Budget.of(RunBudget.defaults(), RunBudget.Used.NONE) : budget;
        models = List.copyOf(models);
        eventsRemaining = List.copyOf(eventsRemaining);
        executed = List.copyOf(executed);
        scriptErrors = List.copyOf(scriptErrors);
        breakdowns = List.copyOf(breakdowns);
    }

    /**
     * The run's budget as the session ran it (its limits, 0 for off) and what it had spent, in milliseconds: a
     * restored run goes on with the rest (docs/SESSIONS.md, "Budgets across a restore").
     *
     * @param wallLimitMillis   the wall-time budget
     * @param scriptLimitMillis the script-time budget
     * @param wallUsedMillis    wall time spent inside the run's calls
     * @param scriptUsedMillis  time scripts ran
     * @param scriptCallMillis  the time bound of one script call the run had; null in a snapshot written before it was
     *                          kept (a resumed run then has the default)
     */
    public record Budget(long wallLimitMillis, long scriptLimitMillis, long wallUsedMillis, long scriptUsedMillis,
                         Long scriptCallMillis) {
        /**
         * A budget without the bound of one call (the default then applies).
         *
         * @param wallLimitMillis   the wall-time budget
         * @param scriptLimitMillis the script-time budget
         * @param wallUsedMillis    wall time spent inside the run's calls
         * @param scriptUsedMillis  time scripts ran
         */
        public Budget(long wallLimitMillis, long scriptLimitMillis, long wallUsedMillis, long scriptUsedMillis) {
            this(wallLimitMillis, scriptLimitMillis, wallUsedMillis, scriptUsedMillis, null);
        }

        /**
         * A budget and what was spent of it.
         *
         * @param limits the run's budget
         * @param used   what it spent
         * @return the two together
         */
        public static Budget of(RunBudget limits, RunBudget.Used used) {
            return new Budget(limits.wall().toMillis(), limits.scripts().toMillis(), used.wallMillis(), used.scriptMillis());
        }

        /**
         * A budget, what was spent of it, and the bound of one script call.
         *
         * @param limits  the run's budget
         * @param used    what it spent
         * @param perCall the time bound of one script call, null or zero for none
         * @return the three together
         */
        public static Budget of(RunBudget limits, RunBudget.Used used, java.time.Duration perCall) {
            Long call = perCall == null || perCall.isZero() || perCall.isNegative() ? null : perCall.toMillis();
            return new Budget(limits.wall().toMillis(), limits.scripts().toMillis(), used.wallMillis(), used.scriptMillis(), call);
        }

        /** {@return the limits, as the options of a resumed run take them} */
        public RunBudget limits() {
            return new RunBudget(java.time.Duration.ofMillis(wallLimitMillis), java.time.Duration.ofMillis(scriptLimitMillis));
        }

        /** {@return what was spent} */
        public RunBudget.Used used() {
            return new RunBudget.Used(wallUsedMillis, scriptUsedMillis);
        }
    }

    /** {@return the snapshot as JSON text} */
    public String toJson() {
        return SnapshotFile.toJson(this);
    }

    /**
     * Writes the snapshot to a file, whole or not at all (a temporary file beside it is moved into place).
     *
     * @param file where to write
     * @throws SnapshotException when it cannot be written
     */
    public void write(Path file) {
        SnapshotFile.write(file, toJson(), SnapshotException::new);
    }

    /**
     * Reads a snapshot file.
     *
     * @param file the file {@link #write} wrote
     * @return the snapshot
     * @throws SnapshotException naming the file (and line) when it is missing or not a snapshot of this version
     */
    public static SessionSnapshot read(Path file) {
        return parse(file.toString(), SnapshotFile.read(file, SnapshotException::new));
    }

    /**
     * Reads a snapshot from its JSON text.
     *
     * @param name the file name for messages
     * @param json what {@link #toJson()} gave
     * @return the snapshot
     * @throws SnapshotException naming the file (and line) when the text is not a snapshot of this version
     */
    public static SessionSnapshot parse(String name, String json) {
        SessionSnapshot s = SnapshotFile.parse(name, json, FORMAT, VERSION, SessionSnapshot.class, SnapshotException::new);
        if (s.engine() == null || s.world() == null || s.scenario() == null || s.repair() == null) {
            throw new SnapshotException(name + ": the snapshot is incomplete (engine, world, scenario and repair are needed)");
        }
        return s;
    }
}
