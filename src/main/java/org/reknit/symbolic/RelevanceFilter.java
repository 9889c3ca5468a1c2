package org.reknit.symbolic;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.BitSet;
import java.util.HashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.reknit.model.Atom;
import org.reknit.model.Literal;

/**
 * Backward relevance: an operator matters only if one of its effects touches a predicate the goal needs,
 * directly or through the preconditions of other relevant operators or the bodies of rules. Dropping the
 * others keeps every shortest plan (they can neither reach the goal nor enable a relevant operator).
 */
final class RelevanceFilter {
    private RelevanceFilter() { }

    /** The relevant operators in problem order, the predicates kept in states, and the chosen operators' indices. */
    record Relevant(List<OperatorSchema> operators, Set<String> predicates, BitSet chosen) { }

    static Relevant filter(PlanningProblem problem, Vocabulary vocabulary) {
        return new Index(problem.operators(), vocabulary).filter(problem.goal(), vocabulary);
    }

    /**
     * What the filter needs of a world, computed once per world: which operators touch each predicate and
     * the predicate closure of each precondition.
     */
    static final class Index {
        private final List<OperatorSchema> operators;
        private final Map<String, int[]> touching;
        private final List<Set<String>> preconditionClosure;

        Index(List<OperatorSchema> operators, Vocabulary vocabulary) {
            this.operators = operators;
            Map<String, List<Integer>> byPredicate = new HashMap<>();
            List<Set<String>> closures = new ArrayList<>(operators.size());
            for (int i = 0; i < operators.size(); i++) {
                OperatorSchema op = operators.get(i);
                Set<String> effects = new LinkedHashSet<>();
                for (Atom a : op.addEffects()) effects.add(a.indicator());
                for (Atom a : op.deleteEffects()) effects.add(a.indicator());
                for (String e : effects) byPredicate.computeIfAbsent(e, k -> new ArrayList<>()).add(i);
                closures.add(Set.copyOf(vocabulary.closure(op.precondition())));
            }
            this.touching = new HashMap<>();
            byPredicate.forEach((k, v) -> touching.put(k, v.stream().mapToInt(Integer::intValue).toArray()));
            this.preconditionClosure = closures;
        }

        /**
         * The least fixpoint of "an operator is relevant when an effect touches a needed predicate; its
         * precondition's predicates are then needed", by a worklist (the same sets as repeated passes).
         */
        Relevant filter(List<Literal> goal, Vocabulary vocabulary) {
            Set<String> predicates = vocabulary.closure(goal);
            BitSet chosen = new BitSet(operators.size());
            ArrayDeque<String> work = new ArrayDeque<>(predicates);
            while (!work.isEmpty()) {
                int[] ops = touching.get(work.poll());
                if (ops == null) continue;
                for (int i : ops) {
                    if (chosen.get(i)) continue;
                    chosen.set(i);
                    for (String p : preconditionClosure.get(i)) if (predicates.add(p)) work.add(p);
                }
            }
            List<OperatorSchema> inOrder = new ArrayList<>(chosen.cardinality());
            for (int i = chosen.nextSetBit(0); i >= 0; i = chosen.nextSetBit(i + 1)) inOrder.add(operators.get(i));
            return new Relevant(inOrder, predicates, chosen);
        }
    }
}
