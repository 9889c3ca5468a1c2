package org.reknit.symbolic;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.reknit.model.Atom;
import org.reknit.model.Literal;

/**
 * A deliberately plain breadth-first planner: no relevance pruning, no relaxed reachability, no state-threaded
 * rules. It grounds every operator over every typed combination and searches the whole reachable space, so it
 * can say "no plan" with certainty. Derived predicates are judged by consulting the rules as written over the
 * state as facts ({@link RuleEvaluator}). The properties compare the real planner with it.
 */
final class BreadthFirstReference {
    /** The length of a shortest plan, or -1 when the reachable space holds no goal state. */
    record Answer(int shortest, int reachableStates) {
        boolean solvable() {
            return shortest >= 0;
        }
    }

    private BreadthFirstReference() { }

    static Answer solve(PlanningProblem problem, int maxStates) {
        Vocabulary vocabulary = Vocabulary.check(problem);
        RuleEvaluator rules = new RuleEvaluator(problem, vocabulary, 60_000);
        boolean plainGoal = problem.goal().stream().allMatch(l -> vocabulary.isFluent(l.atom().indicator()));
        List<Ground> actions = groundAll(problem, vocabulary);
        Map<SymbolicState, Integer> depth = new HashMap<>();
        ArrayDeque<SymbolicState> queue = new ArrayDeque<>();
        depth.put(problem.initial(), 0);
        queue.add(problem.initial());
        while (!queue.isEmpty()) {
            SymbolicState s = queue.poll();
            int d = depth.get(s);
            boolean goal = plainGoal ? PlanValidator.GoalMatcher.satisfied(problem.goal(), s)
                    : rules.goalHolds(s, problem.goal());
            if (goal) return new Answer(d, depth.size());
            for (Ground a : actions) {
                if (!a.applicable(s, rules)) continue;
                SymbolicState next = s.apply(a.del, a.add);
                if (!depth.containsKey(next)) {
                    if (depth.size() >= maxStates) throw new IllegalStateException("reference space too big");
                    depth.put(next, d + 1);
                    queue.add(next);
                }
            }
        }
        return new Answer(-1, depth.size());
    }

    private record Ground(Set<GroundAtom> pos, Set<GroundAtom> neg, List<GroundOperator.GroundLiteral> derived,
                          List<GroundAtom> add, List<GroundAtom> del) {
        boolean applicable(SymbolicState s, RuleEvaluator rules) {
            for (GroundAtom a : pos) if (!s.contains(a)) return false;
            for (GroundAtom a : neg) if (s.contains(a)) return false;
            for (GroundOperator.GroundLiteral l : derived) if (rules.holds(s, l.atom()) != l.positive()) return false;
            return true;
        }
    }

    private static List<Ground> groundAll(PlanningProblem problem, Vocabulary vocabulary) {
        List<Ground> out = new ArrayList<>();
        for (OperatorSchema op : problem.operators()) {
            groundFrom(op, 0, new HashMap<>(), problem, vocabulary, out);
        }
        return out;
    }

    private static void groundFrom(OperatorSchema op, int k, Map<String, String> binding, PlanningProblem problem,
                                   Vocabulary vocabulary, List<Ground> out) {
        if (k == op.parameters().size()) {
            Set<GroundAtom> pos = new HashSet<>();
            Set<GroundAtom> neg = new HashSet<>();
            List<GroundOperator.GroundLiteral> derived = new ArrayList<>();
            for (Literal l : op.precondition()) {
                GroundAtom a = GroundAtom.substitute(l.atom(), binding);
                if (!vocabulary.isFluent(a.indicator())) derived.add(new GroundOperator.GroundLiteral(l.positive(), a));
                else (l.positive() ? pos : neg).add(a);
            }
            List<GroundAtom> add = new ArrayList<>();
            for (Atom a : op.addEffects()) add.add(GroundAtom.substitute(a, binding));
            List<GroundAtom> del = new ArrayList<>();
            for (Atom a : op.deleteEffects()) del.add(GroundAtom.substitute(a, binding));
            out.add(new Ground(pos, neg, derived, add, del));
            return;
        }
        Parameter p = op.parameters().get(k);
        for (String object : problem.objectsOf(p.type())) {
            binding.put(p.name(), object);
            groundFrom(op, k + 1, binding, problem, vocabulary, out);
        }
        binding.remove(p.name());
    }
}
