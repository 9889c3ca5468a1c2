package org.reknit.engine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.reknit.script.ScriptPolicy;

/**
 * The rest of the comparable Disco transcripts (docs/ENGINE.md lists them and the rule), through the API as
 * {@link EngineTranscriptTest} does: the host plays the user's part, and the test checks the end state the log
 * shows. Disco's agent ends its turn after an utterance; where the log's user acts between two of the agent's
 * utterances, the test stops the run at the same place.
 */
class EngineTranscriptMoreTest {
    private static EngineFixture test() {
        return EngineFixture.corpus(ScriptPolicy.sandboxed(), "disco/Disco.xml", "disco/Test.xml");
    }

    /** Steps until a primitive of the task ran (the agent's turn ended) or the run stopped; the last result. */
    private static StepResult runUntilExecuted(EngineFixture f, String taskId) {
        for (int i = 0; i < 1_000; i++) {
            StepResult r = f.engine.step();
            if (r instanceof StepResult.Executed e && e.node().taskId().equals(taskId)) return r;
            if (!(r instanceof StepResult.Executed) && !(r instanceof StepResult.Progressed)) return r;
        }
        throw new AssertionError("no end after 1,000 steps\n" + f.tree());
    }

    private static Node waiting(StepResult r, String path, EngineFixture f) {
        StepResult.Waiting w = assertInstanceOf(StepResult.Waiting.class, r, f::tree);
        assertEquals(path, w.node().path(), w.reason());
        return w.node();
    }

    private static String text(EngineFixture f, Node n) {
        return String.valueOf(f.runtime.toJava(f.runtime.get(n.self(), "text")));
    }

