package org.reknit.api;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.reknit.model.load.LoadResult;
import org.reknit.model.load.ModelLoader;
import org.reknit.repair.RunOutcome;
import org.reknit.scenario.Scenario;
import org.reknit.scenario.ScenarioParser;
import org.reknit.script.GraalScriptRuntime;

/**
 * Snapshots are asked for when a session is opened ({@link RunOptions#withSnapshots}): without them the runtime
 * captures and walks nothing for a snapshot, and {@link Session#snapshot()} says how to ask; a restored session
 * has them, so that it can be snapshot again.
 */
class SnapshotsAskedForTest {
    private static final Path DOOR = Path.of("models/door.xml");
    private static final Path SCENARIO = Path.of("models/door-nested.scenario.json");

    private static LoadResult door() {
        return new ModelLoader().load(DOOR);
    }

    private static boolean keepsWorld(Session s) {
        return ((GraalScriptRuntime) s.engine().runtime()).keepsWorld();
    }

    @Test
    void aSessionOpenedWithoutSnapshotsSaysHowToAskForThem() {
        try (Session s = Session.open(door(), ScenarioParser.parse(SCENARIO), RunOptions.defaults())) {
            assertFalse(keepsWorld(s), "the defaults keep no world");
            IllegalStateException e = assertThrows(IllegalStateException.class, s::snapshot);
            assertTrue(e.getMessage().contains("RunOptions.withSnapshots(true)"), e.getMessage());
            RunReport report = s.run();
            assertEquals(RunOutcome.SUCCEEDED, report.outcome(), "the session is still usable: " + report.reason());
        }
    }

    @Test
    void aRestoredSessionCanBeSnapshotAgainWhateverItsOptions() {
        Scenario scenario = ScenarioParser.parse(SCENARIO);
        SessionSnapshot first;
        try (Session s = Session.open(door(), scenario, RunOptions.defaults().withSnapshots(true))) {
            assertTrue(keepsWorld(s));
            assertTrue(s.runSteps(3).isEmpty(), "the run goes on");
            first = s.snapshot();
        }
        try (Session r = Session.restore(door(), first, RunOptions.defaults())) {
            assertTrue(keepsWorld(r));
            assertEquals(first.stepsTaken(), r.snapshot().stepsTaken());
        }
    }
}
