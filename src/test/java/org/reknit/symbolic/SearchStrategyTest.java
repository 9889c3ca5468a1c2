package org.reknit.symbolic;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.reknit.symbolic.PlanResult.Status;

/**
 * Breadth-first and A* with h_max on the classical domains of the benchmark, and A*'s bounds. The optimal
 * lengths of the classical problems are those pyperplan and Fast Downward find (scripts/bench-planner).
 */
class SearchStrategyTest {
    private static final PlannerBounds ROOMY = new PlannerBounds(60, 1_000_000, 120_000);
    private final PrologStripsPlanner bfs = new PrologStripsPlanner();
    private final PrologStripsPlanner astar = new PrologStripsPlanner(SearchStrategy.ASTAR_HMAX);

    private static Map<String, Object[]> classics() {
        return Map.of(
                "doors4", new Object[] {Problems.doors(4), 8},
                "blocks5", new Object[] {Problems.blocks(5), 10},
                "gripper4", new Object[] {ClassicProblems.gripper(4), 11},
                "ferry3x3", new Object[] {ClassicProblems.ferry(3, 3), 9},
                "logistics2x2", new Object[] {ClassicProblems.logistics(2, 2), 18});
    }

    @Test
    void bothSearchesFindValidPlansOfTheOptimalLengthOnTheClassicalDomains() {
        for (Map.Entry<String, Object[]> e : classics().entrySet()) {
            PlanningProblem p = (PlanningProblem) e.getValue()[0];
            int optimal = (Integer) e.getValue()[1];
            for (PrologStripsPlanner planner : List.of(bfs, astar)) {
                PlanResult r = planner.plan(p, ROOMY);
                String where = e.getKey() + " " + r;
                assertEquals(Status.FOUND, r.status(), where);
                assertEquals(optimal, r.plan().size(), where);
                assertTrue(PlanValidator.validate(p, r.plan()).ok(), where);
            }
        }
    }

    @Test
    void breadthFirstAgreesWithTheReferenceOnSmallClassicalProblems() {
        for (PlanningProblem p : List.of(ClassicProblems.gripper(2), ClassicProblems.ferry(2, 2),
                ClassicProblems.logistics(2, 1))) {
            BreadthFirstReference.Answer reference = BreadthFirstReference.solve(p, 200_000);
            assertTrue(reference.solvable(), reference.toString());
            assertEquals(reference.shortest(), bfs.plan(p, ROOMY).plan().size());
            assertEquals(reference.shortest(), astar.plan(p, ROOMY).plan().size());
        }
    }

    @Test
    void hMaxSavesStatesWhereTheGoalIsFarAndTheSpaceWide() {
        PlanningProblem p = ClassicProblems.logistics(2, 2);
        PlanResult wide = bfs.plan(p, ROOMY);
        PlanResult guided = astar.plan(p, ROOMY);
        assertTrue(guided.statesGenerated() < wide.statesGenerated(), guided + " against " + wide);
    }

    @Test
    void astarHandlesDerivedPreconditionsInProlog() {
        PlanningProblem p = Problems.derivedDoorWalk();
        PlanResult r = astar.plan(p, ROOMY);
        assertEquals("[unlock(door1), open(door1), walk(door1,lab)]", r.plan().toString(), r.toString());
        assertEquals("[unlock(door1), open(door1)]", astar.plan(Problems.derivedDoor(), ROOMY).plan().toString());
    }

    @Test
    void astarReportsEachBound() {
        PlanningProblem doors = Problems.doors(6);
        PlanResult byLength = astar.plan(doors, new PlannerBounds(11, 1_000_000, 60_000));
        assertEquals(Status.LIMIT_LENGTH, byLength.status(), byLength.toString());
        PlanResult byStates = astar.plan(doors, new PlannerBounds(12, 50, 60_000));
        assertEquals(Status.LIMIT_STATES, byStates.status(), byStates.toString());
        assertTrue(byStates.statesGenerated() <= 50, byStates.toString());
        PlanResult byTime = astar.plan(Problems.doors(13), new PlannerBounds(30, 3_000_000, 30));
        assertEquals(Status.LIMIT_TIME, byTime.status(), byTime.toString());
        PlanResult found = astar.plan(doors, new PlannerBounds(12, 1_000_000, 60_000));
        assertEquals(12, found.plan().size(), found.toString());
    }

    @Test
    void astarSaysNoPlanOnlyAfterExhaustingTheSpace() {
        // c2 needs c1 absent and present at once: relaxed reachability cannot rule it out, the search must
        PlanningProblem p = Strips.problem(Strips.objects(),
                List.of(Strips.op("a", "", "", "c1", ""), Strips.op("b", "", "c1, not c1", "c2", "")), "", "c2");
        PlanResult r = astar.plan(p, ROOMY);
        assertEquals(Status.NO_PLAN, r.status(), r.toString());
        assertEquals(bfs.plan(p, ROOMY).status(), r.status());
    }
}
