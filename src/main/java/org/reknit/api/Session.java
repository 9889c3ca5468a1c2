package org.reknit.api;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.reknit.engine.Engine;
import org.reknit.engine.Node;
import org.reknit.engine.TreePrinter;
import org.reknit.model.Script;
import org.reknit.model.TaskClass;
import org.reknit.model.load.LoadResult;
import org.reknit.repair.RepairAttempt;
import org.reknit.repair.RepairOptions;
import org.reknit.repair.Repairer;
import org.reknit.repair.RunLoop;
import org.reknit.repair.RunOutcome;
import org.reknit.engine.EngineEvents;
import org.reknit.script.GraalScriptRuntime;
import org.reknit.script.RunBudget;
import org.reknit.script.RunBudgetSpent;
import org.reknit.script.ScriptFailure;
import org.reknit.script.ScriptPolicy;
import org.reknit.script.OneThreadAtATime;
import org.reknit.script.ScriptRuntimeClosed;
import org.reknit.symbolic.Planner;
import org.reknit.symbolic.PrologStripsPlanner;
import org.reknit.trace.EventListener;
import org.reknit.trace.EventStream;
import org.reknit.scenario.Scenario;
import org.reknit.scenario.ScenarioParser;
import org.reknit.scenario.ScenarioSuggestions;
import org.reknit.scenario.RepairSettings;

/**
 * One run of a goal on loaded models: the embedding API. Open it, subscribe to {@link #events()} if you want
 * the trace, then {@link #run()} (autonomously, repairing breakdowns) or drive {@link #engine()} yourself.
 * <pre>
 *   try (Session s = Session.open(loaded, ScenarioParser.parse(path), RunOptions.defaults())) {
 *       RunReport report = s.run();
 *   }
 * </pre>
 * <p>Threads: a session is confined to one thread at a time. Any thread may use it, one after another, but
 * while one thread is inside {@link #run()} (or inside a script call through {@link #engine()}) a second
 * thread's call throws {@link OneThreadAtATime.UsedFromTwoThreads} at once, and the session stays usable by
 * the first. Only {@link #close()} may come from another thread at any time (it stops a running script). For
 * parallel work open one session per thread: sessions share the JVM's JavaScript engine and the loaded models,
 * and nothing else.
 */
public final class Session implements AutoCloseable {
    private final LoadResult models;
    private final Scenario scenario;
    private final GraalScriptRuntime runtime;
    private final EventStream events = new EventStream();
    private final ReportBuilder report;
    private final Engine engine;
    private final Repairer repairer;
    private final long loadMicros;
    private final ScenarioHooks hooks;
    private final UserTurns turns;
    /** Breakdowns of the run before the snapshot this session was restored from; the repairer has the rest. */
    private final List<RunReport.BreakdownReport> earlierBreakdowns = new ArrayList<>();
    private long stepsTaken;
    /** The scenario as this session runs it (repair settings the options override included), for a snapshot. */
    private final Scenario asRun;
    /** The run's budget, for a snapshot (a resumed run from the command line takes it up). */
    private final RunBudget budget;
    private Node goal;

    private Session(LoadResult models, Scenario scenario, RunOptions options, Planner planner, SessionSnapshot from) {
        long start = System.nanoTime();
        this.models = models;
        this.scenario = scenario;
        this.asRun = options.repairOverride() == null ? scenario : scenario.withRepair(options.repairOverride());
        this.budget = options.budget();
        // A restored session can be snapshot again, whatever the options say.
        ScriptPolicy policy = new ScriptPolicy(trusted(scenario, options), options.scriptTimeout(), options.budget(),
                options.snapshots() || from != null);
        this.runtime = options.scriptOutput() == null ? new GraalScriptRuntime(policy)
                : new GraalScriptRuntime(policy, options.scriptOutput());
        this.report = new ReportBuilder(events);
        try {
            this.engine = new Engine(models.modelSet(), runtime, events, options.engine());
            runInitScripts();
            runtime.rememberInitWorld();
            this.repairer = new Repairer(engine, planner, repairOptions(scenario, options));
            this.hooks = new ScenarioHooks(scenario, runtime, events);
            engine.setHooks(hooks);
            this.turns = new UserTurns(engine, scenario.turns());
            if (from == null) start();
            else SessionRestore.into(from, engine, runtime, repairer, hooks, turns, report, earlierBreakdowns);
            if (from != null) {
                goal = engine.goal();
                stepsTaken = from.stepsTaken();
            }
        } catch (ScriptFailure f) {
            if (from != null) {
                runtime.close();
                throw new SnapshotException("the snapshot could not be restored: " + f.describe());
            }
            // An init script left a value behind (a getter, a Proxy, a frozen object) that setting up the goal touched.
            runtime.close();
            throw new RunSetupException(scenario.goalLocation() + ": the goal could not be started: " + f.describe());
        } catch (RunBudgetSpent b) {
            runtime.close();
            throw new RunSetupException(scenario.goalLocation() + ": the goal could not be started: " + b.getMessage());
        } catch (RuntimeException e) {
            runtime.close();
            throw e;
        }
        this.loadMicros = (System.nanoTime() - start) / 1000;
    }

