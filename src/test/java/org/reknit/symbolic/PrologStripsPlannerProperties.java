package org.reknit.symbolic;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import org.reknit.symbolic.PlanResult.Status;

/** The Prolog planner against {@link BreadthFirstReference} on small random problems. */
class PrologStripsPlannerProperties {
    private static final PlannerBounds ROOMY = new PlannerBounds(30, 1_000_000, 60_000);
    private final PrologStripsPlanner planner = new PrologStripsPlanner();

    @Provide
    Arbitrary<Long> seeds() {
        return Arbitraries.longs();
    }

    @Property(tries = 150)
    void plansValidateAndAreShortestAndNoPlanIsTrue(@ForAll("seeds") long seed) {
        PlanningProblem problem = RandomProblems.generate(seed);
        BreadthFirstReference.Answer reference = BreadthFirstReference.solve(problem, 100_000);
        PlanResult result = planner.plan(problem, ROOMY);
        String context = "seed " + seed + ": " + result + " reference " + reference;
        if (reference.solvable()) {
            assertEquals(Status.FOUND, result.status(), context);
            assertTrue(PlanValidator.validate(problem, result.plan()).ok(), context);
            assertEquals(reference.shortest(), result.plan().size(), context);
        } else {
            assertEquals(Status.NO_PLAN, result.status(), context);
        }
    }

    @Property(tries = 60)
    void withDerivedPredicatesPlansAreShortestAndNoPlanIsTrue(@ForAll("seeds") long seed) {
        PlanningProblem problem = RandomProblems.generateWithRules(seed);
        BreadthFirstReference.Answer reference = BreadthFirstReference.solve(problem, 100_000);
        PlanResult result = planner.plan(problem, ROOMY);
        String context = "seed " + seed + ": " + result + " reference " + reference;
        if (reference.solvable()) {
            assertEquals(Status.FOUND, result.status(), context);
            assertEquals(reference.shortest(), result.plan().size(), context);
        } else {
            assertEquals(Status.NO_PLAN, result.status(), context);
        }
    }

    @Property(tries = 100)
    void aLengthBoundIsNeverReportedAsNoPlan(@ForAll("seeds") long seed) {
        PlanningProblem problem = RandomProblems.generate(seed);
        BreadthFirstReference.Answer reference = BreadthFirstReference.solve(problem, 100_000);
        int bound = 2;
        PlanResult result = planner.plan(problem, new PlannerBounds(bound, 1_000_000, 60_000));
        String context = "seed " + seed + ": " + result + " reference " + reference;
        switch (result.status()) {
            case FOUND -> {
                assertTrue(result.plan().size() <= bound, context);
                assertEquals(reference.shortest(), result.plan().size(), context);
            }
            case NO_PLAN -> assertFalse(reference.solvable(), context);
            case LIMIT_LENGTH -> assertTrue(!reference.solvable() || reference.shortest() > bound, context);
            default -> throw new AssertionError("unexpected " + context);
        }
    }

    @Property(tries = 100)
    void aStateBoundIsNeverReportedAsNoPlan(@ForAll("seeds") long seed) {
        PlanningProblem problem = RandomProblems.generate(seed);
        BreadthFirstReference.Answer reference = BreadthFirstReference.solve(problem, 100_000);
        PlanResult result = planner.plan(problem, new PlannerBounds(30, 3, 60_000));
        String context = "seed " + seed + ": " + result + " reference " + reference;
        assertTrue(result.statesGenerated() <= 3, context);
        switch (result.status()) {
            case FOUND -> assertEquals(reference.shortest(), result.plan().size(), context);
            case NO_PLAN -> assertFalse(reference.solvable(), context);
            case LIMIT_STATES -> assertTrue(reference.reachableStates() > 3 || !reference.solvable(), context);
            default -> throw new AssertionError("unexpected " + context);
        }
    }

    @Property(tries = 50)
    void answersDoNotDependOnWhatTheEngineSolvedBefore(@ForAll("seeds") long seed, @ForAll("seeds") long other) {
        PlanningProblem problem = RandomProblems.generateWithRules(seed);
        PlanResult first = planner.plan(problem, ROOMY);
        planner.plan(RandomProblems.generateWithRules(other), ROOMY);
        PlanResult again = planner.plan(problem, ROOMY);
        PlanResult fresh = new PrologStripsPlanner().plan(problem, ROOMY);
        assertEquals(first.status(), again.status(), "seed " + seed);
        assertEquals(first.plan(), again.plan(), "seed " + seed);
        assertEquals(first.plan(), fresh.plan(), "seed " + seed);
        assertEquals(first.statesGenerated(), fresh.statesGenerated(), "seed " + seed);
    }
}
