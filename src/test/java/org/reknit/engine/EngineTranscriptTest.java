package org.reknit.engine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.reknit.script.ScriptPolicy;

/**
 * The Disco transcripts of ../shared/corpus/disco-transcripts (issue 11's table), through the API: the host
 * plays the user's part of each log (accept or reject an optional step, authorize, choose a recipe, give a
 * value, report an occurrence) and the test checks the end state the log shows: statuses, slot values and
 * the primitives in the order they occurred ("Agent execute" and "User execute" lines).
 */
class EngineTranscriptTest {
    private static EngineFixture test() {
        return EngineFixture.corpus(ScriptPolicy.sandboxed(), "disco/Disco.xml", "disco/Test.xml");
    }

    /** Every occurrence in order, the agent's as "agent X" and the host's as "user X". */
    private static List<String> occurrences(EngineFixture f) {
        List<String> out = new ArrayList<>();
        for (Object e : f.recorder.events()) {
            if (e instanceof EngineEvents.Executed x) out.add("agent " + x.node().task());
            if (e instanceof EngineEvents.DoneByOther d) out.add("user " + d.node().task());
        }
        return out;
    }

    private static Node asked(StepResult r, String path, EngineFixture f) {
        StepResult.Waiting w = assertInstanceOf(StepResult.Waiting.class, r, f::tree);
        assertEquals(path, w.node().path(), w.reason());
        return w.node();
    }

    private static Object js(EngineFixture f, double value) {
        return f.runtime.fromJava(value);
    }

    @Test
    void optional1AcceptsEachOptionalStepWhenDiscoAsks() {
        try (EngineFixture f = test()) {
            f.engine.askAboutOptionalSteps(true);
            f.start("A");
            assertTrue(f.engine.accept(asked(f.run(), "A/b", f)));          // "Should we do B?" done
            assertTrue(f.engine.accept(asked(f.run(), "A/d", f)));          // after B, C: "Should one of us execute D?"
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            assertEquals(List.of("B", "C", "D"), f.executedTasks());
            assertEquals(NodeStatus.DONE, f.node("A/b").status());
            assertEquals(NodeStatus.DONE, f.node("A/d").status());
            assertEquals(NodeStatus.DONE, f.engine.goal().status());
        }
    }

    @Test
    void retry2DoesTheFailedRetryStepAgain() {
        try (EngineFixture f = test()) {
            f.engine.askAboutOptionalSteps(true);
            f.start("A");
            assertTrue(f.engine.accept(asked(f.run(), "A/b", f)));
            // "execute B / false / true", "execute C / false / false": C@retry = true, so C is live again.
            f.engine.report("B", Map.of("external", f.runtime.fromJava(false), "success", f.runtime.fromJava(true)));
            f.engine.report("C", Map.of("external", f.runtime.fromJava(false), "success", f.runtime.fromJava(false)));
            Node c = f.node("A/c");
            assertEquals(1, c.failedAttempts());
            assertEquals(NodeStatus.LIVE, c.status());
            // "next": the agent executes C; then asks about D, and A is done ("[A] -accepted -done").
            Node d = asked(f.run(), "A/d", f);
            assertEquals(List.of("user B", "user C", "agent C"), occurrences(f));
            assertEquals(NodeStatus.SUCCEEDED, f.node("A/b").status());
            assertEquals(NodeStatus.DONE, c.status());
            assertEquals(NodeStatus.OPTIONAL, d.status());
            assertEquals(NodeStatus.DONE, f.engine.goal().status());
            // Done, yet not finished: D may still be done, and the step asks about it again.
            assertFalse(f.engine.goal().isFinished());
            assertEquals(d, asked(f.engine.step(), "A/d", f));
            assertTrue(f.engine.reject(d).taken());
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            assertEquals(NodeStatus.PASSED, d.status());
            assertEquals(NodeStatus.DONE, f.engine.goal().status());
        }
    }