    /**
     * Opens a run with tuProlog's STRIPS planner.
     *
     * @param models   models loaded without errors
     * @param scenario the goal, inputs, world events and repair settings
     * @param options  trust, time budget and repair overrides
     * @return a session whose goal is started and not yet run
     * @throws RunSetupException with a located message if the goal is unknown or an input or init script fails
     */
    public static Session open(LoadResult models, Scenario scenario, RunOptions options) {
        return open(models, scenario, options, new PrologStripsPlanner());
    }

    /**
     * As {@link #open(LoadResult, Scenario, RunOptions)}, with a planner of your choice (it is not closed).
     *
     * @param models   models loaded without errors
     * @param scenario the goal, inputs, world events and repair settings
     * @param options  trust, time budget and repair overrides
     * @param planner  the planner repair calls
     * @return a session whose goal is started and not yet run
     * @throws RunSetupException with a located message if the goal is unknown or an input or init script fails
     */
    public static Session open(LoadResult models, Scenario scenario, RunOptions options, Planner planner) {
        if (!models.ok()) throw new RunSetupException("the models have errors: " + models.errors().get(0));
        return new Session(models, scenario, options, planner, null);
    }

    /**
     * Goes on from a snapshot in a fresh session, in this JVM or another (docs/SESSIONS.md, "Snapshot and
     * restore"): the init scripts run again (they make the world's constructors and functions), then the world,
     * the tree, the repair bookkeeping and the scenario's progress are those of the snapshot. No grounding script,
     * input or scenario event runs again; {@link #run()} goes on as the snapshot session would have.
     *
     * @param models   the models the snapshot belongs to, loaded without errors
     * @param snapshot what {@link #snapshot()} gave
     * @param options  trust, time budget and repair overrides (only the person running decides trust, as ever)
     * @return a session at the snapshot's point
     * @throws SnapshotException when the models are not those of the snapshot (each file's digest), or the snapshot
     *                           names what the models or their init scripts no longer make
     */
    public static Session restore(LoadResult models, SessionSnapshot snapshot, RunOptions options) {
        return restore(models, snapshot, options, new PrologStripsPlanner());
    }

    /**
     * As {@link #restore(LoadResult, SessionSnapshot, RunOptions)}, with a planner of your choice (it is not closed).
     *
     * @param models   the models the snapshot belongs to, loaded without errors
     * @param snapshot what {@link #snapshot()} gave
     * @param options  trust, time budget and repair overrides
     * @param planner  the planner repair calls
     * @return a session at the snapshot's point
     * @throws SnapshotException when the models are not those of the snapshot, or the snapshot cannot be restored
     */
    public static Session restore(LoadResult models, SessionSnapshot snapshot, RunOptions options, Planner planner) {
        if (!models.ok()) throw new RunSetupException("the models have errors: " + models.errors().get(0));
        SessionRestore.checkModels(models, snapshot);
        return new Session(models, snapshot.scenario(), options, planner, snapshot);
    }

