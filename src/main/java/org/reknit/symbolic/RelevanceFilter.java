package org.reknit.symbolic;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import org.reknit.model.Atom;

/**
 * Backward relevance: an operator matters only if one of its effects touches a predicate the goal needs,
 * directly or through the preconditions of other relevant operators or the bodies of rules. Dropping the
 * others keeps every shortest plan (they can neither reach the goal nor enable a relevant operator).
 */
final class RelevanceFilter {
    private RelevanceFilter() { }

    record Relevant(List<OperatorSchema> operators, Set<String> predicates) { }

    static Relevant filter(PlanningProblem problem, Vocabulary vocabulary) {
        Set<String> predicates = vocabulary.closure(problem.goal());
        List<OperatorSchema> remaining = new ArrayList<>(problem.operators());
        Set<OperatorSchema> chosen = new LinkedHashSet<>();
        boolean changed = true;
        while (changed) {
            changed = false;
            for (OperatorSchema op : remaining) {
                if (!chosen.contains(op) && touches(op, predicates)) {
                    chosen.add(op);
                    predicates.addAll(vocabulary.closure(op.precondition()));
                    changed = true;
                }
            }
        }
        List<OperatorSchema> inOrder = new ArrayList<>();
        for (OperatorSchema op : problem.operators()) if (chosen.contains(op)) inOrder.add(op);
        return new Relevant(inOrder, predicates);
    }

    private static boolean touches(OperatorSchema op, Set<String> predicates) {
        for (Atom a : op.addEffects()) if (predicates.contains(a.indicator())) return true;
        for (Atom a : op.deleteEffects()) if (predicates.contains(a.indicator())) return true;
        return false;
    }
}
