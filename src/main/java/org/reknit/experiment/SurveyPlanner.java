package org.reknit.experiment;

import java.util.HashMap;
import java.util.List;
import java.util.Map;

import org.reknit.model.Literal;
import org.reknit.symbolic.PlanResult;
import org.reknit.symbolic.Planner;
import org.reknit.symbolic.PlannerBounds;
import org.reknit.symbolic.PlanningProblem;
import org.reknit.symbolic.SymbolicState;

/**
 * Answers a goal asked again from the same state without planning again. Asking every candidate (the
 * candidate solve rate) repeats many goals: synthetic trees reuse facts across conditions. The operators
 * of one trial never change, so {@link #forget()} between trials is enough.
 */
final class MemoizingPlanner implements Planner {
    private record Key(SymbolicState state, List<Literal> goal, PlannerBounds bounds) { }

    private final Planner planner;
    private final Map<Key, PlanResult> answers = new HashMap<>();

    MemoizingPlanner(Planner planner) {
        this.planner = planner;
    }

    @Override
    public PlanResult plan(PlanningProblem problem, PlannerBounds bounds) {
        Key key = new Key(problem.initial(), problem.goal(), bounds);
        PlanResult known = answers.get(key);
        if (known != null) return known;
        PlanResult result = planner.plan(problem, bounds);
        // A time-bounded answer depends on the moment; keep only answers that do not.
        if (result.status() != PlanResult.Status.LIMIT_TIME) answers.put(key, result);
        return result;
    }

    void forget() {
        answers.clear();
    }
}
