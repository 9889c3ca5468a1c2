package org.reknit.engine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.reknit.model.Condition;
import org.reknit.script.ScriptPolicy;
import org.reknit.script.Truth;

class DoorEngineTest {
    private static final Map<String, String> INPUTS = Map.of("item", "world.box", "door", "world.door1");

    private static EngineFixture door() {
        return EngineFixture.ofFiles(ScriptPolicy.sandboxed(), Path.of("models/door.xml"));
    }

    @Test
    void undisturbedDoorRunSucceeds() {
        try (EngineFixture f = door()) {
            f.start("Transport", INPUTS);
            StepResult r = f.run();
            assertEquals(new StepResult.Finished(true), r, () -> TreePrinter.print(f.engine.goal()));
            assertEquals(List.of("Pickup", "Unlock", "Open", "Walkthrough", "Putdown"), f.executedTasks());
            assertEquals(NodeStatus.SUCCEEDED, f.engine.goal().status());
        }
    }

    @Test
    void theWindBreaksWalkthroughsPrecondition() {
        try (EngineFixture f = door()) {
            f.engine.setHooks(new EngineHooks() {
                @Override
                public boolean before(Node node) {
                    if (!node.taskId().equals("Walkthrough")) return false;
                    f.runtime.runGlobal("world.door1.open = false; world.door1.locked = true;", "wind");
                    return true;
                }
            });
            f.start("Transport", INPUTS);
            StepResult r = f.run();
            StepResult.BrokeDown b = assertInstanceOf(StepResult.BrokeDown.class, r);
            assertEquals(BreakdownKind.PRECONDITION, b.breakdown().kind());
            assertEquals("Transport/navigate/walkthrough", b.breakdown().node().path());
            assertEquals(Truth.FALSE, b.breakdown().node().evaluated(Condition.Kind.PRECONDITION));
            assertEquals(List.of("Pickup", "Unlock", "Open"), f.executedTasks());
            String tree = TreePrinter.print(f.engine.goal());
            org.junit.jupiter.api.Assertions.assertTrue(tree.contains("walkthrough: Walkthrough            inapplicable pre F"), tree);
        }
    }
}
