package org.reknit.engine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;

import java.util.List;

import org.junit.jupiter.api.Test;

/**
 * §1.9 on a GHIJ-like model that runs on its own: a failed step whose parent has another applicable recipe
 * makes the parent retry; the failed attempt stays in the history with the statuses its nodes finished with; with no recipe left the
 * failure is a postcondition breakdown at the failed node (contract §5: Disco's recovery comes first).
 */
class EngineRetryTest {
    private static final String MODEL = """
            <taskModel about="urn:test:retry" xmlns="http://ce.org/cea-2018">
              <script init="true">var world = { fixed: false, mendWorks: true, tried: [] };</script>
              <task id="Fix">
                <subtasks id="quick"><step name="kick" task="Kick"/></subtasks>
                <subtasks id="never">
                  <step name="wait" task="Wait"/>
                  <applicable>false</applicable>
                </subtasks>
                <subtasks id="proper"><step name="mend" task="Mend"/></subtasks>
              </task>
              <task id="Kick">
                <postcondition>world.fixed</postcondition>
                <script>world.tried.push('kick');</script>
              </task>
              <task id="Wait"><script>world.tried.push('wait');</script></task>
              <task id="Mend">
                <postcondition>world.fixed</postcondition>
                <script>world.tried.push('mend'); world.fixed = world.mendWorks;</script>
              </task>
            </taskModel>
            """;

    @Test
    void aFailedStepMakesTheParentTakeItsNextApplicableRecipe() {
        try (EngineFixture f = EngineFixture.ofXml(MODEL)) {
            f.start("Fix");
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            assertEquals(List.of("Kick", "Mend"), f.executedTasks());
            Node fix = f.engine.goal();
            assertEquals("proper", fix.decomposition().recipe().id());
            assertEquals(1, fix.history().size());
            Node kick = fix.history().get(0).children().get(0);
            assertEquals("Fix/kick", kick.path());
            assertEquals(NodeStatus.FAILED, kick.status());
            assertEquals(NodeStatus.DONE, fix.status());
            assertEquals(List.of("quick"), f.events(EngineEvents.Retried.class).stream().map(EngineEvents.Retried::failedRecipe).toList());
            // The inapplicable recipe was never taken.
            assertEquals("kick,mend", f.js("world.tried.join(',')"));
        }
    }

    @Test
    void withNoRecipeLeftTheFailureIsAPostconditionBreakdownAtTheFailedNode() {
        try (EngineFixture f = EngineFixture.ofXml(MODEL)) {
            f.runtime.runGlobal("world.mendWorks = false", "test");
            f.start("Fix");
            StepResult.BrokeDown b = assertInstanceOf(StepResult.BrokeDown.class, f.run(), f::tree);
            assertEquals(BreakdownKind.POSTCONDITION, b.breakdown().kind());
            assertEquals("Fix/mend", b.breakdown().node().path());
            assertEquals(NodeStatus.FAILED, b.breakdown().node().status());
            // Before repair gives up, the ancestors are not failed (contract §5).
            assertEquals(NodeStatus.STARTED, f.engine.goal().status());
            f.engine.giveUp(b.breakdown());
            assertEquals(NodeStatus.FAILED, f.engine.goal().status());
            assertEquals(new StepResult.Finished(false), f.engine.step());
        }
    }

    @Test
    void aRetryClearsTheGoalInputsItsDecompositionSetUpward() {
        String model = """
                <taskModel about="urn:test:retry-inputs" xmlns="http://www.cs.wpi.edu/~rich/cetask/cea-2018-ext">
                  <script init="true">var attempts = 0;</script>
                  <task id="Top">
                    <input name="x" type="number"/>
                    <subtasks id="first">
                      <step name="s" task="Guess"/>
                      <binding slot="$s.x" value="$this.x"/>
                    </subtasks>
                    <subtasks id="second">
                      <step name="t" task="Plain"/>
                    </subtasks>
                  </task>
                  <task id="Guess">
                    <input name="x" type="number"/>
                    <postcondition>false</postcondition>
                    <binding slot="$this.x" value="7"/>
                  </task>
                  <task id="Plain"/>
                </taskModel>
                """;
        try (EngineFixture f = EngineFixture.ofXml(model)) {
            f.start("Top");
            f.engine.step(); // decompose by 'first'
            f.engine.step(); // Guess (its task binding gives x = 7, which flows up to Top.x) fails; Top retries
            assertEquals(1, f.events(EngineEvents.Retried.class).size(), f::tree);
            // §1.9 step 2: the goal input set by the failed decomposition is cleared again.
            assertEquals(true, f.undefined("Top", "x"), f::tree);
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
        }
    }
}
