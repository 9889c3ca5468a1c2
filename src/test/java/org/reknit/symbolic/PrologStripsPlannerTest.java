package org.reknit.symbolic;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.reknit.symbolic.PlanResult.Status;

class PrologStripsPlannerTest {
    private final PrologStripsPlanner planner = new PrologStripsPlanner();

    private PlanResult plan(PlanningProblem p) {
        return planner.plan(p, PlannerBounds.DEFAULT);
    }

    private static void assertPlan(String expected, PlanResult r) {
        assertEquals(Status.FOUND, r.status(), r.toString());
        assertEquals(expected, r.plan().toString());
    }

    /** Operators s1..sn: s_i needs c(i-1) and adds c(i); only c0 holds at first. */
    private static PlanningProblem chain(int n, String goal) {
        List<OperatorSchema> ops = new java.util.ArrayList<>();
        for (int i = 1; i <= n; i++) ops.add(Strips.op("s" + i, "", "c" + (i - 1), "c" + i, ""));
        return Strips.problem(Strips.objects(), ops, "c0", goal);
    }

    @Test
    void aChainLongerThanTheBoundIsRefusedWithoutSearching() {
        PlanResult r = planner.plan(chain(10, "c10"), new PlannerBounds(8, 20_000, 2_000));
        assertEquals(Status.LIMIT_LENGTH, r.status(), r.toString());
        assertEquals(0, r.statesGenerated(), r.toString());
        assertTrue(r.detail().contains("at least 10 steps"), r.detail());
        assertEquals(10, planner.plan(chain(10, "c10"), new PlannerBounds(10, 20_000, 2_000)).plan().size());
    }

    @Test
    void landmarksBoundGoalsThatTheRelaxedGraphReachesEarly() {
        // three independent one-step goals: h_max says 1, the three unique producers say 3
        PlanningProblem p = Strips.problem(Strips.objects(),
                List.of(Strips.op("a", "", "", "ga", ""), Strips.op("b", "", "", "gb", ""), Strips.op("c", "", "", "gc", "")),
                "", "ga, gb, gc");
        PlanResult refused = planner.plan(p, new PlannerBounds(2, 20_000, 2_000));
        assertEquals(Status.LIMIT_LENGTH, refused.status(), refused.toString());
        assertEquals(0, refused.statesGenerated(), refused.toString());
        assertPlan("[a, b, c]", planner.plan(p, new PlannerBounds(3, 20_000, 2_000)));
    }

    @Test
    void doorIsUnlockedThenOpened() {
        assertPlan("[unlock(door1), open(door1)]", plan(Problems.door()));
    }

    @Test
    void threeDoorsTakeSixStepsInObjectOrder() {
        assertPlan("[unlock(door1), unlock(door2), unlock(door3), open(door1), open(door2), open(door3)]",
                plan(Problems.doors(3)));
    }

    @Test
    void blocksTowerIsReversedInSixSteps() {
        PlanResult r = plan(Problems.blocks(3));
        assertPlan("[unstack(b1,b2), putdown(b1), unstack(b2,b3), stack(b2,b1), pickup(b3), stack(b3,b2)]", r);
        assertTrue(PlanValidator.validate(Problems.blocks(3), r.plan()).ok());
    }

    @Test
    void blocksFourNeedsEightSteps() {
        assertEquals(8, plan(Problems.blocks(4)).plan().size());
    }

    @Test
    void derivedGoalIsPlannedThroughItsRule() {
        assertPlan("[unlock(door1), open(door1)]", plan(Problems.derivedDoor()));
    }

    @Test
    void derivedPredicateInAPreconditionGatesTheOperator() {
        PlanningProblem p = Problems.derivedDoorWalk();
        assertPlan("[unlock(door1), open(door1), walk(door1,lab)]", plan(p));
    }

    @Test
    void negativeGoalLiteralIsAchievedByDeleting() {
        PlanningProblem p = Strips.problem(Strips.objects("Door door1"),
                List.of(Strips.op("close", "d:Door", "open(?d)", "", "open(?d)"),
                        Strips.op("lock", "d:Door", "not open(?d), not locked(?d)", "locked(?d)", "")),
                "open(door1)", "not open(door1), locked(door1)");
        assertPlan("[close(door1), lock(door1)]", plan(p));
    }

