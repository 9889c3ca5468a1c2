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
 * A deliberately plain breadth-first planner for fluent-only problems: no relevance pruning, no relaxed
 * reachability, no Prolog. It grounds every operator over every typed combination and searches the whole
 * reachable space, so it can say "no plan" with certainty. The properties compare the real planner with it.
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
        List<Ground> actions = groundAll(problem);
        Map<SymbolicState, Integer> depth = new HashMap<>();
        ArrayDeque<SymbolicState> queue = new ArrayDeque<>();
        depth.put(problem.initial(), 0);
        queue.add(problem.initial());
        while (!queue.isEmpty()) {
            SymbolicState s = queue.poll();
            int d = depth.get(s);
            if (PlanValidator.GoalMatcher.satisfied(problem.goal(), s)) return new Answer(d, depth.size());
            for (Ground a : actions) {
                if (!a.applicable(s)) continue;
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

    private record Ground(Set<GroundAtom> pos, Set<GroundAtom> neg, List<GroundAtom> add, List<GroundAtom> del) {
        boolean applicable(SymbolicState s) {
            for (GroundAtom a : pos) if (!s.contains(a)) return false;
            for (GroundAtom a : neg) if (s.contains(a)) return false;
            return true;
        }
    }

    private static List<Ground> groundAll(PlanningProblem problem) {
        List<Ground> out = new ArrayList<>();
        for (OperatorSchema op : problem.operators()) {
            groundFrom(op, 0, new HashMap<>(), problem, out);
        }
        return out;
    }

    private static void groundFrom(OperatorSchema op, int k, Map<String, String> binding, PlanningProblem problem,
                                   List<Ground> out) {
        if (k == op.parameters().size()) {
            Set<GroundAtom> pos = new HashSet<>();
            Set<GroundAtom> neg = new HashSet<>();
            for (Literal l : op.precondition()) (l.positive() ? pos : neg).add(GroundTask.substitute(l.atom(), binding));
            List<GroundAtom> add = new ArrayList<>();
            for (Atom a : op.addEffects()) add.add(GroundTask.substitute(a, binding));
            List<GroundAtom> del = new ArrayList<>();
            for (Atom a : op.deleteEffects()) del.add(GroundTask.substitute(a, binding));
            out.add(new Ground(pos, neg, add, del));
            return;
        }
        Parameter p = op.parameters().get(k);
        for (String object : problem.objectsOf(p.type())) {
            binding.put(p.name(), object);
            groundFrom(op, k + 1, binding, problem, out);
        }
        binding.remove(p.name());
    }
}
