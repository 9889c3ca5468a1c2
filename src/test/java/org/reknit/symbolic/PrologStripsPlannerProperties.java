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
    private final PrologStripsPlanner astar = new PrologStripsPlanner(SearchStrategy.ASTAR_HMAX);

    @Provide
    Arbitrary<Long> seeds() {
        return Arbitraries.longs();
    }

    @Property(tries = 150)
    void plansValidateAndAreShortestAndNoPlanIsTrue(@ForAll("seeds") long seed) {
        agreesWithTheReference(planner, RandomProblems.generate(seed), seed, true);
    }

    @Property(tries = 60)
    void withDerivedPredicatesPlansAreShortestAndNoPlanIsTrue(@ForAll("seeds") long seed) {
        agreesWithTheReference(planner, RandomProblems.generateWithRules(seed), seed, false);
    }

    @Property(tries = 150)
    void astarPlansValidateAndAreShortestAndNoPlanIsTrue(@ForAll("seeds") long seed) {
        for (PlanningProblem problem : java.util.List.of(RandomProblems.generate(seed), RandomProblems.generateWithRules(seed))) {
            agreesWithTheReference(astar, problem, seed, true);
        }
    }

    /** Found with the shortest length (and, with {@code validate}, valid when simulated) exactly when the reference finds one. */
    private static void agreesWithTheReference(PrologStripsPlanner searcher, PlanningProblem problem, long seed, boolean validate) {
        BreadthFirstReference.Answer reference = BreadthFirstReference.solve(problem, 100_000);
        PlanResult result = searcher.plan(problem, ROOMY);
        String context = "seed " + seed + ": " + result + " reference " + reference;
        if (reference.solvable()) {
            assertEquals(Status.FOUND, result.status(), context);
            if (validate) assertTrue(PlanValidator.validate(problem, result.plan()).ok(), context);
            assertEquals(reference.shortest(), result.plan().size(), context);
        } else {
            assertEquals(Status.NO_PLAN, result.status(), context);
        }
    }

    @Property(tries = 100)
    void astarBoundsAreNeverReportedAsNoPlan(@ForAll("seeds") long seed) {
        PlanningProblem problem = RandomProblems.generate(seed);
        BreadthFirstReference.Answer reference = BreadthFirstReference.solve(problem, 100_000);
        PlanResult byLength = astar.plan(problem, new PlannerBounds(2, 1_000_000, 60_000));
        String context = "seed " + seed + ": " + byLength + " reference " + reference;
        switch (byLength.status()) {
            case FOUND -> assertEquals(reference.shortest(), byLength.plan().size(), context);
            case NO_PLAN -> assertFalse(reference.solvable(), context);
            case LIMIT_LENGTH -> assertTrue(!reference.solvable() || reference.shortest() > 2, context);
            default -> throw new AssertionError("unexpected " + context);
        }
        PlanResult byStates = astar.plan(problem, new PlannerBounds(30, 3, 60_000));
        context = "seed " + seed + ": " + byStates + " reference " + reference;
        assertTrue(byStates.statesGenerated() <= 3, context);
        switch (byStates.status()) {
            case FOUND -> assertEquals(reference.shortest(), byStates.plan().size(), context);
            case NO_PLAN -> assertFalse(reference.solvable(), context);
            case LIMIT_STATES -> assertTrue(reference.reachableStates() > 3 || !reference.solvable(), context);
            default -> throw new AssertionError("unexpected " + context);
        }
    }

    @Property(tries = 300)
    void theLengthLowerBoundNeverExceedsTheShortestPlan(@ForAll("seeds") long seed) {
        for (PlanningProblem problem : java.util.List.of(RandomProblems.generate(seed), RandomProblems.generateWithRules(seed))) {
            BreadthFirstReference.Answer reference = BreadthFirstReference.solve(problem, 100_000);
            if (!reference.solvable()) continue;
            PlanningWorld world = PlanningWorld.of(problem);
            GroundTask task = world.task(problem, world.relevant(problem.goal()));
            int atLeast = world.relaxed(task).planLengthLowerBound(problem.goal(), world.vocabulary());
            assertTrue(atLeast <= reference.shortest(), "seed " + seed + ": bound " + atLeast + ", shortest plan "
                    + reference.shortest());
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

    @Property(tries = 40)
    void goalsAskedInARowOfOneWorldAnswerAsAFreshPlanner(@ForAll("seeds") long seed, @ForAll("seeds") long a,
                                                         @ForAll("seeds") long b) {
        PlanningProblem world = RandomProblems.generateWithRules(seed);
        java.util.List<org.reknit.model.Literal> goalA = RandomProblems.generateWithRules(a).goal();
        java.util.List<org.reknit.model.Literal> goalB = RandomProblems.generateWithRules(b).goal();
        // the same world with its last operator replaced, and with one initial atom toggled
        java.util.List<OperatorSchema> ops = new java.util.ArrayList<>(world.operators());
        OperatorSchema swapped = RandomProblems.generateWithRules(a).operators().get(0);
        // renamed: plans name operators, and the validator finds them by name
        ops.set(ops.size() - 1, new OperatorSchema("swapped", swapped.parameters(), swapped.precondition(),
                swapped.addEffects(), swapped.deleteEffects()));
        PlanningProblem otherOperator = new PlanningProblem(world.objectsByType(), ops, world.initial(), java.util.List.of(),
                world.rules(), world.derivedPredicates(), world.declaredFluents());
        GroundAtom toggled = GroundAtom.of("s");
        java.util.Set<GroundAtom> atoms = new java.util.TreeSet<>(world.initial().atoms());
        if (!atoms.remove(toggled)) atoms.add(toggled);
        PlanningProblem otherInitial = world.withInitialAndGoal(SymbolicState.of(atoms), java.util.List.of());
        for (PlanningProblem w : java.util.List.of(world, otherOperator, world, otherInitial, world)) {
            for (java.util.List<org.reknit.model.Literal> goal : java.util.List.of(goalA, goalB, goalA)) {
                PlanningProblem p = w.withInitialAndGoal(w.initial(), goal);
                PlanResult warm = planner.plan(p, ROOMY);
                PlanResult fresh = new PrologStripsPlanner().plan(p, ROOMY);
                String where = "seed " + seed + " goals " + a + ", " + b;
                assertEquals(fresh.status(), warm.status(), where);
                assertEquals(fresh.plan(), warm.plan(), where);
                assertEquals(fresh.statesGenerated(), warm.statesGenerated(), where);
            }
        }
    }

    @Property(tries = 40)
    void worldsOfOneModelAnswerAsAFreshPlannerWhateverWasGroundedBefore(@ForAll("seeds") long seed,
                                                                        @ForAll("seeds") long other) {
        PlanningProblem world = RandomProblems.generateWithRules(seed);
        java.util.List<String> objects = world.objectsOf("T");
        java.util.List<String> reversed = new java.util.ArrayList<>(objects);
        java.util.Collections.reverse(reversed);
        java.util.List<String> more = new java.util.ArrayList<>(objects);
        more.add("o9");
        java.util.List<String> fewer = objects.subList(0, Math.max(1, objects.size() - 1));
        java.util.Set<String> withDerivedAsFluents = new java.util.HashSet<>(world.declaredFluents());
        withDerivedAsFluents.addAll(java.util.Set.of("d/1", "e/0"));
        java.util.List<PlanningProblem> worlds = java.util.List.of(
                world,
                world.withInitialAndGoal(RandomProblems.generate(other).initial(), world.goal()), // the next state
                withObjects(world, reversed),
                withObjects(world, more),
                withObjects(world, fewer),
                new PlanningProblem(world.objectsByType(), world.operators(), world.initial(), world.goal(), "",
                        java.util.Set.of(), withDerivedAsFluents), // d and e fluents: preconditions judged in Java
                world);
        java.util.List<java.util.List<org.reknit.model.Literal>> goals = java.util.List.of(world.goal(),
                RandomProblems.generateWithRules(other).goal());
        for (PlanningProblem w : worlds) {
            for (java.util.List<org.reknit.model.Literal> goal : goals) {
                PlanningProblem p = w.withInitialAndGoal(w.initial(), goal);
                PlanResult warm = planner.plan(p, ROOMY);
                PlanResult fresh = new PrologStripsPlanner().plan(p, ROOMY);
                String where = "seed " + seed + ", other " + other + ", objects " + w.objectsByType();
                assertEquals(fresh.status(), warm.status(), where);
                assertEquals(fresh.plan(), warm.plan(), where);
                assertEquals(fresh.statesGenerated(), warm.statesGenerated(), where);
            }
        }
    }

    private static PlanningProblem withObjects(PlanningProblem p, java.util.List<String> objects) {
        return new PlanningProblem(java.util.Map.of("T", objects), p.operators(), p.initial(), p.goal(), p.rules(),
                p.derivedPredicates(), p.declaredFluents());
    }
}
