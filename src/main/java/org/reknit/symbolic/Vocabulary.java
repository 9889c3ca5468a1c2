package org.reknit.symbolic;

import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import org.reknit.model.Atom;
import org.reknit.model.Literal;
import org.reknit.model.Term;

/**
 * What the predicates of a problem are: fluents (stored in states), derived predicates (defined by the
 * rules) and builtins. Building it checks the problem and says clearly what is wrong, because tuProlog
 * lets a call of an unknown predicate fail silently.
 */
// public for the PDDL export (org.reknit.pddl), which speaks this vocabulary too
public final class Vocabulary {
    public enum Kind { FLUENT, DERIVED, BUILTIN }

    private final Set<String> fluents;
    private final Set<String> derived;
    private final RuleSet rules;

    private Vocabulary(Set<String> fluents, Set<String> derived, RuleSet rules) {
        this.fluents = fluents;
        this.derived = derived;
        this.rules = rules;
    }

    public static Vocabulary check(PlanningProblem problem) {
        Vocabulary vocabulary = checkWorld(problem);
        vocabulary.checkGoal(problem.goal());
        return vocabulary;
    }

    /**
     * Checks what does not depend on the goal (fluents, rules, operators); {@link #checkGoal} checks a goal
     * against it. The planner caches the result per world.
     */
    static Vocabulary checkWorld(PlanningProblem problem) {
        Set<String> derived = Set.copyOf(problem.derivedPredicates());
        Set<String> fluents = new LinkedHashSet<>(problem.declaredFluents());
        for (GroundAtom a : problem.initial()) fluents.add(a.indicator());
        for (OperatorSchema op : problem.operators()) {
            for (Atom a : op.addEffects()) fluents.add(a.indicator());
            for (Atom a : op.deleteEffects()) fluents.add(a.indicator());
        }
        for (String d : derived) {
            if (fluents.contains(d)) {
                throw new IllegalArgumentException("derived predicate " + d
                        + " is also a fluent (in the state or an operator effect); derived predicates are never effects");
            }
        }
        RuleSet rules = RuleSet.parse(problem.rules(), derived);
        Vocabulary vocabulary = new Vocabulary(Set.copyOf(fluents), derived, rules);
        for (String used : rules.allBodyPredicates()) {
            if (vocabulary.kind(used) == null) {
                throw new IllegalArgumentException("rules use unknown predicate " + used
                        + " (neither a fluent, a derived predicate nor a supported builtin)");
            }
        }
        rules.stateThreaded(vocabulary.fluents, derived); // throws on unsupported constructs
        for (OperatorSchema op : problem.operators()) vocabulary.checkOperator(op, problem);
        return vocabulary;
    }

    void checkGoal(List<Literal> goal) {
        for (Literal l : goal) checkGoalLiteral(l);
    }

    public Kind kind(String indicator) {
        if (derived.contains(indicator)) return Kind.DERIVED;
        if (fluents.contains(indicator)) return Kind.FLUENT;
        if (RuleSet.BUILTINS.contains(indicator)) return Kind.BUILTIN;
        return null;
    }

    public boolean isFluent(String indicator) {
        return kind(indicator) == Kind.FLUENT;
    }

    public Set<String> fluents() {
        return fluents;
    }

    public Set<String> derived() {
        return derived;
    }

    public RuleSet rules() {
        return rules;
    }

    private void checkOperator(OperatorSchema op, PlanningProblem problem) {
        String where = "operator " + op.name();
        Set<String> names = new LinkedHashSet<>();
        for (Parameter p : op.parameters()) {
            if (!names.add(p.name())) throw new IllegalArgumentException(where + ": parameter ?" + p.name() + " twice");
        }
        for (Literal l : op.precondition()) {
            requireKnown(l.atom(), where + " precondition");
            checkOperatorArgs(op, l.atom(), where + " precondition", true);
        }
        for (Atom a : op.addEffects()) checkEffect(op, a, where + " add effect");
        for (Atom a : op.deleteEffects()) checkEffect(op, a, where + " delete effect");
    }

    private void checkEffect(OperatorSchema op, Atom a, String where) {
        if (derived.contains(a.indicator())) {
            throw new IllegalArgumentException(where + ": derived predicate " + a.indicator() + " cannot be an effect");
        }
        checkOperatorArgs(op, a, where, false);
    }

    /** Variables are allowed in a precondition (existential, see OperatorVariables), not in effects. */
    private static void checkOperatorArgs(OperatorSchema op, Atom a, String where, boolean variablesAllowed) {
        for (Term t : a.args()) {
            if (t instanceof Term.TaskSlot ref && op.parameter(ref.slot()) == null) {
                throw new IllegalArgumentException(where + ": " + a + " uses ?" + ref.slot()
                        + ", which is not a parameter of " + op.name());
            }
            if (t instanceof Term.Variable v && !variablesAllowed) {
                throw new IllegalArgumentException(where + ": " + a + " uses variable " + v.name()
                        + "; operators take parameters (?slot), not variables");
            }
        }
    }

    private void checkGoalLiteral(Literal l) {
        requireKnown(l.atom(), "goal");
        for (Term t : l.atom().args()) {
            if (t instanceof Term.TaskSlot ref) {
                throw new IllegalArgumentException("goal: " + l.atom() + " still refers to slot ?" + ref.slot()
                        + "; give its symbol or an existential variable");
            }
        }
    }

    private void requireKnown(Atom a, String where) {
        if (kind(a.indicator()) == null) {
            throw new IllegalArgumentException(where + ": unknown predicate " + a.indicator() + " in " + a
                    + " (neither a fluent of the problem, a derived predicate nor a supported builtin)");
        }
    }

    /** The non-builtin predicates a literal list needs, derived predicates expanded through their rules. */
    Set<String> closure(List<Literal> literals) {
        Set<String> out = new LinkedHashSet<>();
        for (Literal l : literals) addWithRules(l.atom().indicator(), out);
        return out;
    }

    void addWithRules(String indicator, Set<String> out) {
        if (kind(indicator) == Kind.BUILTIN || !out.add(indicator)) return;
        if (derived.contains(indicator)) {
            for (String used : rules.bodyPredicates(indicator)) addWithRules(used, out);
        }
    }
}
