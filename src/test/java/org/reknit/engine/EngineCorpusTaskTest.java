package org.reknit.engine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.reknit.model.load.LoadResult;
import org.reknit.model.load.ModelLoader;
import org.reknit.script.GraalScriptRuntime;
import org.reknit.script.ScriptFailure;
import org.reknit.script.ScriptPolicy;
import org.reknit.trace.EventStream;

/**
 * The CETask corpus models of task/ that run without a human, or with the host standing in for the user
 * through {@link Engine#done}. Each expected end state is reasoned out from cetask-semantics.md (cited).
 */
class EngineCorpusTaskTest {
    private static final Map<String, String> ABC_INPUTS = Map.of("input1", "1", "input2", "'x'");

    @Test
    void abcRunsBThenWaitsForTheInputOfCThatNobodyBinds() {
        try (EngineFixture f = EngineFixture.corpus(ScriptPolicy.sandboxed(), "task/ABC.xml")) {
            f.start("A", ABC_INPUTS);
            StepResult r = f.run();
            // §1.8: a script-less primitive just occurs (B). C's input2 is bound to $b.output1, which nobody
            // sets (§1.5: an identity binding copies only defined values), and execution needs every input: CETask
            // asks for it; an autonomous run waits.
            StepResult.Waiting w = assertInstanceOf(StepResult.Waiting.class, r, f::tree);
            assertEquals("A/c", w.node().path());
            assertTrue(w.reason().contains("input2"), w.reason());
            assertEquals(List.of("B"), f.executedTasks());
            assertEquals("x", f.slot("A/b", "input"));
            assertEquals(1.0, f.slot("A/c", "input1"));
            assertTrue(f.undefined("A/c", "input2"));
            assertTrue(f.undefined("A/b", "output1"));
            assertEquals(NodeStatus.DONE, f.node("A/b").status());
            assertEquals(NodeStatus.LIVE, f.node("A/c").status());
            assertEquals(NodeStatus.STARTED, f.engine.goal().status());
        }
    }

    @Test
    void abcFinishesDoneWithUndefinedOutputsWhenTheHostDoesC() {
        try (EngineFixture f = EngineFixture.corpus(ScriptPolicy.sandboxed(), "task/ABC.xml")) {
            f.start("A", ABC_INPUTS);
            f.run();
            // CETask's "done C / 1 / 2": the user reports C with its inputs; no output is given.
            Node c = f.engine.done("C", Map.of("input2", f.runtime.fromJava(2.0)));
            assertNotNull(c);
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            // No postconditions anywhere: everything is done but nothing succeeded (§1.2, done vs succeeded).
            assertEquals(NodeStatus.DONE, f.engine.goal().status());
            assertEquals(NodeStatus.DONE, c.status());
            assertTrue(f.undefined("A", "output1"));
            assertTrue(f.undefined("A", "output2"));
            assertEquals(List.of("B"), f.executedTasks());
        }
    }

    @Test
    void abcExtInitScriptIsRefusedInTheSandboxWithAClearMessage() {
        LoadResult loaded = new ModelLoader().load(List.of(EngineFixture.corpusFiles("task/ABC.xml", "task/ABC-Ext.xml")));
        assertTrue(loaded.ok(), () -> loaded.diagnostics().toString());
        try (GraalScriptRuntime rt = new GraalScriptRuntime(ScriptPolicy.sandboxed())) {
            Engine engine = new Engine(loaded.modelSet(), rt, new EventStream(), EngineOptions.defaults());
            ScriptFailure f = assertThrows(ScriptFailure.class, engine::runInitScripts);
            assertTrue(f.getMessage().contains("Packages"), f.getMessage());
            assertTrue(f.getMessage().contains("--trust-scripts"), f.getMessage());
            assertTrue(f.origin().contains("ABC-Ext.xml"), f.origin());
        }
    }

    @Test
    void abcExtTrustedRunsTheTopLevelGroundingScriptOfB() {
        ScriptFailure initFailure = null;
        EngineFixture f;
        try {
            f = EngineFixture.corpus(ScriptPolicy.trusting(), "task/ABC.xml", "task/ABC-Ext.xml");
        } catch (ScriptFailure e) {
            initFailure = e;
            f = null;
        }
        if (initFailure != null) {
            // Without a display the beep may throw HeadlessException: the failure must say so.
            assertTrue(initFailure.getMessage().contains("Headless"), initFailure.getMessage());
            return;
        }
        try (EngineFixture fx = f) {
            fx.start("A", ABC_INPUTS);
            StepResult r = fx.run();
            assertInstanceOf(StepResult.Waiting.class, r, fx::tree);
            // §1.4: the script of B is the top-level one naming abc:B; sum += undefined gives NaN.
            List<EngineEvents.Executed> ran = fx.events(EngineEvents.Executed.class);
            assertEquals(1, ran.size());
            assertTrue(ran.get(0).script(), "B ran its grounding script");
            assertEquals(Boolean.TRUE, fx.js("typeof sum === 'number' && isNaN(sum)"));
        }
    }

