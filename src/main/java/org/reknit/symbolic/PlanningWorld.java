package org.reknit.symbolic;

import java.util.BitSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.reknit.model.Literal;

/**
 * What a planner can keep between calls that ask different goals of one world (the repair loop's
 * {@code base.withInitialAndGoal(state, goal)}): the checked vocabulary, the relevance index, the
 * state-threaded rules and the ground tasks already built, keyed by the relevant operators and predicates
 * (grounding and relaxed reachability depend on the goal only through those). Identified by the world
 * part of a problem: objects, operators, initial state, rules, derived predicates and declared fluents,
 * compared by identity first, then by equals, so a different world never sees this one's data.
 */
final class PlanningWorld {
    /**
     * Ground tasks kept per world, least recently used dropped first: at most this many, with at most
     * {@link #MAX_CACHED_GROUND_ACTIONS} ground actions in all (a larger task is built but not kept).
     */
    static final int MAX_TASKS = 32;
    static final int MAX_CACHED_GROUND_ACTIONS = 100_000;

    private final Map<String, List<String>> objectsByType;
    private final List<OperatorSchema> operators;
    private final SymbolicState initial;
    private final String rules;
    private final Set<String> derivedPredicates;
    private final Set<String> declaredFluents;

    private final Vocabulary vocabulary;
    private final RelevanceFilter.Index relevance;
    private final ProblemTheory ruleClauses;
    private final LinkedHashMap<TaskKey, GroundTask> tasks = new LinkedHashMap<>(64, 0.75f, true);
    private int cachedGroundActions;
    private final GroundTask.Groundings groundings;

    private record TaskKey(BitSet operators, Set<String> predicates) { }

    private PlanningWorld(PlanningProblem problem, GroundTask.Groundings groundings) {
        this.groundings = groundings;
        objectsByType = problem.objectsByType();
        operators = problem.operators();
        initial = problem.initial();
        rules = problem.rules();
        derivedPredicates = problem.derivedPredicates();
        declaredFluents = problem.declaredFluents();
        vocabulary = Vocabulary.checkWorld(problem);
        relevance = new RelevanceFilter.Index(operators, vocabulary);
        ruleClauses = ProblemTheory.rules(vocabulary);
    }

    /** @throws IllegalArgumentException when the world is malformed (as {@link Vocabulary#check} says) */
    static PlanningWorld of(PlanningProblem problem) {
        return of(problem, new GroundTask.Groundings());
    }

    /** A world whose schemas' groundings come from (and go to) {@code groundings}, shared with other worlds. */
    static PlanningWorld of(PlanningProblem problem, GroundTask.Groundings groundings) {
        return new PlanningWorld(problem, groundings);
    }

    boolean isWorldOf(PlanningProblem p) {
        return same(operators, p.operators()) && same(initial, p.initial()) && same(objectsByType, p.objectsByType())
                && same(rules, p.rules()) && same(derivedPredicates, p.derivedPredicates())
                && same(declaredFluents, p.declaredFluents());
    }

    private static boolean same(Object a, Object b) {
        return a == b || a.equals(b);
    }

    Vocabulary vocabulary() {
        return vocabulary;
    }

    ProblemTheory ruleClauses() {
        return ruleClauses;
    }

    RelevanceFilter.Relevant relevant(List<Literal> goal) {
        return relevance.filter(goal, vocabulary);
    }

    /** The relaxed analysis of each task in use, kept as long as the task is (its tables serve every goal). */
    private final Map<GroundTask, RelaxedAnalysis> analyses = new java.util.WeakHashMap<>();

    /** The delete-relaxation analysis of a task of this world, made once per task. */
    RelaxedAnalysis relaxed(GroundTask task) {
        return analyses.computeIfAbsent(task, RelaxedAnalysis::new);
    }

    /** The ground task for these relevant operators and predicates, built once (problem must be of this world). */
    GroundTask task(PlanningProblem problem, RelevanceFilter.Relevant relevant) {
        TaskKey key = new TaskKey(relevant.chosen(), Set.copyOf(relevant.predicates()));
        GroundTask task = tasks.get(key);
        if (task == null) {
            task = GroundTask.build(problem, vocabulary, relevant, groundings);
            int size = task.operators().size();
            if (size <= MAX_CACHED_GROUND_ACTIONS) {
                java.util.Iterator<GroundTask> eldest = tasks.values().iterator();
                while (eldest.hasNext() && (tasks.size() >= MAX_TASKS || cachedGroundActions + size > MAX_CACHED_GROUND_ACTIONS)) {
                    cachedGroundActions -= eldest.next().operators().size();
                    eldest.remove();
                }
                tasks.put(key, task);
                cachedGroundActions += size;
            }
        }
        return task;
    }
}
