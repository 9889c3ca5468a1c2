package org.reknit.repair;

import java.util.List;

import org.reknit.engine.Breakdown;
import org.reknit.engine.Node;
import org.reknit.model.Literal;
import org.reknit.symbolic.GroundAction;

/**
 * What one repair did: the breakdown, and either the candidate used, its goal, the plan, the steps spliced
 * and superseded, or the reason it failed. {@code candidatesSolved} counts usable plans (all candidates are
 * asked only with {@link RepairOptions#solveEveryCandidate()}).
 */
public record RepairAttempt(int number, Breakdown breakdown, boolean repaired, Candidate used, Node target,
                            List<Literal> goal, List<GroundAction> plan, List<Node> spliced, List<Node> superseded,
                            int candidates, int candidatesSolved, List<PlannerCall> calls, String failure,
                            long micros) {
    public RepairAttempt {
        goal = List.copyOf(goal);
        plan = List.copyOf(plan);
        spliced = List.copyOf(spliced);
        superseded = List.copyOf(superseded);
        calls = List.copyOf(calls);
    }
}
