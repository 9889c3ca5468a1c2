package org.reknit.symbolic;

/** A STRIPS planner. Implementations say whether an instance may be shared between threads. */
public interface Planner {
    PlanResult plan(PlanningProblem problem, PlannerBounds bounds);

    default PlanResult plan(PlanningProblem problem) {
        return plan(problem, PlannerBounds.DEFAULT);
    }
}