    @Test
    void existentialGoalVariablePicksTheCheapestObject() {
        PlanningProblem p = Strips.problem(Strips.objects("Door door1 door2"), Problems.doorOperators(),
                "locked(door1)", "open(D)");
        assertPlan("[open(door2)]", plan(p));
    }

    @Test
    void existentialVariableSharedByTwoLiteralsMustAgree() {
        PlanningProblem p = Strips.problem(Strips.objects("Room a b c"),
                List.of(Strips.op("light", "r:Room", "not lit(?r)", "lit(?r)", "")),
                "dark(a), dark(b), lit(c)", "dark(R), lit(R)");
        assertPlan("[light(a)]", plan(p));
    }

    @Test
    void parametersOnlyInThePreconditionAreChosenByThePlanner() {
        assertPlan("[goto(hall,kitchen), goto(kitchen,lab), take(box,lab)]", plan(Problems.rooms()));
    }

    @Test
    void numbersWorkAsObjects() {
        PlanningProblem p = Strips.problem(Strips.objects("Level 1 2 3"),
                List.of(Strips.op("up", "a:Level b:Level", "level(?a), next(?a, ?b)", "level(?b)", "level(?a)")),
                "level(1), next(1, 2), next(2, 3)", "level(3)");
        assertPlan("[up(1,2), up(2,3)]", plan(p));
    }

    @Test
    void builtinInAPreconditionIsEvaluatedByProlog() {
        PlanningProblem p = Strips.problem(Strips.objects("Room a b"),
                List.of(Strips.op("go", "x:Room y:Room", "at(?x), \\=(?x, ?y)", "at(?y), moved", "at(?x)")),
                "at(a)", "moved");
        assertPlan("[go(a,b)]", plan(p));
    }

    @Test
    void goalAlreadyTrueGivesTheEmptyPlan() {
        PlanResult r = plan(Strips.problem(Strips.objects("Door door1"), Problems.doorOperators(), "open(door1)",
                "open(door1)"));
        assertPlan("[]", r);
        assertEquals(1, r.statesGenerated());
    }

    @Test
    void goalOfAnUnknownObjectIsUnreachableWithoutSearch() {
        PlanResult r = plan(Strips.problem(Strips.objects("Door door1"), Problems.doorOperators(), "locked(door1)",
                "open(door9)"));
        assertEquals(Status.NO_PLAN, r.status(), r.toString());
        assertEquals(0, r.statesGenerated());
    }

    @Test
    void goalNeedingAnUnobtainableFluentIsUnreachableWithoutSearch() {
        PlanningProblem p = Strips.problem(Strips.objects("Door door1"),
                List.of(Strips.op("unlock", "d:Door", "locked(?d), key(?d)", "", "locked(?d)"),
                        Strips.op("open", "d:Door", "not locked(?d), not open(?d)", "open(?d)", "")),
                "locked(door1), key(door2)", "open(door1), not locked(door1)");
        PlanResult r = plan(p);
        assertEquals(Status.NO_PLAN, r.status(), r.toString());
        assertEquals(0, r.statesGenerated());
    }

    @Test
    void negativePreconditionsAreIgnoredByTheRelaxationSoSearchProvesNoPlan() {
        PlanningProblem p = Strips.problem(Strips.objects("Door door1"),
                List.of(Strips.op("open", "d:Door", "not locked(?d), not open(?d)", "open(?d)", ""),
                        Strips.op("lock", "d:Door", "", "locked(?d)", "")),
                "locked(door1)", "open(door1)");
        PlanResult r = plan(p);
        assertEquals(Status.NO_PLAN, r.status(), r.toString());
        assertEquals(1, r.statesGenerated());
    }

    @Test
    void negativeGoalOnAnUndeletableAtomIsUnreachableWithoutSearch() {
        PlanResult r = plan(Strips.problem(Strips.objects("Door door1"), Problems.doorOperators(), "open(door1)",
                "not open(door1)"));
        assertEquals(Status.NO_PLAN, r.status(), r.toString());
        assertEquals(0, r.statesGenerated());
    }

    @Test
    void relaxedReachableButImpossibleGoalIsProvedByExhaustiveSearch() {
        PlanningProblem p = Strips.problem(Strips.objects("T t"),
                List.of(Strips.op("toA", "", "b", "a", "b"), Strips.op("toB", "", "a", "b", "a")),
                "a", "a, b");
        PlanResult r = plan(p);
        assertEquals(Status.NO_PLAN, r.status(), r.toString());
        assertEquals(2, r.statesGenerated());
    }

