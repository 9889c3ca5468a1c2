package org.reknit.engine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.reknit.script.ScriptPolicy;

/**
 * The autonomous Disco corpus tasks (cetask-semantics §2: Team's _Strategy1 and disco/Test.xml's RetryA,
 * Repeating*, BindingsValue*, SayEval1, ProceduralA), run after the built-in Disco.xml. The end states are
 * those the Disco agent reaches without a user: it never does an optional step on its own (§1.6).
 */
class EngineCorpusDiscoTest {
    private static EngineFixture test(ScriptPolicy policy) {
        return EngineFixture.corpus(policy, "disco/Disco.xml", "disco/Test.xml");
    }

    @Test
    void retryASucceedsAtOnceWhenOnePostASuffices() {
        try (EngineFixture f = test(ScriptPolicy.sandboxed())) {
            f.runtime.runGlobal("A = 1", "test");
            f.start("RetryA");
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            // PostA: A-- gives 0, its postcondition A == 0 is true but not sufficient: done, not succeeded (§1.4).
            assertEquals(List.of("PostA"), f.executedTasks());
            assertEquals(NodeStatus.DONE, f.node("RetryA/a").status());
            assertEquals("retryA1", f.engine.goal().decomposition().recipe().id());
            assertTrue(f.engine.goal().history().isEmpty());
            assertEquals(0.0, f.js("A"));
        }
    }

    @Test
    void retryARetriesOnceWhenTwoArNeeded() {
        try (EngineFixture f = test(ScriptPolicy.sandboxed())) {
            f.runtime.runGlobal("A = 2", "test");
            f.start("RetryA");
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            // §1.9 Retry1: the first PostA leaves A = 1 (post false), RetryA retries with retryA2, which succeeds.
            assertEquals(List.of("PostA", "PostA"), f.executedTasks());
            Node goal = f.engine.goal();
            assertEquals("retryA2", goal.decomposition().recipe().id());
            assertEquals(1, goal.history().size());
            assertEquals("retryA1", goal.history().get(0).recipe().id());
            // "[Achieve RetryA by retryA1] -failed / Agent execute PostA. -failed": the failed attempt keeps its statuses.
            assertEquals(NodeStatus.FAILED, goal.history().get(0).children().get(0).status());
            assertEquals(NodeStatus.DONE, f.node("RetryA/a").status());
            assertEquals(NodeStatus.DONE, goal.status());
            assertEquals(0.0, f.js("A"));
        }
    }

    @Test
    void retryAWithNoSuccessPossibleEndsInTheOptionalOnlyRecipe() {
        try (EngineFixture f = test(ScriptPolicy.sandboxed())) {
            f.runtime.runGlobal("A = -1", "test");
            f.start("RetryA");
            // retryA1 and retryA2 fail; retryA3's only step is optional, which Disco asks about and an
            // autonomous agent declines (§1.6), so the plan is complete and RetryA is done (§1.2).
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            assertEquals(List.of("PostA", "PostA"), f.executedTasks());
            Node goal = f.engine.goal();
            assertEquals("retryA3", goal.decomposition().recipe().id());
            assertEquals(List.of("retryA1", "retryA2"), goal.history().stream().map(d -> d.recipe().id()).toList());
            assertEquals(NodeStatus.PASSED, f.node("RetryA/a").status());
            assertEquals(-3.0, f.js("A"));
            assertEquals(2, f.events(EngineEvents.Retried.class).size());
        }
    }

