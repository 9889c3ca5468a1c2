package org.reknit.symbolic;

import alice.tuprolog.Int;
import alice.tuprolog.Struct;
import alice.tuprolog.Term;
import alice.tuprolog.Var;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.reknit.model.Literal;

/**
 * The per-problem clauses added to the planner theory, in three groups installed separately: {@code goal/1}
 * (per goal), {@code derived_pre/2} (per ground task) and the state-threaded rules (per world). Goal
 * literals are tested positives first, so a variable shared with a negative literal is bound before the
 * negation is tried; a variable that occurs only in negative literals reads "no instance is true".
 */
final class ProblemTheory {
    private final List<Struct> clauses = new ArrayList<>();
    private final Set<String> indicators = new LinkedHashSet<>();

    /** {@code goal/1}: depends on the goal (and, for the Java fast path, on the task's fluent ids). */
    static ProblemTheory goal(List<Literal> goal, Vocabulary vocabulary, GroundTask task) {
        ProblemTheory theory = new ProblemTheory();
        Var state = new Var("S");
        Term goalBody = task.fluentGoal(goal, vocabulary) != null ? new Struct("rk_goal", state)
                : goalBody(goal, vocabulary, state);
        theory.add(PrologTerms.clause(new Struct("goal", state), goalBody));
        return theory;
    }

    /** {@code derived_pre/2}: the derived and builtin preconditions of the task's ground actions. */
    static ProblemTheory derivedPreconditions(Vocabulary vocabulary, GroundTask task) {
        ProblemTheory theory = new ProblemTheory();
        List<GroundOperator> ops = task.operators();
        for (int i = 0; i < ops.size(); i++) {
            if (ops.get(i).prologPre().isEmpty()) continue;
            Var s = new Var("S");
            List<Term> tests = new ArrayList<>();
            for (GroundOperator.GroundLiteral l : ops.get(i).prologPre()) {
                Term test = test(PrologTerms.atom(l.atom()), vocabulary, s);
                tests.add(l.positive() ? test : new Struct("\\+", test));
            }
            theory.add(PrologTerms.clause(new Struct("derived_pre", new Int(i), s), PrologTerms.conjunction(tests)));
        }
        // keeps derived_pre/2 defined, so that no call of it fails for want of a clause
        theory.add(PrologTerms.clause(new Struct("derived_pre", new Struct("none"), new Var("Any")), new Struct("fail")));
        return theory;
    }

    /** The state-threaded rules: depend on the world only. */
    static ProblemTheory rules(Vocabulary vocabulary) {
        ProblemTheory theory = new ProblemTheory();
        for (Struct rule : vocabulary.rules().stateThreaded(vocabulary.fluents(), vocabulary.derived())) theory.add(rule);
        return theory;
    }

    static Term goalBody(List<Literal> goal, Vocabulary vocabulary, Term state) {
        Map<String, Var> variables = new HashMap<>();
        List<Term> positives = new ArrayList<>();
        List<Term> negatives = new ArrayList<>();
        for (Literal l : goal) {
            Term test = test(toStruct(l.atom(), variables), vocabulary, state);
            if (l.positive()) positives.add(test);
            else negatives.add(new Struct("\\+", test));
        }
        positives.addAll(negatives);
        return PrologTerms.conjunction(positives);
    }

    static Struct toStruct(org.reknit.model.Atom atom, Map<String, Var> variables) {
        Term[] args = new Term[atom.arity()];
        for (int i = 0; i < args.length; i++) {
            org.reknit.model.Term t = atom.args().get(i);
            if (t instanceof org.reknit.model.Term.Constant c) args[i] = PrologTerms.constant(c.name());
            else if (t instanceof org.reknit.model.Term.Variable v) args[i] = variables.computeIfAbsent(v.name(), Var::new);
            else throw new IllegalArgumentException("unresolved slot in " + atom);
        }
        return PrologTerms.struct(atom.predicate(), args);
    }

    private static Term test(Struct atom, Vocabulary vocabulary, Term state) {
        Vocabulary.Kind kind = vocabulary.kind(PrologTerms.indicator(atom));
        if (kind == Vocabulary.Kind.DERIVED) return RuleSet.derivedCall(atom, state);
        if (kind == Vocabulary.Kind.FLUENT) return RuleSet.fluentCall(atom, state);
        return atom;
    }

    private void add(Struct clause) {
        clauses.add(clause);
        indicators.add(PrologTerms.indicator(RuleSet.head(clause)));
    }

    List<Struct> clauses() {
        return clauses;
    }

    /** The predicates these clauses define, as name/arity, to be abolished before the next problem. */
    Set<String> indicators() {
        return indicators;
    }
}
