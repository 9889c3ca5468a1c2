package org.reknit.engine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Test;

/**
 * The walk takes up where the last step left it (Engine#resumeInto) only while nothing changed; a host that
 * waits, changes slots or the world between steps and steps again must get the same answer as a fresh walk.
 */
class EngineResumeTest {
    /** Two started plans above the steps, so the walk has frames that pass through. */
    private static final String MODEL = """
            <taskModel about="urn:test:resume" xmlns="http://www.cs.wpi.edu/~rich/cetask/cea-2018-ext">
              <script init="true">var log = [];</script>
              <task id="Top">
                <subtasks id="top"><step name="sub" task="Sub"/><step name="last" task="Last"/></subtasks>
              </task>
              <task id="Sub">
                <subtasks id="sub"><step name="a" task="A"/><step name="c" task="C"/><step name="b" task="B"/></subtasks>
              </task>
              <task id="A"><script>log.push('A');</script></task>
              <task id="C"><script>log.push('C');</script></task>
              <task id="B"><input name="x" type="number"/><script>log.push('B' + $this.x);</script></task>
              <task id="Last"><script>log.push('Last');</script></task>
            </taskModel>
            """;

    @Test
    void aStepAfterAWaitWalksAgainAndSeesTheSlotTheHostSet() {
        try (EngineFixture f = EngineFixture.ofXml(MODEL)) {
            f.start("Top");
            StepResult.Waiting w = assertInstanceOf(StepResult.Waiting.class, f.run(), f::tree);
            assertEquals("B", w.node().taskId());
            // Stepping again while waiting answers the same, however often.
            assertInstanceOf(StepResult.Waiting.class, f.engine.step(), f::tree);
            assertInstanceOf(StepResult.Waiting.class, f.engine.step(), f::tree);
            // The host gives the input straight into the slot (no engine call), then steps on.
            f.runtime.put(w.node().self(), "x", f.runtime.fromJava(7.0));
            StepResult end = f.run();
            assertInstanceOf(StepResult.Finished.class, end, f::tree);
            assertTrue(((StepResult.Finished) end).achieved(), f::tree);
            assertEquals(List.of("A", "C", "B", "Last"), f.executedTasks());
            assertEquals("A,C,B7,Last", String.valueOf(f.js("log.join(',')")));
        }
    }
}