    @Test
    void lengthBoundIsReportedAsALimit() {
        PlanResult r = planner.plan(Problems.doors(3), new PlannerBounds(3, 20_000, 2_000));
        assertEquals(Status.LIMIT_LENGTH, r.status(), r.toString());
        assertTrue(r.plan().isEmpty());
    }

    @Test
    void stateBoundIsReportedAsALimit() {
        PlanResult r = planner.plan(Problems.blocks(4), new PlannerBounds(20, 5, 2_000));
        assertEquals(Status.LIMIT_STATES, r.status(), r.toString());
        assertTrue(r.statesGenerated() <= 5, r.toString());
    }

    @Test
    void timeBoundIsReportedAsALimit() {
        PlanResult r = planner.plan(Problems.doors(13), new PlannerBounds(40, 10_000_000, 150));
        assertEquals(Status.LIMIT_TIME, r.status(), r.toString());
    }

    @Test
    void aRuleThatLoopsForeverIsStoppedByTheClock() {
        PlanningProblem p = new PlanningProblem(Strips.objects("Door door1"), Problems.doorOperators(),
                Strips.state("locked(door1)"), Strips.literals("stuck(door1)"), "stuck(D) :- stuck(D).",
                Set.of("stuck/1"));
        PlanResult r = planner.plan(p, new PlannerBounds(8, 20_000, 200));
        assertEquals(Status.LIMIT_TIME, r.status(), r.toString());
        assertPlan("[unlock(door1), open(door1)]", plan(Problems.door()));
    }