    @Test
    void askWho1RunsTheUnauthorizedTaskOnceTheUserSaysYouShould() {
        try (EngineFixture f = test()) {
            f.start("UnauthTop");
            Node unauth = asked(f.run(), "UnauthTop/a", f);
            assertEquals(List.of(), f.executedTasks());
            assertTrue(f.engine.authorize(unauth).taken());                 // "You should execute Unauth."
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            assertEquals(List.of("Unauth"), f.executedTasks());
            assertEquals(NodeStatus.DONE, unauth.status());
            assertEquals(NodeStatus.DONE, f.engine.goal().status());
        }
    }

    @Test
    void inverseBinding1LeavesAContradictingOccurrenceUnexplained() {
        try (EngineFixture f = test()) {
            f.start("InverseBinding", Map.of("input", "9"));
            f.engine.step();
            assertEquals(9.0, f.slot("InverseBinding/step1", "input"));
            DoneResult r = f.engine.report("InversePrim", Map.of("input", js(f, 6)));
            assertInstanceOf(DoneResult.Unexplained.class, r);
            assertEquals(NodeStatus.LIVE, f.node("InverseBinding/step1").status());
            assertEquals(NodeStatus.LIVE, f.engine.goal().status());
        }
        try (EngineFixture f = test()) {
            // "task InverseBinding / 8", "next": the agent executes InversePrim on 8.
            f.start("InverseBinding", Map.of("input", "8"));
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            assertEquals(List.of("InversePrim"), f.executedTasks());
            assertEquals(8.0, f.slot("InverseBinding/step1", "input"));
        }
    }

    @Test
    void optional3RunsWithNullForTheInputsNobodyGave() {
        try (EngineFixture f = test()) {
            f.start("Optional3", Map.of("input1", "'foo'"));
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            // "Agent execute Optional3 on foo and null and null."
            assertEquals(List.of("Optional3"), f.executedTasks());
            assertEquals("foo", f.slot("Optional3", "input1"));
            Object self = f.engine.goal().self();
            assertTrue(f.runtime.isNull(f.runtime.get(self, "input2")));
            assertTrue(f.runtime.isNull(f.runtime.get(self, "input3")));
        }
    }

    @Test
    void default2ReappliesTheDefaultAfterTheValueIsRemoved() {
        try (EngineFixture f = test()) {
            f.start("DefaultTop");
            f.engine.step();
            assertEquals("hello", f.slot("DefaultTop/step1", "input1"));
            Node step1 = f.node("DefaultTop/step1");
            f.runtime.put(step1.self(), "input1", f.runtime.fromJava("goodbye"));
            assertEquals("goodbye", f.slot("DefaultTop/step1", "input1"));
            f.runtime.remove(step1.self(), "input1");
            f.runtime.put(f.node("DefaultTop/step2").self(), "input1", f.runtime.fromJava("next"));
            // "next": Disco asks who executes Optional3 on hello; the agent executes it on hello here.
            assertInstanceOf(StepResult.Executed.class, f.engine.step(), f::tree);
            assertEquals("hello", f.slot("DefaultTop/step1", "input1"));
            assertEquals("next", f.slot("DefaultTop/step2", "input1"));
            assertEquals(List.of("Optional3"), f.executedTasks());
        }
    }

    @Test
    void meeting1ChoosesTheRecipeByName() {
        for (String recipe : List.of("end", "duration")) {
            try (EngineFixture f = EngineFixture.corpus(ScriptPolicy.sandboxed(), "disco/Disco.xml", "disco/Meeting.xml")) {
                f.start("_Meeting");
                f.engine.step();
                Node meeting = f.node("_Meeting/meeting");
                f.runtime.put(meeting.self(), "start", js(f, 1200));            // "The Meeting start is 1200."
                assertTrue(f.engine.chooseRecipe(meeting, recipe).taken());     // "... by end." / "... by duration."
                assertEquals(recipe, meeting.decomposition().recipe().id());
                StepResult.Waiting w = assertInstanceOf(StepResult.Waiting.class, f.run(), f::tree);
                if (recipe.equals("end")) {
                    f.runtime.put(w.node().self(), "time", js(f, 1300));           // "The End time is 1300."
                } else {
                    f.runtime.put(w.node().self(), "duration", js(f, 100));        // "The Duration duration is 100."
                }
                assertEquals(new StepResult.Finished(true), f.run(), f::tree);
                assertEquals(List.of(recipe.equals("end") ? "End" : "Duration", "Schedule"), f.executedTasks());
                assertEquals(1200.0, f.slot("_Meeting/schedule", "start"));
                assertEquals(1300.0, f.slot("_Meeting/schedule", "end"));
            }
        }
        try (EngineFixture f = EngineFixture.corpus(ScriptPolicy.sandboxed(), "disco/Disco.xml", "disco/Meeting.xml")) {
            f.start("_Meeting");
            f.engine.step();
            HostAnswer.Refused no = assertInstanceOf(HostAnswer.Refused.class, f.engine.chooseRecipe(f.node("_Meeting/meeting"), "walk"));
            assertTrue(no.reason().contains("no recipe walk"), no.reason());
        }
    }

