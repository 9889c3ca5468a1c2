package org.reknit.symbolic;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.reknit.model.Literal;
import org.reknit.model.Term;

/**
 * Checks a plan by simulating it on the problem's full initial state, independently of the planner's
 * grounding and pruning. Fluents are judged in Java; derived predicates and builtins by
 * {@link RuleEvaluator}, which consults the rules as written over the state as plain facts.
 */
public final class PlanValidator {
    private PlanValidator() { }

    /** {@code ok}, or the first failing step (0-based; {@code plan.size()} when the goal is not reached). */
    public record Validation(boolean ok, int failedStep, String message) {
        static Validation passed() {
            return new Validation(true, -1, "");
        }

        @Override
        public String toString() {
            return ok ? "ok" : "step " + failedStep + ": " + message;
        }
    }

    /** Rules are judged within {@link PlannerBounds#DEFAULT}'s time bound; a plan they cannot judge fails. */
    public static Validation validate(PlanningProblem problem, List<GroundAction> plan) {
        try {
            return validate(problem, plan, Vocabulary.check(problem), PlannerBounds.DEFAULT.timeoutMillis());
        } catch (RuleEvaluator.Undecided e) {
            return new Validation(false, -1, "undecided: " + e.getMessage());
        }
    }

    /** @throws RuleEvaluator.Undecided when the rules cannot be judged within {@code timeoutMillis} or the stack */
    static Validation validate(PlanningProblem problem, List<GroundAction> plan, Vocabulary vocabulary, long timeoutMillis) {
        RuleEvaluator rules = new RuleEvaluator(problem, vocabulary, timeoutMillis);
        SymbolicState state = problem.initial();
        for (int step = 0; step < plan.size(); step++) {
            GroundAction action = plan.get(step);
            OperatorSchema op = find(problem, action);
            if (op == null) return new Validation(false, step, "no operator " + action.operator() + "/" + action.args().size());
            Map<String, String> binding = new HashMap<>();
            for (int k = 0; k < op.parameters().size(); k++) {
                Parameter p = op.parameters().get(k);
                String value = action.args().get(k);
                if (!problem.objectsOf(p.type()).contains(value)) {
                    return new Validation(false, step, action + ": " + value + " is not an object of type " + p.type());
                }
                binding.put(p.name(), value);
            }
            String notApplicable = null;
            for (Map<String, String> vars : OperatorVariables.bindings(op, problem, GroundTask.MAX_GROUND_ACTIONS)) {
                notApplicable = unmet(op, binding, vars, problem, vocabulary, rules, state);
                if (notApplicable == null) break;
            }
            if (notApplicable != null) return new Validation(false, step, action + " is not applicable: " + notApplicable);
            List<GroundAtom> del = op.deleteEffects().stream().map(a -> GroundAtom.substitute(a, binding)).toList();
            List<GroundAtom> add = op.addEffects().stream().map(a -> GroundAtom.substitute(a, binding)).toList();
            state = state.apply(del, add);
        }
        boolean reached = onlyFluents(problem.goal(), vocabulary)
                ? GoalMatcher.satisfied(problem.goal(), state)
                : rules.goalHolds(state, problem.goal());
        return reached ? Validation.passed()
                : new Validation(false, plan.size(), "goal " + problem.goal() + " not reached; final state " + state);
    }

    /** The first precondition literal that does not hold with these variables, or null when all do. */
    private static String unmet(OperatorSchema op, Map<String, String> binding, Map<String, String> vars,
                                PlanningProblem problem, Vocabulary vocabulary, RuleEvaluator rules, SymbolicState state) {
        for (Literal l : op.precondition()) {
            for (GroundAtom a : OperatorVariables.instances(l, binding, vars, problem)) {
                boolean holds = vocabulary.isFluent(a.indicator()) ? state.contains(a) : rules.holds(state, a);
                if (holds != l.positive()) return (l.positive() ? "" : "not ") + a + " does not hold";
            }
        }
        return null;
    }

    private static boolean onlyFluents(List<Literal> goal, Vocabulary vocabulary) {
        return goal.stream().allMatch(l -> vocabulary.isFluent(l.atom().indicator()));
    }

    private static OperatorSchema find(PlanningProblem problem, GroundAction action) {
        for (OperatorSchema op : problem.operators()) {
            if (op.name().equals(action.operator()) && op.parameters().size() == action.args().size()) return op;
        }
        return null;
    }

    /** Backtracking match of a goal over fluents: positives bind variables, then negatives are tested. */
    static final class GoalMatcher {
        private GoalMatcher() { }

        static boolean satisfied(List<Literal> goal, SymbolicState state) {
            List<Literal> ordered = new ArrayList<>();
            goal.stream().filter(Literal::positive).forEach(ordered::add);
            goal.stream().filter(l -> !l.positive()).forEach(ordered::add);
            return match(ordered, 0, new HashMap<>(), state);
        }

        private static boolean match(List<Literal> goal, int i, Map<String, String> binding, SymbolicState state) {
            if (i == goal.size()) return true;
            Literal l = goal.get(i);
            if (!l.positive()) {
                boolean someInstance = state.atoms().stream().anyMatch(a -> unify(l.atom(), a, new HashMap<>(binding)) != null);
                return !someInstance && match(goal, i + 1, binding, state);
            }
            for (GroundAtom a : state) {
                Map<String, String> extended = unify(l.atom(), a, new HashMap<>(binding));
                if (extended != null && match(goal, i + 1, extended, state)) return true;
            }
            return false;
        }

        private static Map<String, String> unify(org.reknit.model.Atom pattern, GroundAtom a, Map<String, String> binding) {
            if (!pattern.predicate().equals(a.predicate()) || pattern.arity() != a.args().size()) return null;
            for (int k = 0; k < pattern.arity(); k++) {
                Term t = pattern.args().get(k);
                String value = a.args().get(k);
                if (t instanceof Term.Constant c) {
                    if (!sameConstant(c.name(), value)) return null;
                } else if (t instanceof Term.Variable v) {
                    String old = binding.putIfAbsent(v.name(), value);
                    if (old != null && !old.equals(value)) return null;
                } else {
                    return null;
                }
            }
            return binding;
        }

        private static boolean sameConstant(String a, String b) {
            return PrologTerms.sameConstant(a, b);
        }
    }
}
