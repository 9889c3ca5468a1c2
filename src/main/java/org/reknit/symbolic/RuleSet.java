package org.reknit.symbolic;

import alice.tuprolog.InvalidTermException;
import alice.tuprolog.Parser;
import alice.tuprolog.Struct;
import alice.tuprolog.Term;
import alice.tuprolog.Var;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * The Prolog clauses that define derived predicates, parsed once. Knows which predicates each rule body
 * uses (for relevance and checking) and rewrites the clauses so that every fluent test reads an explicit
 * state argument instead of the database: {@code passable(D) :- open(D), \+ locked(D).} becomes
 * {@code 'passable$d'(D, S) :- rk_fluent(S, open(D)), \+ rk_fluent(S, locked(D)).}
 */
final class RuleSet {
    /** Builtins that rule bodies, preconditions and goals may use besides fluents and derived predicates. */
    static final Set<String> BUILTINS = Set.of(
            "true/0", "fail/0", "false/0", "!/0",
            "=/2", "\\=/2", "==/2", "\\==/2", "@</2", "@>/2", "@=</2", "@>=/2",
            "</2", ">/2", "=</2", ">=/2", "=:=/2", "=\\=/2", "is/2",
            "atom/1", "number/1", "integer/1", "float/1", "atomic/1", "var/1", "nonvar/1", "ground/1",
            "member/2");

    private final List<Struct> clauses;
    private final Map<String, Set<String>> bodyPredicatesByHead;

    private RuleSet(List<Struct> clauses, Map<String, Set<String>> bodyPredicatesByHead) {
        this.clauses = clauses;
        this.bodyPredicatesByHead = bodyPredicatesByHead;
    }

    static RuleSet parse(String text, Set<String> derived) {
        List<Struct> clauses = new ArrayList<>();
        Map<String, Set<String>> uses = new LinkedHashMap<>();
        if (text != null && !text.isBlank()) {
            try {
                Iterator<Term> it = new Parser(text).iterator();
                while (it.hasNext()) {
                    Term t = it.next();
                    if (!(t instanceof Struct clause)) throw new IllegalArgumentException("rules: not a clause: " + t);
                    Struct head = head(clause);
                    String indicator = PrologTerms.indicator(head);
                    if (!derived.contains(indicator)) {
                        throw new IllegalArgumentException("rules: clause for " + indicator
                                + ", which is not declared as a derived predicate " + derived);
                    }
                    Set<String> used = uses.computeIfAbsent(indicator, k -> new LinkedHashSet<>());
                    collectGoals(body(clause), used);
                    clauses.add(clause);
                }
            } catch (InvalidTermException e) {
                throw new IllegalArgumentException("rules: cannot parse Prolog (line " + e.line + "): " + e.getMessage(), e);
            } catch (IllegalStateException e) {
                throw new IllegalArgumentException("rules: cannot parse Prolog: " + e.getMessage(), e);
            } catch (RuntimeException e) {
                if (e instanceof IllegalArgumentException) throw e;
                if (e.getCause() instanceof InvalidTermException ite) {
                    throw new IllegalArgumentException("rules: cannot parse Prolog: " + ite.getMessage(), e);
                }
                throw new IllegalArgumentException("rules: cannot parse Prolog: " + e, e);
            }
        }
        return new RuleSet(List.copyOf(clauses), uses);
    }

    static Struct head(Struct clause) {
        Term h = clause.getName().equals(":-") && clause.getArity() == 2 ? clause.getArg(0).getTerm() : clause;
        if (!(h instanceof Struct s)) throw new IllegalArgumentException("rules: bad clause head in " + clause);
        return s;
    }

    static Term body(Struct clause) {
        return clause.getName().equals(":-") && clause.getArity() == 2 ? clause.getArg(1).getTerm() : new Struct("true");
    }

    List<Struct> clauses() {
        return clauses;
    }

    boolean isEmpty() {
        return clauses.isEmpty();
    }