    @Test
    void repeating1TheUserDoesBThenTheAgentOnceMore() {
        try (EngineFixture f = test()) {
            f.engine.askAboutOptionalSteps(true);
            f.start("Repeating");
            f.engine.step();
            f.engine.report("B", Map.of());                                  // "done B"
            assertTrue(f.engine.accept(asked(f.run(), "Repeating/repeat$1", f)));   // "Should we do B again?" Yes.
            assertTrue(f.engine.reject(asked(f.run(), "Repeating/repeat$2", f)).taken()); // No.
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            assertEquals(List.of("user B", "agent B", "agent C"), occurrences(f));
            assertEquals(NodeStatus.DONE, f.node("Repeating/repeat$1").status());
            assertEquals(NodeStatus.PASSED, f.node("Repeating/repeat$3").status());
        }
    }

    @Test
    void repeating2To5AnswerTheRepeatQuestionsInLogOrder() {
        record Case(String goal, List<Boolean> answers, List<String> executed) { }
        List<Case> cases = List.of(
                new Case("Repeating", List.of(false), List.of("B", "C")),
                new Case("RepeatingAll", List.of(true, false), List.of("B")),
                new Case("RepeatingMinMax", List.of(true, false), List.of("B", "B", "B", "C", "C", "C")),
                new Case("RepeatingBug", List.of(true), List.of("_B", "C", "C", "D")),
                new Case("RepeatingBug", List.of(false), List.of("_B", "C", "D")));
        for (Case c : cases) {
            try (EngineFixture f = test()) {
                f.engine.askAboutOptionalSteps(true);
                f.start(c.goal());
                StepResult r = f.run();
                for (boolean yes : c.answers()) {
                    Node n = assertInstanceOf(StepResult.Waiting.class, r, f::tree).node();
                    if (yes) assertTrue(f.engine.accept(n));
                    else assertTrue(f.engine.reject(n).taken());
                    r = f.run();
                }
                assertEquals(new StepResult.Finished(true), r, () -> c + "\n" + f.tree());
                assertEquals(c.executed(), f.executedTasks(), c::toString);
            }
        }
    }

    @Test
    void modified1EndsWithTheUsersInputChangedAsDiscosDoes() {
        // Covered with its statuses in EngineFidelityCasesTest; here the binding to ModifiedB is checked as the log prints it.
        try (EngineFixture f = test()) {
            f.start("ModifiedC");
            Node a = asked(f.run(), "ModifiedC/a", f);
            f.runtime.put(a.self(), "input1", f.runtime.evalGlobal("new Mutable(3)", "user"));
            f.runtime.put(a.self(), "input2", js(f, 2));
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            // "Agent execute ModifiedB on [5]." (Mutable's toString): the very object ModifiedA changed.
            Object input = f.runtime.get(f.node("ModifiedC/b").self(), "input");
            assertEquals(5.0, f.runtime.toJava(f.runtime.get(input, "loc")));
            assertTrue(f.runtime.identical(input, f.runtime.get(a.self(), "input1")));
            assertNull(f.events(EngineEvents.ScriptError.class).stream().findFirst().orElse(null));
        }
    }