    /**
     * The whole state of this session between two steps (docs/SESSIONS.md, "Snapshot and restore"): the tree, the
     * JavaScript world, repair bookkeeping, the scenario's progress and the report so far. Take it when the session
     * is not running (after {@link #runSteps}, or before {@link #run()}).
     *
     * @return the snapshot; write it with {@link SessionSnapshot#write}
     * @throws SnapshotException naming the path to a value a snapshot cannot keep (a function made at run time, a
     *                           getter, a Java object under trust, ...)
     * @throws IllegalStateException when the session was opened without {@link RunOptions#withSnapshots snapshots}
     */
    public SessionSnapshot snapshot() {
        if (!runtime.keepsWorld()) {
            throw new IllegalStateException("this session was opened without snapshots: open it with "
                    + "RunOptions.withSnapshots(true) to snapshot it (docs/SESSIONS.md)");
        }
        boolean entered = runtime.confinement().enter();
        try {
            return SessionRestore.snapshot(models, asRun, engine, runtime, repairer, hooks.remaining(), turns.taken(),
                    stepsTaken, report, allBreakdowns(), budget);
        } finally {
            runtime.confinement().leave(entered);
        }
    }

    private List<RunReport.BreakdownReport> allBreakdowns() {
        List<RunReport.BreakdownReport> all = new ArrayList<>(earlierBreakdowns);
        all.addAll(ReportBuilder.breakdowns(repairer.attempts()));
        return all;
    }

    /**
     * Trust comes only from the person running Reknit ({@link RunOptions#trustScripts()}); a scenario can only
     * narrow it ({@code "trustScripts": false}). A scenario's {@code true} is not enough on its own.
     */
    static boolean trusted(Scenario scenario, RunOptions options) {
        return options.trustScripts() && !Boolean.FALSE.equals(scenario.trustScripts());
    }

    /**
     * The warning to show when a scenario asks for trusted scripts that the options do not grant, or null.
     * The scripts then stay sandboxed; a model that needs Java fails with a message naming --trust-scripts.
     *
     * @param scenario the scenario, which may ask for trusted scripts
     * @param options  the options, which alone can grant trust
     * @return the warning, or null when there is nothing to warn about
     */
    public static String trustWarning(Scenario scenario, RunOptions options) {
        if (!Boolean.TRUE.equals(scenario.trustScripts()) || options.trustScripts()) return null;
        return scenario.fileName() + ": \"trustScripts\": true is ignored: only the person running Reknit can lift "
                + "the sandbox (--trust-scripts, or RunOptions.trustScripts); the scripts stay sandboxed";
    }

    private static RepairOptions repairOptions(Scenario scenario, RunOptions options) {
        RepairSettings s = options.repairOverride() != null ? options.repairOverride() : scenario.repair();
        return new RepairOptions(s.enabled(), s.maxRepairs(), s.maxDepth(), RepairOptions.defaults().expansionDepth(),
                s.plannerBounds(), options.solveEveryCandidate());
    }

    private void runInitScripts() {
        // The engine's list, not the models': it stands in for Disco's built-in model's Java-only init script.
        for (Script s : engine.initScripts()) {
            try {
                runtime.runGlobal(s.text(), s.location() + ": init script");
            } catch (ScriptFailure f) {
                boolean sandbox = f.reason() == ScriptFailure.Reason.DENIED || f.getMessage().contains("sandbox");
                String hint = sandbox && !f.getMessage().contains("--trust-scripts")
                        ? " (scripts that need Java run only with --trust-scripts)" : "";
                throw new RunSetupException(s.location() + ": the init script failed: " + f.getMessage() + hint);
            }
        }
    }

    private void start() {
        TaskClass task = models.modelSet().findByName(scenario.goal());
        if (task == null) {
            List<String> ids = new ArrayList<>();
            for (TaskClass t : models.modelSet().tasks()) ids.add(t.id());
            throw new RunSetupException(scenario.goalLocation() + ": the goal names no task of the model: \""
                    + scenario.goal() + "\"" + ScenarioSuggestions.didYouMean(scenario.goal(), ids));
        }
        Map<String, Object> inputs = new LinkedHashMap<>();
        for (Map.Entry<String, String> e : scenario.inputs().entrySet()) {
            if (task.slot(e.getKey()) == null) {
                throw new RunSetupException(scenario.inputLocation(e.getKey()) + ": " + task.id() + " has no slot \""
                        + e.getKey() + "\"");
            }
            try {
                inputs.put(e.getKey(), runtime.evalGlobal(e.getValue(), scenario.inputLocation(e.getKey()) + ": input " + e.getKey()));
            } catch (ScriptFailure f) {
                throw new RunSetupException(scenario.inputLocation(e.getKey()) + ": the input \"" + e.getKey()
                        + "\" could not be evaluated: " + f.getMessage());
            }
        }
        goal = engine.start(task, inputs);
    }

