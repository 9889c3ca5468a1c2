package org.reknit.repair;

import java.util.List;

import org.reknit.model.Literal;
import org.reknit.symbolic.PlanResult;

/**
 * One candidate put to the planner: the ground goal and the result. {@code result} is null when the goal
 * could not be asked (a slot value that names no object, a predicate the planner refused); {@code note} says why.
 */
public record PlannerCall(Candidate candidate, List<Literal> goal, PlanResult result, String note) {
    public PlannerCall {
        goal = List.copyOf(goal);
    }

    /** A plan that changes something: found and not empty. */
    public boolean usable() {
        return result != null && result.found() && !result.plan().isEmpty();
    }
}