    @Test
    void defTheGuideAsksTheUserForScriptlessSteps() {
        // DEF.test (CETask's Guide): "eval TEST=true" -> "Completed execute FF." "Please execute GG."
        try (EngineFixture f = EngineFixture.corpus(ScriptPolicy.sandboxed(), "task/DEF.xml")) {
            f.engine.guideExecutesOnlyScriptedSteps(true);
            f.start("DD");
            asked(f.run(), "DD/ee/ff", f);
            f.runtime.runGlobal("TEST = true", "test");
            Node gg = asked(f.run(), "DD/ee/gg", f);
            assertEquals(NodeStatus.SUCCEEDED, f.node("DD/ee/ff").status());
            assertEquals(NodeStatus.LIVE, gg.status());
            assertEquals(List.of(), f.executedTasks());
        }
        // "task D": the E's are the user's ("done", "done E", "done" while the Guide keeps asking "Shall I execute
        // F?"); F has a script, so the system executes it after the final "yes".
        try (EngineFixture f = EngineFixture.corpus(ScriptPolicy.trusting(), "task/DEF.xml")) {
            f.engine.guideExecutesOnlyScriptedSteps(true);
            f.start("D");
            f.engine.step();
            for (int i = 0; i < 3; i++) assertInstanceOf(DoneResult.Explained.class, f.engine.report("E", Map.of()));
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            assertEquals(List.of("user E", "user E", "user E", "agent F"), occurrences(f));
            assertEquals(NodeStatus.DONE, f.node("D/e$2").status());
            assertEquals(NodeStatus.DONE, f.engine.goal().status());
        }
    }

