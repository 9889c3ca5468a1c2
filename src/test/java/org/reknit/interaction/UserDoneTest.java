package org.reknit.interaction;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.reknit.api.RunOptions;
import org.reknit.engine.Node;
import org.reknit.api.RunReport;
import org.reknit.api.Session;
import org.reknit.model.load.ModelLoader;
import org.reknit.repair.RunOutcome;
import org.reknit.scenario.ScenarioParser;

/**
 * The user's {@code done} (docs/INTERACTION.md, "The user's done"): as in CETask it reports the act and runs
 * no script, so the host keeps the world; a task whose script simulates the person's act
 * ({@code Task@simulated=true}) runs it, in a dialogue and in a scenario's turns alike.
 */
class UserDoneTest {
    private static final Path ERRAND = Path.of("models/errand.xml");

    private static Node repairedUnlock(Interaction i) {
        i.task("Deliver", Map.of("door", new Interaction.Js("world.door")));
        i.yes();
        Reply.Advice.UserShouldDo please = assertInstanceOf(Reply.Advice.UserShouldDo.class, i.next().advice().orElseThrow());
        assertEquals("Unlock", please.task().taskId());
        return please.task();
    }

    @Test
    void theUsersDoneOfASimulatedTaskRunsItsScript() {
        try (Interaction i = Interaction.open(new ModelLoader().load(List.of(ERRAND)), InteractionOptions.sandboxed())) {
            Node unlock = repairedUnlock(i);
            Turn done = i.done(null, Map.of());
            assertEquals(Turn.Kind.DONE, done.kind());
            assertEquals(Boolean.FALSE, i.runtime().toJava(i.eval("world.door.locked")), "the script ran");
            assertTrue(i.tree().isDone(unlock), i.status());
            assertEquals("Open", assertInstanceOf(Reply.Advice.ProposeExecute.class, done.advice().orElseThrow()).task().taskId());
        }
    }

    @Test
    void withoutTheFlagDoneRunsNoScriptSoTheHostReportsTheWorld() throws IOException {
        // The same model without errand.properties: CETask's done, which leaves the world to the host.
        String xml = Files.readString(ERRAND);
        try (Interaction i = Interaction.open(new ModelLoader().loadString("errand.xml", xml), InteractionOptions.sandboxed())) {
            Node unlock = repairedUnlock(i);
            Turn done = i.done(null, Map.of());
            assertEquals(Boolean.TRUE, i.runtime().toJava(i.eval("world.door.locked")), "no script ran");
            assertTrue(done.replies().get(0) instanceof Reply.Failed, done.replies().toString());
            // Its postcondition read a world nobody updated: repaired by asking the person again.
            Reply.Repaired again = (Reply.Repaired) done.replies().get(1);
            assertEquals(List.of("unlock(door)"), again.plan());
            assertEquals(2, unlock.children().get(0).repairNumber(), i.status());
            assertEquals("Unlock", assertInstanceOf(Reply.Advice.UserShouldDo.class, i.next().advice().orElseThrow()).task().taskId());
        }
        try (Interaction i = Interaction.open(new ModelLoader().loadString("errand.xml", xml), InteractionOptions.sandboxed())) {
            repairedUnlock(i);
            i.eval("world.door.locked = false"); // the host observed the person unlock
            Turn next = i.next();
            assertEquals("Open", assertInstanceOf(Reply.Advice.ProposeExecute.class, next.advice().orElseThrow()).task().taskId(),
                    next.replies() + "\n" + i.status());
        }
    }

    @Test
    void aScenarioTurnDoesTheRepairsUserStepAndTheRunSucceeds() {
        var loaded = new ModelLoader().load(List.of(ERRAND));
        var scenario = ScenarioParser.parse(Path.of("models/errand.scenario.json"));
        try (Session s = Session.open(loaded, scenario, RunOptions.defaults())) {
            RunReport r = s.run();
            assertEquals(RunOutcome.SUCCEEDED, r.outcome(), r.reason());
            assertEquals(List.of("Fetch", "Open", "Enter", "Drop"), r.executed(), "the person unlocked; the robot did the rest");
        }
        try (Session s = Session.open(loaded, scenario.withoutTurns(), RunOptions.defaults())) {
            RunReport r = s.run();
            assertEquals(RunOutcome.WAITING, r.outcome(), r.reason());
            assertTrue(r.reason().contains("Unlock"), r.reason());
        }
    }
}
