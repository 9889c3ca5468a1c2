package org.reknit.interaction;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.reknit.engine.Node;
import org.reknit.model.load.ModelLoader;
import org.reknit.repair.RepairAttempt;
import org.reknit.repair.RepairOptions;
import org.reknit.symbolic.PlannerBounds;

/** A breakdown inside a dialogue is repaired; the plan's steps are then asked of the user or proposed. */
class RepairInInteractionTest {
    @Test
    void thePlansUserStepIsAskedOfTheUserAndTheSystemsStepProposed() {
        var loaded = new ModelLoader().load(List.of(Path.of("models/errand.xml")));
        try (Interaction i = Interaction.open(loaded, InteractionOptions.sandboxed())) {
            i.task("Deliver", Map.of("door", new Interaction.Js("world.door")));
            Turn yes = i.yes();
            Reply.Repaired repaired = yes.replies().stream().filter(r -> r instanceof Reply.Repaired)
                    .map(Reply.Repaired.class::cast).findFirst().orElseThrow();
            assertEquals("Enter", repaired.broken().taskId());
            assertEquals(List.of("unlock(door)", "open(door)"), repaired.plan());
            assertEquals("open(door)", repaired.goal());
            assertEquals(org.reknit.engine.BreakdownKind.PRECONDITION, repaired.kind());
            assertTrue(repaired.why().contains("precondition"), repaired.why());

            Reply.Advice please = i.next().advice().orElseThrow();
            Reply.Advice.UserShouldDo user = assertInstanceOf(Reply.Advice.UserShouldDo.class, please);
            assertEquals("Unlock", user.task().taskId());
            assertTrue(user.task().isRepairStep(), "the user is asked to do the plan's step");

            Reply.Advice open = i.done(null, Map.of()).advice().orElseThrow();
            Reply.Advice.ProposeExecute system = assertInstanceOf(Reply.Advice.ProposeExecute.class, open);
            assertEquals("Open", system.task().taskId());
            assertTrue(system.task().isRepairStep());
        }
    }

    private static Interaction open(String model, InteractionOptions options) {
        return Interaction.open(new ModelLoader().load(List.of(Path.of("models", model))), options);
    }

    private static List<Reply.Repaired> repairs(Turn t) {
        return t.replies().stream().filter(r -> r instanceof Reply.Repaired).map(Reply.Repaired.class::cast).toList();
    }

    @Test
    void aBreakdownInAGoalOtherThanTheFirstIsRepairedInThatGoal() {
        try (Interaction i = open("errand.xml", InteractionOptions.sandboxed())) {
            i.eval("other = new Door('the back door')");
            i.eval("other.locked = false");
            i.eval("other.open = true");
            Node first = i.task("Deliver", Map.of("door", new Interaction.Js("other"))).task();
            Node second = i.task("Deliver", Map.of("door", new Interaction.Js("world.door"))).task();
            assertNotSame(first, second);
            Reply.Repaired r = repairs(i.yes()).get(0);
            assertSame(second, PlanTree.isRoot(r.broken().parent()) ? r.broken() : i.tree().topOf(r.broken()));
            assertTrue(r.plan().equals(List.of("unlock(door)", "open(door)")), r.plan().toString());
            assertTrue(first.children().stream().noneMatch(Node::isRepairStep), "the first goal is not touched");
        }
    }

    @Test
    void theSameStepIsRepairedAgainWhenTheWorldUndoesTheRepairUpToTheBound() {
        for (int maxRepairs : new int[]{10, 1}) {
            var options = InteractionOptions.sandboxed().withRepair(new RepairOptions(true, maxRepairs, 3, 2, PlannerBounds.DEFAULT, false));
            try (Interaction i = open("errand.xml", options)) {
                i.task("Deliver", Map.of("door", new Interaction.Js("world.door")));
                assertEquals(1, repairs(i.yes()).size());
                i.next();
                i.execute(null, Map.of());   // the person unlocks
                i.yes();                     // the robot opens
                i.eval("world.door.open = false"); // a draught shuts it before the robot goes through
                Turn again = i.next();
                if (maxRepairs > 1) {
                    Reply.Repaired second = repairs(again).get(0);
                    assertEquals("Enter", second.broken().taskId());
                    assertEquals(List.of("open(door)"), second.plan());
                    Reply.Advice.ProposeExecute open = assertInstanceOf(Reply.Advice.ProposeExecute.class, again.advice().orElseThrow());
                    assertEquals(2, open.task().repairNumber());
                } else {
                    Reply.NotRepaired no = again.replies().stream().filter(r -> r instanceof Reply.NotRepaired)
                            .map(Reply.NotRepaired.class::cast).findFirst().orElseThrow(() -> new AssertionError(again.replies()));
                    assertEquals(RepairAttempt.Why.TOO_MANY_REPAIRS, no.cause());
                    assertTrue(no.text().contains("could not repair"), no.text());
                    assertTrue(i.next().replies().stream().noneMatch(r -> r instanceof Reply.NotRepaired),
                            "a breakdown refused by the bounds is said once");
                }
            }
        }
    }

    @Test
    void aFailedStepIsRepairedAndThePlanRunsUnderIt() {
        try (Interaction i = open("printer.xml", InteractionOptions.sandboxed())) {
            i.task("Publish", Map.of("doc", new Interaction.Js("world.doc1"), "printer", new Interaction.Js("world.printer1")));
            i.eval("world.printer1.paper = 0");
            Turn yes = i.yes();
            assertTrue(yes.replies().stream().anyMatch(r -> r instanceof Reply.Failed), "CETask's \"Failed ...\" first");
            Reply.Repaired r = repairs(yes).get(0);
            assertEquals(org.reknit.engine.BreakdownKind.POSTCONDITION, r.kind());
            assertEquals("Print", r.broken().taskId());
            assertEquals(List.of("loadPaper(printer1)", "print(doc1,printer1)"), r.plan());
            assertEquals("LoadPaper", assertInstanceOf(Reply.Advice.ProposeExecute.class, yes.advice().orElseThrow()).task().taskId());
            for (int turn = 0; turn < 6 && !i.tree().isDone(i.tops().get(0)); turn++) {
                i.next();
                i.yes();
            }
            assertTrue(i.tree().isDone(i.tops().get(0)), i.status());
            assertEquals(Boolean.TRUE, i.runtime().toJava(i.eval("world.doc1.filed")));
        }
    }

    @Test
    void noApplicableRecipeIsRepaired() {
        try (Interaction i = open("tea.xml", InteractionOptions.sandboxed())) {
            i.task("MakeTea", Map.of());
            i.eval("world.kettle1.plugged = false");
            Reply.Repaired r = repairs(i.next()).get(0);
            assertEquals(org.reknit.engine.BreakdownKind.APPLICABILITY, r.kind());
            assertEquals(List.of("plugIn(kettle1)"), r.plan());
            for (int turn = 0; turn < 6 && !i.tree().isDone(i.tops().get(0)); turn++) {
                i.next();
                i.yes();
            }
            assertTrue(i.tree().isDone(i.tops().get(0)), i.status());
        }
    }

    @Test
    void modelsWithoutASymbolicLayerAreNotRepaired() {
        var loaded = new ModelLoader().loadString("m.xml", InteractionTest.MODEL);
        try (Interaction i = Interaction.open(loaded, InteractionOptions.sandboxed())) {
            i.task("Shop", Map.of("item", "milk"));
            assertTrue(i.next().replies().stream().noneMatch(r -> r instanceof Reply.Repaired));
        }
    }
}