    @Test
    void retryAWithAYesToTheOptionalStepFailsEveryRecipe() {
        try (EngineFixture f = test(ScriptPolicy.sandboxed())) {
            f.runtime.runGlobal("A = -1", "test");
            f.start("RetryA");
            // Step until retryA3 is chosen, then answer Disco's "Shall we do PostA?" with yes (Retry1's log).
            for (int i = 0; i < 20 && f.events(EngineEvents.Decomposed.class).stream()
                    .noneMatch(d -> d.recipe().equals("retryA3")); i++) {
                f.engine.step();
            }
            assertEquals("retryA3", f.engine.goal().decomposition().recipe().id(), f::tree);
            assertTrue(f.engine.accept(f.node("RetryA/a")));
            assertEquals(NodeStatus.LIVE, f.node("RetryA/a").status());
            // §1.9: "With A=-1 all fail": the third PostA fails too and no recipe is left.
            StepResult.BrokeDown b = assertInstanceOf(StepResult.BrokeDown.class, f.run(), f::tree);
            assertEquals(BreakdownKind.POSTCONDITION, b.breakdown().kind());
            assertEquals("RetryA/a", b.breakdown().node().path());
            assertEquals(List.of("PostA", "PostA", "PostA"), f.executedTasks());
            assertEquals(-4.0, f.js("A"));
            f.engine.giveUp(b.breakdown());
            assertEquals(NodeStatus.FAILED, f.engine.goal().status());
        }
    }

    @Test
    void repeatingDoesTheFirstCopyAndPassesTheOptionalOnes() {
        try (EngineFixture f = test(ScriptPolicy.sandboxed())) {
            f.start("Repeating");
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            // §1.6: maxOccurs=4 is the chain repeat, repeat$1..$3; copies from minOccurs (1) on are optional.
            assertEquals(List.of("B", "C"), f.executedTasks());
            assertEquals(NodeStatus.DONE, f.node("Repeating/repeat").status());
            for (String copy : List.of("repeat$1", "repeat$2", "repeat$3")) {
                assertEquals(NodeStatus.PASSED, f.node("Repeating/" + copy).status(), copy);
            }
            assertEquals(NodeStatus.DONE, f.node("Repeating/next").status());
        }
    }

    @Test
    void repeatingMinMaxDoesTheRequiredCopies() {
        try (EngineFixture f = test(ScriptPolicy.sandboxed())) {
            f.start("RepeatingMinMax");
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            assertEquals(List.of("B", "B", "C", "C", "C"), f.executedTasks());
            assertEquals(NodeStatus.PASSED, f.node("RepeatingMinMax/repeat$2").status());
            assertEquals(NodeStatus.PASSED, f.node("RepeatingMinMax/repeat$3").status());
            assertEquals(NodeStatus.DONE, f.node("RepeatingMinMax/next$2").status());
            assertEquals(7, f.engine.goal().children().size(), "4 copies of repeat, 3 of next");
        }
    }

    @Test
    void repeatingAllHasOnlyOptionalStepsAndIsDoneAtOnce() {
        try (EngineFixture f = test(ScriptPolicy.sandboxed())) {
            f.start("RepeatingAll");
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            assertEquals(List.of(), f.executedTasks());
            assertEquals(4, f.engine.goal().children().size());
            for (Node c : f.engine.goal().children()) assertEquals(NodeStatus.PASSED, c.status(), c.path());
            assertEquals(NodeStatus.DONE, f.engine.goal().status());
        }
    }

    @Test
    void repeatingBugPassesTheOptionalCopyBetweenRequiredSteps() {
        try (EngineFixture f = test(ScriptPolicy.sandboxed())) {
            f.start("RepeatingBug");
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            assertEquals(List.of("_B", "C", "D"), f.executedTasks());
            // Passed as soon as D started (its successor), not only when the parent completed.
            assertEquals(NodeStatus.PASSED, f.node("RepeatingBug/repeat$1").status());
        }
    }

    @Test
    void bindingsValueReappliesTheTaskBindingToEachInstanceBeforeItRuns() {
        // BindingsValue prints with java.lang.System: trusted. Say.Eval evaluates 'test = 1.0' (DiscoBuiltins).
        for (String top : List.of("BindingsValueTest", "BindingsValueTestSubtasks")) {
            try (EngineFixture f = test(ScriptPolicy.trusting())) {
                f.start(top);
                assertEquals(new StepResult.Finished(true), f.run(), f::tree);
                // §1.5: the task-level binding $this.input = test is re-applied to non-occurred instances, so
                // each sees the value the previous one left (1, 2, 3), also where the recipe bound it earlier.
                assertEquals(1.0, f.slot(top + "/one", "input"), top);
                assertEquals(2.0, f.slot(top + "/two", "input"), top);
                assertEquals(3.0, f.slot(top + "/three", "input"), top);
                assertEquals(4.0, f.js("test"), top);
                assertEquals(List.of("edu.wpi.disco.lang.Say$Eval", "BindingsValue", "BindingsValue", "BindingsValue"),
                        f.executedTasks());
            }
        }
    }

