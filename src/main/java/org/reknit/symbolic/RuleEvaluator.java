package org.reknit.symbolic;

import alice.tuprolog.InvalidTheoryException;
import alice.tuprolog.Parser;
import alice.tuprolog.Prolog;
import alice.tuprolog.Struct;
import alice.tuprolog.Term;
import alice.tuprolog.Theory;
import alice.tuprolog.Var;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.Iterator;
import java.util.List;
import java.util.Map;
import org.reknit.model.Literal;

/**
 * Judges derived predicates and builtins the plain Prolog way: the rules as written, consulted together
 * with the state's atoms as facts. Deliberately shares nothing with the planner's state-threaded rewrite,
 * so that validation checks it. The engine is created only when a problem needs it.
 */
final class RuleEvaluator {
    /** Creating an engine costs 5-9 ms warm; one per thread is reused, as every load replaces its theory. */
    private static final ThreadLocal<Prolog> ENGINES = ThreadLocal.withInitial(PrologTerms::newEngine);

    private final PlanningProblem problem;
    private final Vocabulary vocabulary;
    private Prolog engine;
    private SymbolicState loaded;

    RuleEvaluator(PlanningProblem problem, Vocabulary vocabulary) {
        this.problem = problem;
        this.vocabulary = vocabulary;
    }

    boolean holds(SymbolicState state, GroundAtom atom) {
        return solve(state, PrologTerms.atom(atom));
    }

    boolean goalHolds(SymbolicState state, List<Literal> goal) {
        Map<String, Var> variables = new HashMap<>();
        List<Term> positives = new ArrayList<>();
        List<Term> negatives = new ArrayList<>();
        for (Literal l : goal) {
            Struct atom = ProblemTheory.toStruct(l.atom(), variables);
            if (l.positive()) positives.add(atom);
            else negatives.add(new Struct("\\+", atom));
        }
        positives.addAll(negatives);
        return solve(state, PrologTerms.conjunction(positives));
    }

    private boolean solve(SymbolicState state, Term query) {
        load(state);
        return engine.solve(query).isSuccess();
    }

    private void load(SymbolicState state) {
        if (engine == null) {
            engine = ENGINES.get();
            loaded = null;
        }
        if (state.equals(loaded)) return;
        List<Term> clauses = new ArrayList<>();
        for (GroundAtom a : state) {
            if (vocabulary.isFluent(a.indicator())) clauses.add(PrologTerms.atom(a));
        }
        if (!problem.rules().isBlank()) {
            Iterator<Term> it = new Parser(problem.rules()).iterator();
            while (it.hasNext()) clauses.add(it.next());
        }
        try {
            engine.setTheory(new Theory(PrologTerms.list(clauses)));
        } catch (InvalidTheoryException e) {
            throw new IllegalArgumentException("rules: " + e.getMessage(), e);
        }
        loaded = state;
    }
}