    @Test
    void library1TheUserGoesAndTakesTheSystemLooksUpAndChecksOut() {
        // CheckOut prints through java.lang.System: trusted, as the Guide runs it.
        try (EngineFixture f = EngineFixture.corpus(ScriptPolicy.trusting(), "task/Library.xml")) {
            f.engine.guideExecutesOnlyScriptedSteps(true);
            f.start("Borrow");
            asked(f.run(), "Borrow/go", f);                                   // "Please go to the library."
            f.engine.report("GoToLibrary", Map.of());
            f.run();                                                          // "What is the book to choose?"
            f.runtime.put(f.engine.goal().self(), "book", f.runtime.evalGlobal("new Book('Sawyer', 'Mindscan')", "user"));
            asked(f.run(), "Borrow/choose/take", f);                          // "Please take Mindscan from Shelf 2."
            assertEquals("Shelf 2", f.slot("Borrow/choose/take", "location"));
            f.engine.report("TakeFromShelf", Map.of());
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);    // "Completed borrow Mindscan."
            assertEquals(List.of("user GoToLibrary", "agent LookupInCatalog", "user TakeFromShelf", "agent CheckOut"),
                    occurrences(f));
            assertEquals(NodeStatus.SUCCEEDED, f.node("Borrow/choose/lookup").status());
            assertEquals(NodeStatus.DONE, f.node("Borrow/choose/take").status());
            assertEquals(NodeStatus.DONE, f.node("Borrow/choose").status());
            assertEquals(NodeStatus.DONE, f.node("Borrow/check").status());
            assertEquals(NodeStatus.DONE, f.engine.goal().status());
        }
    }

    @Test
    void tailRecursionSucceedsFortuitouslyAfterTheUsersNineSteps() {
        try (EngineFixture f = EngineFixture.corpus(ScriptPolicy.sandboxed(), "task/TailRecursion.xml")) {
            f.start("openDrawerHarder", Map.of("device", "'x'"));
            List<String> expected = new ArrayList<>();
            for (int level = 0; level < 3; level++) {
                for (String task : List.of("openDrawer", "powerOff", "powerOn")) {
                    assertInstanceOf(StepResult.Waiting.class, f.run(), f::tree);   // "Please execute openDrawer on x."
                    assertInstanceOf(DoneResult.Explained.class, f.engine.report(task, Map.of()));
                    expected.add("user " + task);
                }
            }
            f.runtime.runGlobal("OPEN = true", "test");
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);        // "Completed achieve openDrawerHarder on x."
            assertEquals(expected, occurrences(f));
            assertEquals(NodeStatus.SUCCEEDED, f.engine.goal().status());
            for (String path : List.of("openDrawerHarder/open", "openDrawerHarder/again/off", "openDrawerHarder/again/again/on")) {
                assertEquals(NodeStatus.DONE, f.node(path).status(), path);
            }
            // The inner openDrawerHarders and the fourth level's steps are neither live nor done in CETask's
            // status ("[Achieve openDrawerHarder on x]" with no flag): passed, since the goal finished without them.
            // (The Guide had decomposed the fourth level for its status; Reknit decomposes a node when the walk gets there.)
            for (String path : List.of("openDrawerHarder/again", "openDrawerHarder/again/again", "openDrawerHarder/again/again/again")) {
                assertEquals(NodeStatus.PASSED, f.node(path).status(), path + "\n" + f.tree());
            }
        }
    }

    @Test
    void annexBShowsTheOptionalPresetAsOptional() {
        try (EngineFixture f = EngineFixture.corpus(ScriptPolicy.sandboxed(), "task/AnnexB.xml")) {
            f.engine.guideExecutesOnlyScriptedSteps(true);
            f.start("playMusic");
            assertInstanceOf(StepResult.Waiting.class, f.run(), f::tree);
            Map<String, NodeStatus> expected = new java.util.LinkedHashMap<>();
            expected.put("playMusic", NodeStatus.LIVE);
            expected.put("playMusic/select", NodeStatus.LIVE);
            expected.put("playMusic/select/server", NodeStatus.LIVE);
            expected.put("playMusic/select/browse", NodeStatus.BLOCKED);
            expected.put("playMusic/select/node", NodeStatus.BLOCKED);
            expected.put("playMusic/configure", NodeStatus.LIVE);
            expected.put("playMusic/configure/select", NodeStatus.LIVE);
            expected.put("playMusic/configure/preset", NodeStatus.OPTIONAL);
            expected.put("playMusic/connect", NodeStatus.BLOCKED);
            expected.put("playMusic/play", NodeStatus.BLOCKED);
            f.assertStatuses(expected);
            assertEquals("*", f.slot("playMusic/connect", "preferredConnectionProtocol"));
            assertEquals("+dc:title", f.slot("playMusic/select/browse", "browseSortCriteria"));
        }
    }

    @Test
    void iterateArray1GivesChicagoThenDetroitWithPlanBoundInTheScripts() {
        try (EngineFixture f = test()) {
            f.engine.askAboutOptionalSteps(true);
            f.start("IterateArray");
            assertTrue(f.engine.accept(asked(f.run(), "IterateArray/step", f)));      // "Do you want to know a city ...?" Yes.
            assertTrue(f.engine.accept(asked(f.run(), "IterateArray/step$1", f)));    // "Another city."
            assertTrue(f.engine.reject(asked(f.run(), "IterateArray/step$2", f)).taken()); // "No more cities."
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            // "Agent execute _GetCity producing Chicago." "Agent says "I love Chicago."" and again for Detroit.
            assertEquals(List.of("_GetCity", "edu.wpi.disco.lang.Say$Agent", "_GetCity", "edu.wpi.disco.lang.Say$Agent"), f.executedTasks());
            assertEquals("Chicago", f.slot("IterateArray/step/get", "city"));
            assertEquals("I love Chicago", f.slot("IterateArray/step/say", "text"));
            assertEquals("Detroit", f.slot("IterateArray/step$1/get", "city"));
            assertEquals("I love Detroit", f.slot("IterateArray/step$1/say", "text"));
            assertEquals(NodeStatus.DONE, f.node("IterateArray/step").status());
            assertEquals(NodeStatus.DONE, f.node("IterateArray/step$1").status());
            assertEquals(NodeStatus.PASSED, f.node("IterateArray/step$2").status());
            assertEquals(NodeStatus.DONE, f.engine.goal().status());
            assertTrue(f.events(EngineEvents.ScriptError.class).isEmpty(), f.events(EngineEvents.ScriptError.class)::toString);
        }
    }

    @Test
    void sandwich1TheUserExecutesHisStepsTheAgentTheOthersAndThePicnicSucceeds() {
        try (EngineFixture f = EngineFixture.corpus(ScriptPolicy.sandboxed(), "disco/Disco.xml", "disco/Sandwich.xml")) {
            f.engine.successOnlyFromSufficientPostconditions(true);
            f.start("PreparePicnic");
            // "Agent says "Please spread peanut butter on bread."" "> execute": the user executes the step, script and all.
            List<String> who = new ArrayList<>();
            StepResult r = f.engine.step();
            for (int i = 0; i < 200 && !(r instanceof StepResult.Finished); i++) {
                if (r instanceof StepResult.Executed e) who.add("agent " + e.node().taskId());
                if (r instanceof StepResult.Waiting w) {
                    assertEquals(true, f.slot(w.node().path(), "external"), w.reason());
                    assertNull(f.engine.occur(w.node(), true, true));
                    who.add("user " + w.node().taskId());
                }
                r = f.engine.step();
            }
            assertEquals(new StepResult.Finished(true), r, f::tree);
            assertEquals(List.of("user Spread", "user Spread", "user Press", "agent CutSandwich", "agent BagSandwich",
                    "user BoilWater", "user BoilEgg", "user SliceEgg", "user Add", "user Add", "agent Add", "user Press",
                    "user CutSandwich", "user BagSandwich"), who);
            // "[Prepare a picnic] -accepted -succeeded", and each step as the history shows it.
            Map<String, NodeStatus> expected = new java.util.LinkedHashMap<>();
            expected.put("PreparePicnic", NodeStatus.SUCCEEDED);
            expected.put("PreparePicnic/pbj", NodeStatus.DONE);
            expected.put("PreparePicnic/pbj/make", NodeStatus.DONE);
            expected.put("PreparePicnic/pbj/make/top", NodeStatus.SUCCEEDED);
            expected.put("PreparePicnic/pbj/make/bottom", NodeStatus.SUCCEEDED);
            expected.put("PreparePicnic/pbj/make/press", NodeStatus.DONE);
            expected.put("PreparePicnic/pbj/cut", NodeStatus.SUCCEEDED);
            expected.put("PreparePicnic/pbj/bag", NodeStatus.SUCCEEDED);
            expected.put("PreparePicnic/egg", NodeStatus.DONE);
            expected.put("PreparePicnic/egg/make", NodeStatus.DONE);
            expected.put("PreparePicnic/egg/make/water", NodeStatus.DONE);
            expected.put("PreparePicnic/egg/make/boil", NodeStatus.DONE);
            expected.put("PreparePicnic/egg/make/slice", NodeStatus.SUCCEEDED);
            expected.put("PreparePicnic/egg/make/egg", NodeStatus.SUCCEEDED);
            expected.put("PreparePicnic/egg/make/salt", NodeStatus.SUCCEEDED);
            expected.put("PreparePicnic/egg/make/pickles", NodeStatus.SUCCEEDED);
            expected.put("PreparePicnic/egg/make/press", NodeStatus.DONE);
            expected.put("PreparePicnic/egg/cut", NodeStatus.SUCCEEDED);
            expected.put("PreparePicnic/egg/bag", NodeStatus.SUCCEEDED);
            f.assertStatuses(expected);
            assertEquals("pbj", f.node("PreparePicnic/pbj/make").decomposition().recipe().id());
            assertEquals("egg", f.node("PreparePicnic/egg/make").decomposition().recipe().id());
            // bag2[cut sandwich[bread4[;],bread3[;boiled sliced egg1,salt,pickles]]]
            Object pbj = f.runtime.get(f.runtime.get(f.engine.goal().self(), "pbj"), "contents");
            Object egg = f.runtime.get(f.runtime.get(f.engine.goal().self(), "egg"), "contents");
            assertEquals(true, f.runtime.toJava(f.runtime.get(pbj, "isCut")));
            assertEquals(true, f.runtime.toJava(f.runtime.get(egg, "isCut")));
            assertEquals(3, f.runtime.keys(f.runtime.get(f.runtime.get(egg, "bottom"), "addables")).size());
            assertTrue(f.events(EngineEvents.ScriptError.class).isEmpty(), f.events(EngineEvents.ScriptError.class)::toString);
        }
    }
}
