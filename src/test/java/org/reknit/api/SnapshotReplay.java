package org.reknit.api;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.function.Supplier;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.reknit.model.load.LoadResult;
import org.reknit.scenario.Scenario;

/**
 * The snapshot property (issue 13): for every step k of a run, running k steps, taking a snapshot, restoring
 * it in a fresh session and finishing there gives the report of the uninterrupted run. The report is compared
 * as the JSON of the contract without its times (load, run, planner microseconds), which no two runs share.
 */
public final class SnapshotReplay {
    private static final ObjectMapper JSON = new ObjectMapper();

    private SnapshotReplay() { }

    /** The report's JSON without the times. */
    public static JsonNode comparable(RunReport report) {
        ObjectNode tree = JSON.valueToTree(report);
        tree.remove("timing");
        for (JsonNode b : tree.path("breakdowns")) {
            ObjectNode planner = (ObjectNode) b.get("planner");
            planner.put("micros", 0);
            for (JsonNode call : planner.path("perCall")) ((ObjectNode) call).put("micros", 0);
        }
        return tree;
    }

    /** The model's world as JSON text when it is plain data (else null): what the grounding scripts did to it. */
    static String worldText(Session s) {
        try {
            Object text = s.engine().runtime().evalGlobal(
                    "typeof world === 'undefined' ? 'none' : JSON.stringify(world)", "world text");
            return String.valueOf(s.engine().runtime().toJava(text));
        } catch (RuntimeException e) {
            return null;
        }
    }

    /**
     * Runs the property for one model and scenario and returns the number of steps checked.
     *
     * @param models   loaded models
     * @param scenario the scenario
     * @param options  run options
     * @param name     for messages
     * @param every    check every {@code every}-th step only (1: all)
     * @return the engine steps of the uninterrupted run
     */
    public static long check(Supplier<LoadResult> models, Scenario scenario, RunOptions options, String name, int every) {
        JsonNode expected;
        String expectedWorld;
        long steps;
        try (Session whole = Session.open(models.get(), scenario, options)) {
            expected = comparable(whole.run());
            expectedWorld = worldText(whole);
            steps = whole.stepsTaken();
        }
        for (int k = 0; k < steps; k += every) {
            SessionSnapshot snapshot;
            try (Session first = Session.open(models.get(), scenario, options.withSnapshots(true))) {
                assertTrue(first.runSteps(k).isEmpty(), name + ": the run ended before step " + k + " of " + steps);
                assertEquals(k, first.stepsTaken(), name);
                snapshot = SessionSnapshot.parse(name + "@" + k, first.snapshot().toJson());
            }
            try (Session rest = Session.restore(models.get(), snapshot, options)) {
                RunReport report = rest.run();
                assertEquals(expected, comparable(report), name + ": restored after step " + k + " of " + steps);
                assertEquals(expectedWorld, worldText(rest), name + ": the world after a restore at step " + k);
                assertEquals(steps, rest.stepsTaken(), name + ": steps after a restore at step " + k);
            }
        }
        return steps;
    }
}
