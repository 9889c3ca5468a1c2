package org.reknit.api;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.reknit.engine.EngineOptions;
import org.reknit.model.load.LoadResult;
import org.reknit.model.load.ModelLoader;
import org.reknit.repair.RunOutcome;
import org.reknit.scenario.RepairSettings;
import org.reknit.scenario.Scenario;
import org.reknit.scenario.ScenarioParser;
import org.reknit.script.RunBudget;

/**
 * The run's budgets go on across a restore instead of starting afresh (docs/SESSIONS.md, "What a restore
 * carries"): the engine's step bound and maxRepairs (counted in the tree and the repair bookkeeping), the
 * script time and the wall time spent in the run's calls (kept in the snapshot); a pause between calls spends
 * no wall time.
 */
class SnapshotBudgetTest {
    /** Five primitives whose grounding scripts each spin for 500 ms. */
    private static final String SPINNER = """
            <taskModel about="urn:reknit:test:spinner" xmlns="http://ce.org/cea-2018">
              <script init="true">var ticks = { n: 0 };</script>
              <task id="Spin">
                <subtasks id="five">
                  <step name="a" task="Tick"/><step name="b" task="Tick"/><step name="c" task="Tick"/>
                  <step name="d" task="Tick"/><step name="e" task="Tick"/>
                </subtasks>
              </task>
              <task id="Tick">
                <script>var until = Date.now() + 500; while (Date.now() &lt; until) {} ticks.n++;</script>
              </task>
            </taskModel>
            """;
    private static final Scenario SPIN = ScenarioParser.parse("spin.json", "{\"goal\": \"Spin\"}");

    @TempDir
    Path dir;

    private LoadResult spinner() throws IOException {
        Path file = dir.resolve("spinner.xml");
        if (!Files.exists(file)) Files.writeString(file, SPINNER);
        LoadResult r = new ModelLoader().load(file);
        assertTrue(r.ok(), () -> r.errors().toString());
        return r;
    }

    private static RunOptions budget(long wallMillis, long scriptMillis) {
        return RunOptions.defaults().withSnapshots(true).withBudget(new RunBudget(Duration.ofMillis(wallMillis), Duration.ofMillis(scriptMillis)));
    }

    /** The engine steps after which three of the five primitives ran, found without a budget. */
    private long stepsToThreeTicks() throws IOException {
        try (Session s = Session.open(spinner(), SPIN, RunOptions.defaults().withSnapshots(true))) {
            while (s.snapshot().executed().size() < 3) assertTrue(s.runSteps(1).isEmpty(), "the run goes on");
            return s.stepsTaken();
        }
    }

    /** Three of the five primitives run (1.5 s of the budget spent), then the snapshot's JSON. */
    private String afterThreeTicks(RunOptions options) throws IOException {
        long k = stepsToThreeTicks();
        try (Session s = Session.open(spinner(), SPIN, options.withSnapshots(true))) {
            assertTrue(s.runSteps((int) k).isEmpty(), "the run goes on");
            return s.snapshot().toJson();
        }
    }

    private RunReport restoredRun(String json, RunOptions options) throws IOException {
        try (Session s = Session.restore(spinner(), SessionSnapshot.parse("spin@3", json), options)) {
            return s.run();
        }
    }

    /** The same snapshot as if nothing had been spent: what a restore that started afresh would do. */
    private static String withNothingSpent(String json) {
        return json.replaceAll("\"(wall|script)UsedMillis\" : \\d+", "\"$1UsedMillis\" : 0");
    }

    /**
     * Three ticks spent 1.5 s of a 2.4 s budget: after the restore the two ticks left need 1 s more, so the run stops
     * whatever the machine's load adds; a fresh budget would take them with 1.4 s to spare.
     */
    private void spentBeforeCountsAfter(RunOptions options, RunBudget.Kind kind) throws IOException {
        String json = afterThreeTicks(options);
        SessionSnapshot.Budget budget = SessionSnapshot.parse("spin@3", json).budget();
        long used = kind == RunBudget.Kind.SCRIPT_TIME ? budget.scriptUsedMillis() : budget.wallUsedMillis();
        assertTrue(used >= 1_400, json);
        RunReport carried = restoredRun(json, options);
        assertEquals(RunOutcome.FAILED, carried.outcome(), carried.reason());
        assertEquals(kind, carried.stoppedBy());
        assertTrue(carried.executed().size() < 5, carried.executed().toString());
        RunReport afresh = restoredRun(withNothingSpent(json), options);
        assertEquals(RunOutcome.SUCCEEDED, afresh.outcome(), "two more ticks fit in a fresh budget: " + afresh.reason());
    }

    @Test
    void theScriptTimeSpentBeforeTheSnapshotCountsAfterTheRestore() throws IOException {
        spentBeforeCountsAfter(budget(0, 2_400), RunBudget.Kind.SCRIPT_TIME);
    }

    @Test
    void theWallTimeSpentInTheRunBeforeTheSnapshotCountsAfterTheRestore() throws IOException {
        spentBeforeCountsAfter(budget(2_400, 0), RunBudget.Kind.WALL_TIME);
    }

    @Test
    void aPauseBetweenTwoCallsSpendsNoWallTime() throws Exception {
        long k = stepsToThreeTicks();
        try (Session s = Session.open(spinner(), SPIN, budget(60_000, 0))) {
            assertTrue(s.runSteps((int) k).isEmpty());
            long before = s.snapshot().budget().wallUsedMillis();
            assertTrue(before >= 1_400, "three ticks ran in the call: " + before);
            Thread.sleep(1_000);
            assertEquals(before, s.snapshot().budget().wallUsedMillis(), "the pause spent nothing");
            long start = System.nanoTime();
            RunReport r = s.run();
            long call = (System.nanoTime() - start) / 1_000_000;
            assertEquals(RunOutcome.SUCCEEDED, r.outcome(), r.reason());
            long after = s.snapshot().budget().wallUsedMillis();
            assertTrue(after - before <= call + 1 && after - before >= 900, "only the second call counted (ms, each figure rounded down): "
                    + (after - before) + " of " + call);
        }
    }

    @Test
    void theStepBoundAndMaxRepairsGoOnFromTheSnapshot() {
        Scenario door = ScenarioParser.parse(Path.of("models/door-nested.scenario.json"));
        RunOptions fewSteps = new RunOptions(false, RunOptions.defaults().scriptTimeout(), null,
                new EngineOptions(null, null, 6, 10), false);
        try (Session whole = Session.open(new ModelLoader().load(Path.of("models/door.xml")), door, fewSteps)) {
            RunReport r = whole.run();
            assertTrue(r.reason() != null && r.reason().contains("stopped after 6 engine steps"), r.reason());
        }
        SnapshotReplay.check(() -> new ModelLoader().load(Path.of("models/door.xml")), door, fewSteps, "door, 6 steps", 1);

        RunOptions oneRepair = RunOptions.defaults().withRepair(new RepairSettings(true, 1, 3, 8, 20_000, 2_000));
        try (Session whole = Session.open(new ModelLoader().load(Path.of("models/door.xml")), door, oneRepair)) {
            RunReport r = whole.run();
            assertEquals(RunOutcome.UNREPAIRED, r.outcome(), "door-nested needs two repairs: " + r.reason());
        }
        SnapshotReplay.check(() -> new ModelLoader().load(Path.of("models/door.xml")), door, oneRepair, "door, 1 repair", 1);
    }
}