    @Test
    void sayEvalEvaluatesItsEvalSlot() {
        try (EngineFixture f = test(ScriptPolicy.sandboxed())) {
            f.runtime.runGlobal("var said = []; print = function (s) { said.push(s); };", "test");
            f.start("SayEval1");
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            assertEquals("SayEval1!", f.js("said.join(',')"));
            assertEquals("SayEval1", f.slot("SayEval1/step1", "text"));
        }
    }

    @Test
    void proceduralADecompositionScriptAddsItsStepsThroughThePlanStandIn() {
        // DecompositionScript1: "Agent execute B." "Agent execute C." and ProceduralA is done.
        try (EngineFixture f = test(ScriptPolicy.sandboxed())) {
            f.start("ProceduralA");
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            assertEquals(List.of("B", "C"), f.executedTasks());
            assertEquals(NodeStatus.DONE, f.engine.goal().status());
            assertEquals(List.of("B", "C"), f.engine.goal().children().stream().map(Node::taskId).toList());
        }
    }

    @Test
    void teamStrategyRunsWithTheGameReportingArrivals() {
        try (EngineFixture f = EngineFixture.corpus(ScriptPolicy.sandboxed(), "disco/Disco.xml", "disco/Team.xml")) {
            f.start("_Strategy1");
            // ordered=false: the three GoTo start in parallel; _Arrived@authorized=false, so the agent only sets
            // the destinations and waits for the game to report each arrival (§1.8: not de-authorized).
            StepResult.Waiting w = assertInstanceOf(StepResult.Waiting.class, f.run(), f::tree);
            assertTrue(w.reason().contains("@authorized=false"), w.reason());
            assertEquals(List.of("SetDestination", "SetDestination", "SetDestination"), f.executedTasks());
            assertEquals(NodeStatus.BLOCKED, f.node("_Strategy1/watsonSay").status());
            // The game moves the characters and reports the arrivals.
            f.runtime.runGlobal("setLocation(Character.KEVIN, Location.DOORWAY); setLocation(Character.WATSON, Location.DOORWAY);"
                    + " setLocation(Character.LILY, Location.ARCH);", "game");
            for (int i = 0; i < 3; i++) assertNotNull(f.engine.done("_Arrived", Map.of()));
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            // The sufficient postcondition of each GoTo is now true: succeeded (§1.4).
            for (String go : List.of("kevinGo", "watsonGo", "lilyGo")) {
                assertEquals(NodeStatus.SUCCEEDED, f.node("_Strategy1/" + go).status(), go);
            }
            assertEquals(List.of("SetDestination", "SetDestination", "SetDestination", "Say", "Shoot", "AddTop"),
                    f.executedTasks());
            assertEquals("Ready!", f.slot("_Strategy1/watsonSay", "text"));
            // The init script and AddTop both asked Disco to add _Strategy1 as a top-level goal.
            assertEquals("_Strategy1,_Strategy1", f.js("$disco.added.join(',')"));
            assertEquals(NodeStatus.DONE, f.engine.goal().status());
        }
    }

    @Test
    void teamGoToFailsWhenTheCharacterNeverGetsThere() {
        try (EngineFixture f = EngineFixture.corpus(ScriptPolicy.sandboxed(), "disco/Disco.xml", "disco/Team.xml")) {
            f.start("_Strategy1");
            f.run();
            f.engine.done("_Arrived", Map.of());
            // GoTo has one recipe: nothing to retry, so the false postcondition is a breakdown (contract §5).
            StepResult.BrokeDown b = assertInstanceOf(StepResult.BrokeDown.class, f.run(), f::tree);
            assertEquals(BreakdownKind.POSTCONDITION, b.breakdown().kind());
            assertEquals("_Strategy1/kevinGo", b.breakdown().node().path());
        }
    }
}