    @Test
    void defFortuitousSuccessOfAUserTaskLetsTheNextStepRun() {
        try (EngineFixture f = EngineFixture.corpus(ScriptPolicy.sandboxed(), "task/DEF.xml")) {
            f.start("DD");
            StepResult.Waiting w = assertInstanceOf(StepResult.Waiting.class, f.run(), f::tree);
            assertEquals("DD/ee/ff", w.node().path());
            // DEF.test: "eval TEST=true" → "Completed execute FF" (§1.4, fortuitous success).
            f.runtime.runGlobal("TEST = true", "test");
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            assertEquals(NodeStatus.SUCCEEDED, f.node("DD/ee/ff").status());
            assertEquals(List.of("GG"), f.executedTasks());
            assertEquals(NodeStatus.DONE, f.engine.goal().status());
        }
    }

    @Test
    void defRepeatedUserStepsAreOptionalFromTheSecondCopy() {
        // F's script prints through java.lang.System: it needs trust.
        try (EngineFixture f = EngineFixture.corpus(ScriptPolicy.trusting(), "task/DEF.xml")) {
            f.start("D");
            // ordered=false, e (external) maxOccurs 3 and f (system): F can run at once (§1.6, no requires).
            StepResult r = f.run();
            assertInstanceOf(StepResult.Waiting.class, r, f::tree);
            assertEquals(List.of("F"), f.executedTasks());
            assertTrue(f.node("D/e$1").isOptionalStep());
            assertTrue(f.node("D/e$2").isOptionalStep());
            f.engine.done("E", Map.of());
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            assertEquals(NodeStatus.DONE, f.node("D/e").status());
        }
    }

    @Test
    void ghijRetriesHThenGAndFinallyBreaksDownWhenNoRecipeIsLeft() {
        try (EngineFixture f = EngineFixture.corpus(ScriptPolicy.sandboxed(), "task/GHIJ.xml")) {
            f.start("G");
            // decomp1 and decomp3 are @authorized (GHIJ.properties): G by decomp1, H by decomp3, I is the user's.
            StepResult.Waiting w = assertInstanceOf(StepResult.Waiting.class, f.run(), f::tree);
            assertEquals("G/h/i", w.node().path());
            f.engine.done("I", Map.of());
            // §1.9: I's postcondition is false; H has decomp4 left, so H is retried.
            w = assertInstanceOf(StepResult.Waiting.class, f.run(), f::tree);
            assertEquals("G/h/j", w.node().path());
            // "[Achieve H by decomp3] -failed / [User execute I] -failed", then "[Achieve H] -live".
            Node h = f.node("G/h");
            assertEquals(NodeStatus.FAILED, h.history().get(0).children().get(0).status());
            assertEquals(NodeStatus.LIVE, h.status());
            f.engine.done("J", Map.of());
            // H has no recipe left: the retry moves up to G, which takes decomp2.
            w = assertInstanceOf(StepResult.Waiting.class, f.run(), f::tree);
            assertEquals("G/j", w.node().path());
            assertEquals("decomp2", f.engine.goal().decomposition().recipe().id());
            // "[Achieve G by decomp1] -failed": H by decomp4 failed with J, and both moved to G's history.
            Decomposition<Node> decomp1 = f.engine.goal().history().get(0);
            assertEquals("decomp1", decomp1.recipe().id());
            assertEquals(NodeStatus.FAILED, decomp1.children().get(0).status());
            assertEquals("decomp4", decomp1.children().get(0).decomposition().recipe().id());
            assertEquals(NodeStatus.FAILED, decomp1.children().get(0).children().get(0).status());
            f.engine.done("J", Map.of());
            StepResult.BrokeDown b = assertInstanceOf(StepResult.BrokeDown.class, f.run(), f::tree);
            assertEquals(BreakdownKind.POSTCONDITION, b.breakdown().kind());
            assertEquals("G/j", b.breakdown().node().path());
            assertEquals(List.of("decomp1", "decomp2"),
                    f.events(EngineEvents.Decomposed.class).stream().filter(e -> e.node().path().equals("G")).map(EngineEvents.Decomposed::recipe).toList());
            assertEquals(2, f.events(EngineEvents.Retried.class).size());
            // "[Achieve G by decomp2] -failed / [User execute J] -failed"; "next": "I don't know what we're doing."
            f.engine.giveUp(b.breakdown());
            assertEquals(NodeStatus.FAILED, f.engine.goal().status());
            assertEquals(NodeStatus.FAILED, f.node("G/j").status());
            assertEquals(new StepResult.Finished(false), f.engine.step());
        }
    }
}