    @Test
    void unknownPredicateInTheGoalIsRejected() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> plan(Strips.problem(
                Strips.objects("Door door1"), Problems.doorOperators(), "locked(door1)", "opne(door1)")));
        assertTrue(e.getMessage().contains("opne/1"), e.getMessage());
    }

    @Test
    void unknownPredicateInAPreconditionIsRejected() {
        PlanningProblem p = Strips.problem(Strips.objects("Door door1"),
                List.of(Strips.op("open", "d:Door", "unlocked(?d)", "open(?d)", "")), "", "open(door1)");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> plan(p));
        assertTrue(e.getMessage().contains("unlocked/1"), e.getMessage());
    }

    @Test
    void unknownPredicateInARuleIsRejected() {
        PlanningProblem p = new PlanningProblem(Strips.objects("Door door1"), Problems.doorOperators(),
                Strips.state("locked(door1)"), Strips.literals("passable(door1)"), "passable(D) :- opened(D).",
                Set.of("passable/1"));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> plan(p));
        assertTrue(e.getMessage().contains("opened/1"), e.getMessage());
    }

    @Test
    void derivedPredicateAsAnEffectIsRejected() {
        PlanningProblem p = new PlanningProblem(Strips.objects("Door door1"),
                List.of(Strips.op("force", "d:Door", "", "passable(?d)", "")), Strips.state(""),
                Strips.literals("passable(door1)"), "passable(D) :- open(D).", Set.of("passable/1"));
        assertThrows(IllegalArgumentException.class, () -> plan(p));
    }

    @Test
    void declaredFluentWithoutAtomsMayBeUsed() {
        PlanningProblem p = new PlanningProblem(Strips.objects("Door door1"), Problems.doorOperators(),
                Strips.state("locked(door1)"), Strips.literals("open(door1), not broken(door1)"), "", Set.of(),
                Set.of("broken/1"));
        assertPlan("[unlock(door1), open(door1)]", plan(p));
    }

    @Test
    void warmEngineForgetsThePreviousProblem() {
        assertPlan("[unlock(door1), open(door1)]", plan(Problems.derivedDoor()));
        assertTrue(planner.installedPredicates().contains("passable$d/2"), planner.installedPredicates().toString());
        assertPlan("[unlock(door1), open(door1)]", plan(Problems.door()));
        assertTrue(!planner.installedPredicates().contains("passable$d/2"), planner.installedPredicates().toString());
        assertPlan("[goto(hall,kitchen), goto(kitchen,lab), take(box,lab)]", plan(Problems.rooms()));
        assertEquals(plan(Problems.blocks(3)).plan(), plan(Problems.blocks(3)).plan());
    }

    @Test
    void irrelevantOperatorsDoNotEnlargeTheSearch() {
        PlanningProblem base = Problems.door();
        List<OperatorSchema> ops = new java.util.ArrayList<>(base.operators());
        ops.add(Strips.op("sing", "s:Song", "", "sung(?s)", ""));
        PlanningProblem noisy = new PlanningProblem(Strips.objects("Door door1", "Song s1 s2 s3 s4"), ops,
                base.initial(), base.goal(), "", Set.of());
        assertEquals(plan(base).statesGenerated(), plan(noisy).statesGenerated());
    }

    @Test
    void zeroLengthBoundStillRecognisesAGoalThatHolds() {
        PlanningProblem holds = Strips.problem(Strips.objects("Door door1"), Problems.doorOperators(), "open(door1)",
                "open(door1)");
        assertPlan("[]", planner.plan(holds, new PlannerBounds(0, 100, 1_000)));
        assertEquals(Status.LIMIT_LENGTH, planner.plan(Problems.door(), new PlannerBounds(0, 100, 1_000)).status());
    }

    @Test
    void twoInstancesAgreeAndMayRunInParallel() throws Exception {
        PrologStripsPlanner other = new PrologStripsPlanner();
        java.util.concurrent.ExecutorService pool = java.util.concurrent.Executors.newFixedThreadPool(2);
        try {
            java.util.concurrent.Future<PlanResult> a = pool.submit(() -> planner.plan(Problems.blocks(4)));
            java.util.concurrent.Future<PlanResult> b = pool.submit(() -> other.plan(Problems.blocks(4)));
            assertEquals(a.get().plan(), b.get().plan());
            assertEquals(8, a.get().plan().size());
        } finally {
            pool.shutdownNow();
        }
    }

    @Test
    void realNumbersMatchWhateverTheirSpelling() {
        PlanningProblem p = Strips.problem(Strips.objects("Level 2.50 3"),
                List.of(Strips.op("up", "a:Level b:Level", "level(?a)", "level(?b)", "level(?a)")),
                "level(2.50)", "level(3)");
        assertPlan("[up(2.50,3)]", plan(p));
        PlanningProblem back = Strips.problem(Strips.objects("Level 2.50 3"),
                List.of(Strips.op("up", "a:Level b:Level", "level(?a)", "level(?b)", "level(?a)")),
                "level(3)", "level(2.5)");
        assertPlan("[up(3,2.50)]", plan(back));
    }

    @Test
    void warmUpLeavesThePlannerReadyForAnyProblem() {
        assertEquals(planner, planner.warmUp());
        assertPlan("[goto(hall,kitchen), goto(kitchen,lab), take(box,lab)]", plan(Problems.rooms()));
    }

    @Test
    void rulesThatDoNotParseAreRejected() {
        PlanningProblem p = new PlanningProblem(Strips.objects("Door door1"), Problems.doorOperators(),
                Strips.state("locked(door1)"), Strips.literals("passable(door1)"), "passable(D) :- open(D), .",
                Set.of("passable/1"));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> plan(p));
        assertTrue(e.getMessage().startsWith("rules:"), e.getMessage());
    }

    @Test
    void anErrorRaisedByARuleIsReportedNotMistakenForNoPlan() {
        PlanningProblem p = new PlanningProblem(Strips.objects("Door door1"), Problems.doorOperators(),
                Strips.state("locked(door1)"), Strips.literals("bad(door1)"), "bad(D) :- open(D), N is D + 1, N > 0.",
                Set.of("bad/1"));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> plan(p));
        assertTrue(e.getMessage().contains("rules"), e.getMessage());
        assertPlan("[unlock(door1), open(door1)]", plan(Problems.door()));
    }

    @Test
    void rulesCannotReachFilesOrJava() {
        for (String rule : List.of("passable(D) :- open(D), write(D).", "passable(D) :- consult('x.pl'), open(D).",
                "passable(D) :- java_object('java.lang.Object', [], _), open(D).")) {
            PlanningProblem p = new PlanningProblem(Strips.objects("Door door1"), Problems.doorOperators(),
                    Strips.state("locked(door1)"), Strips.literals("passable(door1)"), rule, Set.of("passable/1"));
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> plan(p), rule);
            assertTrue(e.getMessage().contains("unknown predicate"), e.getMessage());
        }
    }
}
