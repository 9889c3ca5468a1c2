package org.reknit.engine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.reknit.script.ScriptPolicy;

/**
 * The engine caches that a node is released (nothing before it blocks it) and where a recipe's unfinished
 * steps begin. Surgery can undo both; these tests make sure a splice is seen although the facts were cached.
 */
class TreeSurgeryCacheTest {
    private static final Map<String, String> INPUTS = Map.of("item", "world.box", "door", "world.door1");

    @Test
    void aPlanSplicedBeforeAReleasedNodeBlocksItAgain() {
        try (EngineFixture f = EngineFixture.ofFiles(ScriptPolicy.sandboxed(), Path.of("models/door.xml"))) {
            f.engine.setHooks(new EngineHooks() {
                @Override
                public boolean before(Node node) {
                    if (!node.taskId().equals("Walkthrough")) return false;
                    f.runtime.runGlobal("world.door1.open = false; world.door1.locked = true;", "wind");
                    return true;
                }
            });
            f.start("Transport", INPUTS);
            StepResult.BrokeDown b = assertInstanceOf(StepResult.BrokeDown.class, f.run());
            Node walk = b.breakdown().node();
            assertFalse(walk.isBlocked(), "cached as released");
            Object door = f.runtime.evalGlobal("world.door1", "door");
            var models = f.loaded.modelSet();
            List<Node> made = f.engine.surgery().insertBefore(walk, List.of(
                    new PlannedStep(models.findById("Unlock"), Map.of("door", door), "unlock(door1)"),
                    new PlannedStep(models.findById("Open"), Map.of("door", door), "open(door1)")), 1, 1);
            assertTrue(walk.isBlocked(), "the splice must be seen despite the cache");
            assertTrue(made.get(1).isBlocked());
            assertFalse(made.get(0).isBlocked());
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            assertEquals(List.of("Pickup", "Unlock", "Open", "Unlock", "Open", "Walkthrough", "Putdown"), f.executedTasks());
        }
    }

    @Test
    void clearingAFailureReopensAStepTheVisitHadSkipped() {
        String model = """
                <taskModel about="urn:test:reopen" xmlns="http://ce.org/cea-2018">
                  <script init="true">var w = { ok: false };</script>
                  <task id="Top">
                    <subtasks id="t">
                      <step name="a" task="A"/>
                      <step name="b" task="B"/>
                    </subtasks>
                  </task>
                  <task id="A"><postcondition>w.ok</postcondition></task>
                  <task id="B"/>
                </taskModel>
                """;
        try (EngineFixture f = EngineFixture.ofXml(model)) {
            f.start("Top");
            StepResult.BrokeDown b = assertInstanceOf(StepResult.BrokeDown.class, f.run());
            Node a = b.breakdown().node();
            assertTrue(f.node("Top/b").isBlocked());
            // A repair that makes A's postcondition true and resumes it (as replaceRest does).
            f.runtime.runGlobal("w.ok = true", "fix");
            f.engine.surgery().replaceRest(a, List.of(new PlannedStep(f.loaded.modelSet().findById("B"), Map.of(), "b")), 1, 1);
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            assertEquals(List.of("A", "B", "B"), f.executedTasks());
        }
    }
}