    /** Predicate indicators used in the bodies of the rules for {@code derivedIndicator} (not transitively). */
    Set<String> bodyPredicates(String derivedIndicator) {
        return bodyPredicatesByHead.getOrDefault(derivedIndicator, Set.of());
    }

    /** All predicate indicators used in any rule body. */
    Set<String> allBodyPredicates() {
        Set<String> all = new LinkedHashSet<>();
        bodyPredicatesByHead.values().forEach(all::addAll);
        return all;
    }

    private static void collectGoals(Term goal, Set<String> out) {
        Term g = goal.getTerm();
        if (g instanceof Var) throw new IllegalArgumentException("rules: a variable used as a goal is not supported");
        if (!(g instanceof Struct s)) throw new IllegalArgumentException("rules: not a goal: " + g);
        switch (PrologTerms.indicator(s)) {
            case ",/2", ";/2", "->/2" -> {
                collectGoals(s.getArg(0), out);
                collectGoals(s.getArg(1), out);
            }
            case "\\+/1", "not/1" -> collectGoals(s.getArg(0), out);
            case "findall/3" -> collectGoals(s.getArg(1), out);
            case "forall/2" -> {
                collectGoals(s.getArg(0), out);
                collectGoals(s.getArg(1), out);
            }
            default -> out.add(PrologTerms.indicator(s));
        }
    }

    /** The name of the state-threaded predicate that implements derived predicate {@code name}. */
    static String derivedName(String name) {
        return name + "$d";
    }

    /** A call of derived atom {@code atom} in state {@code state}: its arguments, then the state. */
    static Struct derivedCall(Struct atom, Term state) {
        Term[] args = new Term[atom.getArity() + 1];
        for (int i = 0; i < atom.getArity(); i++) args[i] = atom.getArg(i);
        args[atom.getArity()] = state;
        return new Struct(derivedName(atom.getName()), args);
    }

    static Struct fluentCall(Struct atom, Term state) {
        return new Struct(atom.isGround() ? "rk_holds" : "rk_fluent", state, atom);
    }

    /** The rules rewritten to thread the state; {@code fluents} tell fluent tests from builtins. */
    List<Struct> stateThreaded(Set<String> fluents, Set<String> derived) {
        List<Struct> out = new ArrayList<>();
        for (Struct clause : clauses) {
            Var state = new Var("S_");
            Struct head = derivedCall(head(clause), state);
            out.add(PrologTerms.clause(head, rewriteGoal(body(clause), state, fluents, derived)));
        }
        return out;
    }

    static Term rewriteGoal(Term goal, Term state, Set<String> fluents, Set<String> derived) {
        Struct s = (Struct) goal.getTerm();
        String indicator = PrologTerms.indicator(s);
        switch (indicator) {
            case ",/2", ";/2", "->/2" -> {
                return new Struct(s.getName(), rewriteGoal(s.getArg(0), state, fluents, derived),
                        rewriteGoal(s.getArg(1), state, fluents, derived));
            }
            case "\\+/1", "not/1" -> {
                return new Struct("\\+", rewriteGoal(s.getArg(0), state, fluents, derived));
            }
            case "findall/3" -> {
                return new Struct("findall", s.getArg(0), rewriteGoal(s.getArg(1), state, fluents, derived), s.getArg(2));
            }
            case "forall/2" -> {
                Term cond = rewriteGoal(s.getArg(0), state, fluents, derived);
                Term action = rewriteGoal(s.getArg(1), state, fluents, derived);
                return new Struct("\\+", new Struct(",", cond, new Struct("\\+", action)));
            }
            default -> {
                if (derived.contains(indicator)) return derivedCall(s, state);
                if (fluents.contains(indicator)) return fluentCall(s, state);
                if (BUILTINS.contains(indicator)) return s;
                throw new IllegalArgumentException("rules: unknown predicate " + indicator
                        + " (neither a fluent, a derived predicate nor a supported builtin)");
            }
        }
    }
}
