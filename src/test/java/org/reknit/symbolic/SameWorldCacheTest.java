package org.reknit.symbolic;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.reknit.model.Literal;

/**
 * The planner keeps per-world data (vocabulary, relevance index, rules, ground tasks) between calls on one
 * world; answers must be those of a fresh planner, on the same world and after any change of the world.
 */
class SameWorldCacheTest {
    private static final PlannerBounds BOUNDS = PlannerBounds.DEFAULT;

    private static final String RULES = "passable(D) :- open(D), \\+ locked(D).";

    private static List<OperatorSchema> operators(boolean unlockOpens) {
        List<OperatorSchema> ops = new ArrayList<>();
        ops.add(unlockOpens ? Strips.op("unlock", "d:Door", "locked(?d)", "open(?d)", "locked(?d)")
                : Strips.op("unlock", "d:Door", "locked(?d)", "", "locked(?d)"));
        ops.add(Strips.op("open", "d:Door", "not locked(?d), not open(?d)", "open(?d)", ""));
        ops.add(Strips.op("enter", "d:Door", "passable(?d)", "inside(?d)", ""));
        return ops;
    }

    /** Two locked doors; entering needs the derived passable/1; inside/1 is declared. */
    private static PlanningProblem world(String doors, List<OperatorSchema> ops, String init, String rules) {
        return new PlanningProblem(Strips.objects("Door " + doors), ops, Strips.state(init), List.of(), rules,
                Set.of("passable/1"), Set.of("inside/1"));
    }

    private static PlanningProblem base() {
        return world("door1 door2", operators(false), "locked(door1), locked(door2)", RULES);
    }

    private static final List<List<Literal>> GOALS = List.of(
            Strips.literals("inside(door1)"),                        // A: derived precondition
            Strips.literals("open(door2), not locked(door1)"),      // B: ground fluents (Java goal test)
            Strips.literals("inside(door1)"),                        // A again
            Strips.literals("open(D), not locked(E)"),              // existential, in Prolog
            Strips.literals("passable(door2)"),                      // derived goal
            Strips.literals("open(door1), open(door2), inside(door2)"),
            Strips.literals("inside(door1)"));                       // A once more

    private static String answer(PlanResult r) {
        return r.status() + " " + r.plan() + " states=" + r.statesGenerated() + " " + r.detail();
    }

    private static void assertLikeFresh(PrologStripsPlanner warm, PlanningProblem p) {
        String expected = answer(new PrologStripsPlanner().plan(p, BOUNDS));
        assertEquals(expected, answer(warm.plan(p, BOUNDS)), "goal " + p.goal() + " on " + p.operators());
    }

    private static void askAll(PrologStripsPlanner warm, PlanningProblem world) {
        for (List<Literal> goal : GOALS) assertLikeFresh(warm, world.withInitialAndGoal(world.initial(), goal));
    }

    @Test
    void goalsABAOnOneWorldAndOnChangedWorldsAnswerAsAFreshPlanner() {
        PrologStripsPlanner warm = new PrologStripsPlanner();
        PlanningProblem base = base();
        List<PlanningProblem> worlds = List.of(
                base,
                world("door1 door2", operators(true), "locked(door1), locked(door2)", RULES), // one operator different
                base,
                base.withInitialAndGoal(Strips.state("locked(door1)"), List.of()),            // one initial atom different
                base,
                world("door1 door2", operators(false), "locked(door1), locked(door2)", "passable(D) :- open(D)."),
                world("door1 door2 door3", operators(false), "locked(door1), locked(door2)", RULES),
                new PlanningProblem(base.objectsByType(), base.operators(), base.initial(), List.of(), RULES,
                        Set.of("passable/1"), Set.of()),                                         // inside/1 no longer declared
                world("door1 door2", operators(false), "locked(door1), locked(door2)", RULES),  // equal to base, not identical
                base);
        for (PlanningProblem w : worlds) {
            if (w.declaredFluents().isEmpty()) {
                // inside/1 is then unknown unless an effect names it: enter adds it, so the goals stay legal
                assertTrue(w.operators().stream().anyMatch(op -> op.name().equals("enter")));
            }
            askAll(warm, w);
        }
    }

    @Test
    void groundingsAreReusedAcrossWorldsOfOneModelAndRedoneWhenTheirObjectsOrVocabularyDiffer() {
        PrologStripsPlanner warm = new PrologStripsPlanner();
        PlanningProblem base = base();
        askAll(warm, base);
        long grounded = warm.schemasGrounded();
        assertEquals(3, grounded); // unlock, open, enter
        // the next breakdowns of one model: other states, nothing grounded again, the answers a fresh planner's
        askAll(warm, base.withInitialAndGoal(Strips.state("locked(door2)"), List.of()));
        askAll(warm, world("door1 door2", operators(false), "open(door1), locked(door2)", RULES));
        assertEquals(grounded, warm.schemasGrounded());
        // a door more: grounded again (the door1/door2 grounding would never open door3)
        PlanningProblem three = world("door1 door2 door3", operators(false), "locked(door3)", RULES);
        PlanResult r = warm.plan(three.withInitialAndGoal(three.initial(), Strips.literals("open(door3)")), BOUNDS);
        assertEquals("[unlock(door3), open(door3)]", r.plan().toString());
        assertTrue(warm.schemasGrounded() > grounded);
        // the doors in the other order: grounded again, since the order decides which shortest plan is found
        grounded = warm.schemasGrounded();
        askAll(warm, world("door2 door1", operators(false), "locked(door1), locked(door2)", RULES));
        assertTrue(warm.schemasGrounded() > grounded);
        // passable/1 a fluent rather than derived: enter's precondition moves from Prolog to Java, grounded again
        grounded = warm.schemasGrounded();
        askAll(warm, new PlanningProblem(base.objectsByType(), base.operators(), Strips.state("locked(door1), passable(door2)"),
                List.of(), "", Set.of(), Set.of("inside/1", "passable/1")));
        assertTrue(warm.schemasGrounded() > grounded);
        // the first world again: its groundings are still kept
        grounded = warm.schemasGrounded();
        askAll(warm, base);
        assertEquals(grounded, warm.schemasGrounded());
    }