    /** {@return the reactive engine, to step it yourself or to change the tree between steps} */
    public Engine engine() { return engine; }

    /** {@return the run's one event stream: engine, world and repair events in order} */
    public EventStream events() { return events; }

    /** {@return the repairer that mends breakdowns} */
    public Repairer repairer() { return repairer; }

    /** {@return every repair attempt so far, in order} */
    public List<RepairAttempt> repairs() { return repairer.attempts(); }

    /**
     * Adds a listener to the run's event stream.
     *
     * @param listener called with every event of the run, in order
     */
    public void subscribe(EventListener listener) { events.subscribe(listener); }

    /**
     * Runs the goal to its end: succeeded, failed, or unrepaired at a breakdown repair could not mend. A run
     * whose budget ({@link RunOptions#budget()}) is spent ends failed, its report saying which budget; a
     * script value the engine could not read or write (a getter that throws, a Proxy, a frozen {@code $this})
     * ends it failed with that script error. {@link #close()} from another thread makes it throw
     * {@link SessionClosedException}.
     *
     * @return the report of the run
     */
    public RunReport run() {
        return runSteps(Integer.MAX_VALUE).orElseThrow();
    }

    /**
     * Runs as {@link #run()} does, but at most {@code maxSteps} engine steps: a point to take a {@link #snapshot()}
     * at. A later {@code run} or {@code runSteps} goes on exactly as an uninterrupted run would (a breakdown the
     * last step found is repaired before it stops).
     *
     * @param maxSteps how many engine steps this call may take
     * @return the report when the run ended, empty when it stopped at the bound
     */
    public java.util.Optional<RunReport> runSteps(int maxSteps) {
        boolean entered = runtime.confinement().enter();
        try {
            return java.util.Optional.ofNullable(runOnOneThread(maxSteps));
        } finally {
            runtime.confinement().leave(entered);
        }
    }

    /** {@return the engine steps this session took, over every run (and before the snapshot it was restored from)} */
    public long stepsTaken() {
        return stepsTaken;
    }

    /** The report, or null when the run paused at {@code maxSteps}. */
    private RunReport runOnOneThread(int maxSteps) {
        long start = System.nanoTime();
        runtime.startRunClock();
        RunLoop.End end;
        RunBudget.Kind stoppedBy = null;
        RunLoop loop = new RunLoop(engine, repairer);
        int left = maxSteps;
        try {
            end = loop.run(left);
            left -= loop.lastSteps();
            stepsTaken += loop.lastSteps();
            // A dialogue model waits for its user: the scenario's turns stand in for them, one at each wait.
            while (end.outcome() == RunOutcome.WAITING && turns.hasMore() && turns.take(end.awaiting())) {
                end = loop.run(left);
                left -= loop.lastSteps();
                stepsTaken += loop.lastSteps();
            }
            if (end.outcome() == RunOutcome.PAUSED) return null;
        } catch (RunBudgetSpent b) {
            end = new RunLoop.End(RunOutcome.FAILED, "stopped: " + b.getMessage());
            stoppedBy = b.kind();
        } catch (ScriptFailure f) {
            events.emit(new EngineEvents.ScriptError(goal.ref(), f.origin(), f.getMessage()));
            end = new RunLoop.End(RunOutcome.FAILED, "stopped by a script error: " + f.describe());
        } catch (ScriptRuntimeClosed c) {
            throw new SessionClosedException();
        } finally {
            runtime.stopRunClock();
        }
        long runMicros = (System.nanoTime() - start) / 1000;
        String modelName = models.models().isEmpty() ? null : models.models().get(models.models().size() - 1).file();
        return new RunReport(modelName, scenario.fileName(), goal.taskId(), end.outcome(), end.reason(), report.executed,
                allBreakdowns(), report.scriptErrors, ReportBuilder.tree(goal),
                new RunReport.Timing(loadMicros, runMicros), stoppedBy);
    }

    /** {@return the live tree as text, as the command line prints it} */
    public String tree() {
        return TreePrinter.print(goal);
    }

    @Override
    public void close() {
        runtime.close();
    }
}