    @Test
    void animals1TheAgentAnswersTheAnimalMentioned() {
        String say = "edu.wpi.disco.lang.Say";
        for (String[] c : List.of(new String[] {"cat", "I like cats, too."}, new String[] {"dog", "Dogs are man's best friend!"})) {
            try (EngineFixture f = EngineFixture.corpus(ScriptPolicy.sandboxed(), "disco/Disco.xml", "disco/Animals.xml")) {
                f.start("_talk");
                runUntilExecuted(f, say);                                    // "Agent says "Let's talk about animals.""
                f.runtime.runGlobal("mentioned = '" + c[0] + "'", "user");   // "eval mentioned = 'cat'", "next"
                assertEquals(new StepResult.Finished(true), f.run(), f::tree);
                List<Node> said = f.engine.executed();
                assertEquals(2, said.size(), f::tree);
                assertEquals("Let's talk about animals", text(f, said.get(0)));
                assertEquals(c[1], text(f, said.get(1)));
                assertEquals(NodeStatus.DONE, f.engine.goal().status());
                assertEquals(NodeStatus.DONE, f.node("_talk/__talk_ref").status());
            }
        }
        // "horse": none of the animals, so the tree recurses into _talk and says its first line again; "turtle" then.
        try (EngineFixture f = EngineFixture.corpus(ScriptPolicy.sandboxed(), "disco/Disco.xml", "disco/Animals.xml")) {
            f.start("_talk");
            runUntilExecuted(f, say);
            f.runtime.runGlobal("mentioned = 'horse'", "user");
            runUntilExecuted(f, say);                                        // "Agent says "Let's talk about animals.""
            f.runtime.runGlobal("mentioned = 'turtle'", "user");
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);   // "Agent says "My turtles always died.""
            List<String> said = f.engine.executed().stream().map(n -> text(f, n)).toList();
            assertEquals(List.of("Let's talk about animals", "Let's talk about animals", "My turtles always died."), said);
            assertEquals(NodeStatus.DONE, f.node("_talk/__talk_ref/_d4e9_step").status());
            assertEquals(NodeStatus.DONE, f.engine.goal().status());
        }
    }

    @Test
    void default1TheTaskDefaultComesBackWhenTheValueIsRemoved() {
        try (EngineFixture f = test()) {
            f.start("Default");
            // "One of us should execute Default on 5." (Reknit applies the task binding when the walk first visits it.)
            assertInstanceOf(StepResult.Waiting.class, f.engine.step(), f::tree);
            assertEquals(5.0, f.slot("Default", "input1"));
            Node goal = f.engine.goal();
            f.runtime.put(goal.self(), "input1", f.runtime.fromJava(7.0));
            // "next": Disco asks who should execute Default on 7: the value given stays; input2 is still missing.
            assertInstanceOf(StepResult.Waiting.class, f.engine.step(), f::tree);
            assertEquals(7.0, f.slot("Default", "input1"));
        }
        try (EngineFixture f = test()) {
            f.start("Default");
            Node goal = f.engine.goal();
            f.runtime.put(goal.self(), "input1", f.runtime.fromJava(7.0));
            f.runtime.remove(goal.self(), "input1");
            f.runtime.put(goal.self(), "input2", f.runtime.fromJava(9.0));
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);   // "Agent execute Default on 5 and 9."
            assertEquals(List.of("Default"), f.executedTasks());
            assertEquals(5.0, f.slot("Default", "input1"));
            assertEquals(9.0, f.slot("Default", "input2"));
            assertEquals(NodeStatus.DONE, goal.status());
        }
    }

    @Test
    void deleteSlot1AValueGivenToTheStepFlowsUpToTheGoal() {
        try (EngineFixture f = test()) {
            f.start("BindingsDelete");
            f.engine.step();
            Node prim = f.node("BindingsDelete/step");
            f.runtime.put(prim.self(), "input", f.runtime.fromJava(2.0));
            f.engine.propagateBindings(f.engine.goal());
            // "[Achieve BindingsDelete on 2] / [Execute BindingsDeletePrim on 2] -live": input to input, upward.
            assertEquals(2.0, f.slot("BindingsDelete", "input"));
            assertEquals(NodeStatus.LIVE, prim.status());
            // "removeSlotValue("input")": CETask retracts the value along the binding too ("[Achieve BindingsDelete]");
            // Reknit has no retraction: the goal keeps 2 and gives it back (docs/ENGINE.md, differences).
            f.runtime.remove(prim.self(), "input");
            f.engine.propagateBindings(f.engine.goal());
            assertEquals(2.0, f.slot("BindingsDelete", "input"));
            assertEquals(2.0, f.slot("BindingsDelete/step", "input"));
        }
    }

    @Test
    void enum2TheAgentExecutesChooseFlavorOnTheFlavorTheUserGives() {
        try (EngineFixture f = EngineFixture.corpus(ScriptPolicy.trusting(), "disco/Disco.xml", "disco/Test.xml")) {
            f.start("ChooseFlavor");
            // "Who should execute ChooseFlavor?" "You should." "What is the ChooseFlavor flavor?"
            Node goal = waiting(f.engine.step(), "ChooseFlavor", f);
            f.runtime.put(goal.self(), "external", f.runtime.fromJava(false));
            f.runtime.put(goal.self(), "flavor", f.runtime.evalGlobal("Flavor.ENUM.Vanilla", "user"));   // "Vanilla."
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);   // "[vanilla chosen!]" "Agent execute ChooseFlavor on vanilla."
            assertEquals(List.of("ChooseFlavor"), f.executedTasks());
            assertEquals("vanilla", f.runtime.toJava(f.runtime.get(f.runtime.get(goal.self(), "flavor"), "format")));
            assertEquals(NodeStatus.DONE, goal.status());
        }
    }

    @Test
    void enum3TheAgentExecutesTheBooleanTaskOnTrue() {
        try (EngineFixture f = test()) {
            f.start("TestBooleanInput");
            Node goal = waiting(f.engine.step(), "TestBooleanInput", f);     // "What is the TestBooleanInput input?"
            f.runtime.put(goal.self(), "external", f.runtime.fromJava(false));   // "You should execute TestBooleanInput."
            f.runtime.put(goal.self(), "input", f.runtime.fromJava(true));   // "True."
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);   // "Agent execute TestBooleanInput on true."
            assertEquals(List.of("TestBooleanInput"), f.executedTasks());
            assertEquals(true, f.slot("TestBooleanInput", "input"));
            assertEquals(NodeStatus.DONE, goal.status());
        }
    }

    @Test
    void how1TheUserChoosesIntBCAndIsAskedToExecuteIntC() {
        try (EngineFixture f = test()) {
            f.start("IntA");
            assertTrue(f.engine.chooseRecipe(f.engine.goal(), "IntBC").taken());   // "Let's achieve IntA by IntBC."
            // "Please execute IntC." (the steps are unordered; C is the user's, B is not decomposed yet)
            StepResult r = f.run();
            assertInstanceOf(StepResult.Waiting.class, r, f::tree);
            assertEquals("IntBC", f.engine.goal().decomposition().recipe().id());
            assertEquals(NodeStatus.LIVE, f.node("IntA/c").status());
            assertEquals(true, f.slot("IntA/c", "external"));
            assertEquals(List.of(), f.executedTasks());
        }
    }

    /** Library: "Let's borrow a library book." The user goes to the library and names the book (a JS expression). */
    private static void borrowing(EngineFixture f, String book) {
        f.start("Borrow");
        waiting(f.run(), "Borrow/go", f);                                    // "Dude, better get to the library quick, ..."
        f.engine.report("GoToLibrary", Map.of());                            // "done": "User go to the library."
        assertInstanceOf(StepResult.Waiting.class, f.run(), f::tree);        // "What book are you looking for?"
        f.runtime.put(f.engine.goal().self(), "book", f.runtime.evalGlobal(book, "user"));
    }

    @Test
    void library3TheUserGoesAndTakesTheAgentLooksUpAndChecksOut() {
        try (EngineFixture f = EngineFixture.corpus(ScriptPolicy.trusting(), "disco/Disco.xml", "disco/Library.xml")) {
            borrowing(f, "new Book('Sawyer', 'Mindscan')");
            Node take = waiting(f.run(), "Borrow/choose/take", f);           // "Please take Mindscan from Shelf 2."
            assertEquals("Shelf 2", f.slot("Borrow/choose/take", "location"));
            assertEquals(NodeStatus.SUCCEEDED, f.node("Borrow/choose/lookup").status());
            assertInstanceOf(DoneResult.Explained.class, f.engine.report("TakeFromShelf", Map.of()));
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);   // "[Mindscan checked out!]"
            assertEquals(List.of("LookupInCatalog", "CheckOut"), f.executedTasks());
            Map<String, NodeStatus> expected = new LinkedHashMap<>();
            expected.put("Borrow", NodeStatus.DONE);
            expected.put("Borrow/go", NodeStatus.DONE);
            expected.put("Borrow/choose", NodeStatus.DONE);
            expected.put("Borrow/choose/lookup", NodeStatus.SUCCEEDED);
            expected.put("Borrow/choose/take", NodeStatus.DONE);
            expected.put("Borrow/check", NodeStatus.DONE);
            f.assertStatuses(expected);
            assertEquals(NodeStatus.DONE, take.status());
        }
    }

    @Test
    void library4TheCatalogFailsAndTheSearchEngineFindsAnotherBook() {
        try (EngineFixture f = EngineFixture.corpus(ScriptPolicy.trusting(), "disco/Disco.xml", "disco/Library.xml")) {
            borrowing(f, "new Book('Brin', 'The Uplift War')");
            // "Agent look The Uplift War up in the catalog." fails; ChooseBook is retried by a search engine;
            // "Who should use the search engine?" "You should." "What is the search query?" "Heinlein".
            Node search = waiting(f.run(), "Borrow/choose/search", f);
            f.runtime.put(search.self(), "query", f.runtime.fromJava("Heinlein"));
            waiting(f.run(), "Borrow/choose/take", f);                       // "Please take Stranger in a Strange Land from Shelf 1."
            assertEquals("Shelf 1", f.slot("Borrow/choose/take", "location"));
            f.engine.report("TakeFromShelf", Map.of());
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);   // "[Stranger in a Strange Land checked out!]"
            assertEquals(List.of("LookupInCatalog", "UseSearchEngine", "CheckOut"), f.executedTasks());
            Node choose = f.node("Borrow/choose");
            assertEquals("alternative", choose.decomposition().recipe().id());
            // "[Choose The Uplift War using the catalog] -failed / Agent look The Uplift War up in the catalog. -failed"
            assertEquals("initial", choose.history().get(0).recipe().id());
            assertEquals(NodeStatus.FAILED, choose.history().get(0).children().get(0).status());
            Map<String, NodeStatus> expected = new LinkedHashMap<>();
            expected.put("Borrow", NodeStatus.DONE);
            expected.put("Borrow/choose", NodeStatus.DONE);
            expected.put("Borrow/choose/search", NodeStatus.SUCCEEDED);
            expected.put("Borrow/choose/take", NodeStatus.DONE);
            expected.put("Borrow/check", NodeStatus.DONE);
            f.assertStatuses(expected);
            assertEquals("Stranger in a Strange Land",
                    f.runtime.toJava(f.runtime.get(f.runtime.get(f.node("Borrow/check").self(), "book"), "title")));
        }
    }

    @Test
    void optional2NoToTheFirstOptionalStepYesToTheSecond() {
        try (EngineFixture f = test()) {
            f.engine.askAboutOptionalSteps(true);
            f.start("Optional2");
            Node s1 = waiting(f.run(), "Optional2/s1", f);                   // "Should we achieve Optional2_1?" "No."
            assertTrue(f.engine.reject(s1).taken());
            Node s2 = waiting(f.run(), "Optional2/s2", f);                   // "Should we achieve Optional2_2?" "Yes."
            assertTrue(f.engine.accept(s2));
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);   // "Agent says "Test.""
            assertEquals(List.of("Test"), f.engine.executed().stream().map(n -> text(f, n)).toList());
            assertEquals(NodeStatus.PASSED, s1.status());
            assertEquals(NodeStatus.DONE, s2.status());
            assertEquals(NodeStatus.DONE, f.engine.goal().status());
        }
    }

    @Test
    void pointing1TheRobotPointsWhereTheUserPointedUntilThePlayIsDone() {
        try (EngineFixture f = EngineFixture.corpus(ScriptPolicy.sandboxed(), "disco/Disco.xml", "disco/Pointing.xml")) {
            f.start("PointingGame");                                         // "Let's play the pointing game."
            List<String> who = new ArrayList<>();
            for (String plate : List.of("Blue", "Red")) {
                StepResult.Waiting w = assertInstanceOf(StepResult.Waiting.class, f.run(), f::tree);   // "Please point at a plate."
                assertEquals("PlayerPoint", w.node().taskId());
                assertInstanceOf(DoneResult.Explained.class, f.engine.report("PlayerPoint", Map.of("plate", f.runtime.evalGlobal(plate, "user"))));
                who.add("user PlayerPoint " + plate);
            }
            assertInstanceOf(StepResult.Waiting.class, f.run(), f::tree);
            f.runtime.runGlobal("donePlaying = true", "user");
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);   // "Agent says "Thanks for playing with me!""
            assertEquals(List.of("edu.wpi.disco.lang.Say$Agent", "RobotPoint", "RobotPoint", "edu.wpi.disco.lang.Say$Agent"),
                    f.executedTasks());
            assertEquals("blue", f.runtime.toJava(f.runtime.get(f.runtime.get(f.node("PointingGame/play/round/robot").self(), "plate"), "color")));
            assertEquals("red", f.runtime.toJava(f.runtime.get(f.runtime.get(f.node("PointingGame/play/continue/round/robot").self(), "plate"), "color")));
            Map<String, NodeStatus> expected = new LinkedHashMap<>();
            expected.put("PointingGame", NodeStatus.DONE);
            expected.put("PointingGame/play", NodeStatus.SUCCEEDED);
            expected.put("PointingGame/play/round", NodeStatus.DONE);
            expected.put("PointingGame/play/round/player", NodeStatus.DONE);
            expected.put("PointingGame/play/round/robot", NodeStatus.DONE);
            // "[Play]" and the third "[Play a round]" with no flag: the outer Play finished without them.
            expected.put("PointingGame/play/continue", NodeStatus.PASSED);
            expected.put("PointingGame/play/continue/round", NodeStatus.DONE);
            expected.put("PointingGame/play/continue/continue", NodeStatus.PASSED);
            expected.put("PointingGame/play/continue/continue/round", NodeStatus.PASSED);
            expected.put("PointingGame/signoff", NodeStatus.DONE);
            f.assertStatuses(expected);
            assertEquals(2, who.size());
        }
    }

    @Test
    void private1TheUsersPrivateStepGetsTheValueAndTheUserDoesIt() {
        try (EngineFixture f = test()) {
            f.start("PrivateTop");
            Node p = assertInstanceOf(StepResult.Waiting.class, f.run(), f::tree).node();   // "Please execute Private."
            f.runtime.put(p.self(), "input1", f.runtime.fromJava(7.0));     // the system sets input1 to 7; "Yes."
            assertInstanceOf(StepResult.Waiting.class, f.run(), f::tree);    // "Please execute Private on 7."
            assertInstanceOf(DoneResult.Explained.class, f.engine.report("Private", Map.of()));   // "User execute Private on 7."
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            assertEquals(List.of(), f.executedTasks());
            assertEquals(7.0, f.slot(p.path(), "input1"));
            assertEquals(NodeStatus.DONE, p.status());
            assertEquals(NodeStatus.DONE, f.engine.goal().status());
        }
    }

    @Test
    void team1TheCharactersAreThereSoWatsonSaysReadyKevinShootsAndTheStrategyIsAddedAgain() {
        try (EngineFixture f = EngineFixture.corpus(ScriptPolicy.sandboxed(), "disco/Disco.xml", "disco/Team.xml")) {
            // The init script asked Disco to add _Strategy1 ("[ ] -live"); the game puts the characters in place first.
            f.runtime.runGlobal("setLocation(Character.KEVIN, Location.DOORWAY); setLocation(Character.WATSON, Location.DOORWAY);"
                    + " setLocation(Character.LILY, Location.ARCH);", "game");
            f.start("_Strategy1");
            // "next": "Watson says "Ready!"." "Kevin shoots monster1." "execute AddTop on _Strategy1.": the GoTos hold already.
            assertEquals(new StepResult.Finished(true), f.run(), f::tree);
            assertEquals(List.of("Say", "Shoot", "AddTop"), f.executedTasks());
            for (String go : List.of("kevinGo", "watsonGo", "lilyGo")) {
                assertEquals(NodeStatus.SUCCEEDED, f.node("_Strategy1/" + go).status(), go);
            }
            assertEquals(NodeStatus.DONE, f.engine.goal().status());
            assertEquals("_Strategy1,_Strategy1", f.js("$disco.added.join(',')"));
            // The second top the AddTop asked for, as Disco starts it: a host runs it on an engine of its own over
            // the same world. Kevin was moved by the shot: "Character Kevin starts toward (100.0, 200.0, 0.0)."
            Engine second = new Engine(f.loaded.modelSet(), f.runtime, f.events, EngineOptions.defaults());
            second.start(f.loaded.modelSet().findById("_Strategy1"), Map.of());
            StepResult r = second.step();
            for (int i = 0; i < 100 && (r instanceof StepResult.Executed || r instanceof StepResult.Progressed); i++) r = second.step();
            StepResult.Waiting w = assertInstanceOf(StepResult.Waiting.class, r);
            assertEquals("_Strategy1/kevinGo/arrived", w.node().path(), w.reason());
            assertEquals(List.of("SetDestination"), second.executed().stream().map(Node::taskId).toList());
            assertEquals(NodeStatus.STARTED, second.goal().children().get(0).status());
            assertEquals(NodeStatus.SUCCEEDED, second.goal().children().get(1).status());
            assertEquals(NodeStatus.SUCCEEDED, second.goal().children().get(2).status());
            assertEquals(NodeStatus.BLOCKED, second.goal().children().get(3).status());
        }
    }
}