    @Test
    void theSameGoalTwiceInARowAndAlternatingWorlds() {
        PrologStripsPlanner warm = new PrologStripsPlanner();
        PlanningProblem a = base();
        PlanningProblem b = world("door1 door2", operators(true), "locked(door1), locked(door2)", RULES);
        for (int i = 0; i < 3; i++) {
            for (List<Literal> goal : GOALS) {
                assertLikeFresh(warm, a.withInitialAndGoal(a.initial(), goal));
                assertLikeFresh(warm, a.withInitialAndGoal(a.initial(), goal));
                assertLikeFresh(warm, b.withInitialAndGoal(b.initial(), goal));
            }
        }
    }

    @Test
    void errorsAreReportedEveryTimeAndLeaveNothingStale() {
        PrologStripsPlanner warm = new PrologStripsPlanner();
        PlanningProblem base = base();
        askAll(warm, base);
        // an unknown goal predicate on a cached world: rejected each time
        PlanningProblem badGoal = base.withInitialAndGoal(base.initial(), Strips.literals("broken(door1)"));
        for (int i = 0; i < 2; i++) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> warm.plan(badGoal, BOUNDS));
            assertTrue(e.getMessage().contains("broken/1"), e.getMessage());
        }
        askAll(warm, base);
        // a malformed world (unknown precondition predicate): rejected each time, never kept
        List<OperatorSchema> ops = new ArrayList<>(operators(false));
        ops.add(Strips.op("kick", "d:Door", "angry", "open(?d)", ""));
        PlanningProblem badWorld = world("door1 door2", ops, "locked(door1), locked(door2)", RULES)
                .withInitialAndGoal(base.initial(), Strips.literals("open(door1)"));
        for (int i = 0; i < 2; i++) assertThrows(IllegalArgumentException.class, () -> warm.plan(badWorld, BOUNDS));
        askAll(warm, base);
        // the same world without the rules' predicate declared: the rule is rejected
        PlanningProblem badRules = new PlanningProblem(base.objectsByType(), base.operators(), base.initial(),
                Strips.literals("open(door1)"), "passable(D) :- ajar(D).", Set.of("passable/1"), Set.of("inside/1"));
        assertThrows(IllegalArgumentException.class, () -> warm.plan(badRules, BOUNDS));
        askAll(warm, base);
    }

    @Test
    void relevancePruningStillDependsOnTheGoal() {
        PrologStripsPlanner warm = new PrologStripsPlanner();
        PlanningProblem base = base();
        // open(door2) needs neither enter nor the rules: fewer states than a goal that needs them all
        PlanResult narrow = warm.plan(base.withInitialAndGoal(base.initial(), Strips.literals("open(door2)")), BOUNDS);
        PlanResult wide = warm.plan(base.withInitialAndGoal(base.initial(), Strips.literals("inside(door2)")), BOUNDS);
        PlanResult again = warm.plan(base.withInitialAndGoal(base.initial(), Strips.literals("open(door2)")), BOUNDS);
        assertEquals("[unlock(door2), open(door2)]", narrow.plan().toString());
        assertEquals("[unlock(door2), open(door2), enter(door2)]", wide.plan().toString());
        assertEquals(answer(narrow).replaceAll(" states=.*", ""), answer(again).replaceAll(" states=.*", ""));
        assertEquals(narrow.statesGenerated(), again.statesGenerated());
    }

    @Test
    void moreRelevanceSetsThanTheTaskCacheKeeps() {
        // f0..f(n): set_k needs f(k-1) and adds f(k); goal f(k) keeps set_1..set_k, a different task per k
        int n = PlanningWorld.MAX_TASKS + 8;
        List<OperatorSchema> ops = new ArrayList<>();
        for (int k = 1; k <= n; k++) ops.add(Strips.op("set" + k, "", "f" + (k - 1), "f" + k, ""));
        PlanningProblem world = Strips.problem(Strips.objects(), ops, "f0", "f1");
        PrologStripsPlanner warm = new PrologStripsPlanner();
        PlannerBounds bounds = new PlannerBounds(n + 1, 10_000, 10_000);
        for (int round = 0; round < 2; round++) {
            for (int k = 1; k <= n; k += 1 + round) {
                PlanningProblem p = world.withInitialAndGoal(world.initial(), Strips.literals("f" + k));
                PlanResult r = warm.plan(p, bounds);
                assertEquals(answer(new PrologStripsPlanner().plan(p, bounds)), answer(r));
                assertEquals(k, r.plan().size());
            }
        }
    }
}
