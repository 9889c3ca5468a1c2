package org.reknit.symbolic;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.BitSet;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import org.reknit.model.Atom;
import org.reknit.model.Literal;
import org.reknit.model.Term;

/**
 * The relevant operators grounded over the objects of their parameters' types, kept only when their
 * fluent preconditions are reachable in the delete relaxation (the same pass that proves many goals
 * unreachable without searching). Fluents get dense ids, so a state is a {@link BitSet}.
 */
final class GroundTask {
    /** Grounding beyond this is a modelling error for an embedded repair planner, not a search problem. */
    static final int MAX_GROUND_ACTIONS = 500_000;

    private final List<GroundAtom> atoms;
    private final Map<String, Integer> idByKey;
    private final Map<String, int[]> idsByIndicator;
    private final BitSet initial;
    private final List<GroundOperator> operators;
    private final Set<GroundAtom> reachable;
    private final Set<GroundAtom> deletable;

    private GroundTask(List<GroundAtom> atoms, BitSet initial, List<GroundOperator> operators,
                       Set<GroundAtom> reachable, Set<GroundAtom> deletable) {
        this.atoms = atoms;
        this.initial = initial;
        this.operators = operators;
        this.reachable = reachable;
        this.deletable = deletable;
        this.idByKey = new HashMap<>();
        Map<String, List<Integer>> byIndicator = new LinkedHashMap<>();
        for (int i = 0; i < atoms.size(); i++) {
            // keyed as Prolog spells the atom, so that 2.50 in the state and 2.5 in a goal are one fluent
            idByKey.put(PrologTerms.key(atoms.get(i)), i);
            byIndicator.computeIfAbsent(atoms.get(i).indicator(), k -> new ArrayList<>()).add(i);
        }
        this.idsByIndicator = new HashMap<>();
        byIndicator.forEach((k, v) -> idsByIndicator.put(k, v.stream().mapToInt(Integer::intValue).toArray()));
    }

    List<GroundAtom> atoms() {
        return atoms;
    }

    GroundAtom atom(int id) {
        return atoms.get(id);
    }

    /** The id of a fluent, or -1 when it can never be true. */
    int id(String key) {
        Integer id = idByKey.get(key);
        return id == null ? -1 : id;
    }

    int[] idsOf(String indicator) {
        return idsByIndicator.getOrDefault(indicator, new int[0]);
    }

    BitSet initial() {
        return initial;
    }

    Set<GroundAtom> reachable() {
        return reachable;
    }

    Set<GroundAtom> deletable() {
        return deletable;
    }

    List<GroundOperator> operators() {
        return operators;
    }

    static GroundTask build(PlanningProblem problem, Vocabulary vocabulary, RelevanceFilter.Relevant relevant) {
        return build(problem, vocabulary, relevant, new Groundings());
    }

    /**
     * The ground actions of operator schemas with all their effects, kept by a planner for the many goals and
     * worlds it is asked about: each goal's task only drops the effects on predicates irrelevant to it, and a
     * world that differs from an earlier one in its state (the next breakdown, the next trial of a model)
     * grounds only the schemas it has not seen. A schema's grounding is a function of the schema, the object
     * lists its parameters and variables range over (in order: they order the actions, hence which shortest
     * plan is found) and which of its precondition's predicates are fluents; the key is exactly that, compared
     * by value, so a world with other objects or another vocabulary grounds again. Least recently used
     * groundings are dropped beyond {@link #MAX_CACHED_ACTIONS} ground actions. Lists kept here are never changed.
     */
    static final class Groundings {
        static final int MAX_CACHED_ACTIONS = 200_000;

        private record Key(OperatorSchema op, List<List<String>> domains, List<Boolean> fluentPreconditions) { }

        private final LinkedHashMap<Key, List<AtomAction>> bySchema = new LinkedHashMap<>(64, 0.75f, true);
        private int actions;
        private long built;

        private List<AtomAction> of(OperatorSchema op, PlanningProblem problem, Vocabulary vocabulary) {
            List<Boolean> fluent = new ArrayList<>(op.precondition().size());
            for (Literal l : op.precondition()) fluent.add(vocabulary.isFluent(l.atom().indicator()));
            Key key = new Key(op, OperatorVariables.domains(op, problem), fluent);
            List<AtomAction> ground = bySchema.get(key);
            if (ground == null) {
                ground = new ArrayList<>();
                ground(op, problem, vocabulary, null, ground);
                built++;
                if (ground.size() <= MAX_CACHED_ACTIONS) {
                    java.util.Iterator<List<AtomAction>> eldest = bySchema.values().iterator();
                    while (eldest.hasNext() && actions + ground.size() > MAX_CACHED_ACTIONS) {
                        actions -= eldest.next().size();
                        eldest.remove();
                    }
                    bySchema.put(key, ground);
                    actions += ground.size();
                }
            }
            return ground;
        }

        /** How many schemas were grounded (not found here), for tests. */
        long built() {
            return built;
        }
    }

    static GroundTask build(PlanningProblem problem, Vocabulary vocabulary, RelevanceFilter.Relevant relevant,
                            Groundings groundings) {
        Set<String> keep = relevant.predicates();
        List<AtomAction> candidates = new ArrayList<>();
        for (OperatorSchema op : relevant.operators()) {
            for (AtomAction c : groundings.of(op, problem, vocabulary)) candidates.add(c.keeping(keep));
            if (candidates.size() > MAX_GROUND_ACTIONS) throw tooManyGroundActions();
        }

        Set<GroundAtom> start = new TreeSet<>();
        for (GroundAtom a : problem.initial()) if (keep.contains(a.indicator())) start.add(a);
        // hashed rather than sorted while the fixpoint looks atoms up (a tree compares strings at every level)
        Set<GroundAtom> reached = new HashSet<>(start);
        boolean[] enabled = relax(candidates, reached);

        List<GroundAtom> atoms = new ArrayList<>(reached);
        java.util.Collections.sort(atoms);
        Map<GroundAtom, Integer> ids = new HashMap<>();
        for (int i = 0; i < atoms.size(); i++) ids.put(atoms.get(i), i);
        BitSet initial = new BitSet(atoms.size());
        for (GroundAtom a : start) initial.set(ids.get(a));

        List<GroundOperator> operators = new ArrayList<>();
        Set<GroundAtom> deletable = new HashSet<>();
        for (int i = 0; i < candidates.size(); i++) {
            if (!enabled[i]) continue;
            AtomAction c = candidates.get(i);
            operators.add(new GroundOperator(c.action, idsOf(c.pos, ids), idsOf(c.neg, ids), c.prologPre,
                    idsOf(c.add, ids), idsOf(c.del, ids)));
            deletable.addAll(c.del);
        }
        return new GroundTask(List.copyOf(atoms), initial, List.copyOf(operators), reached, deletable);
    }

    private SuccessorIndex successorIndex;

    /** The applicability index of this task's actions, built on first use and kept with the task. */
    synchronized SuccessorIndex successorIndex() {
        if (successorIndex == null) successorIndex = new SuccessorIndex(operators(), atoms().size());
        return successorIndex;
    }

    /**
     * The ids of the goal's ground positive fluent literals (the others are left out), or null when one of
     * them names a fluent that can never be true.
     */
    int[] positiveGroundFluents(List<Literal> goal, Vocabulary vocabulary) {
        List<Integer> ids = new ArrayList<>();
        for (Literal l : goal) {
            if (!l.positive() || !vocabulary.isFluent(l.atom().indicator()) || !isGround(l.atom())) continue;
            int id = id(PrologTerms.key(groundGoalAtom(l.atom())));
            if (id < 0) return null;
            ids.add(id);
        }
        return ids.stream().mapToInt(Integer::intValue).toArray();
    }

    /** A goal of ground fluent literals only, as ids (the Java fast path of the goal test); null otherwise. */
    record FluentGoal(int[] pos, int[] neg) { }

    FluentGoal fluentGoal(List<Literal> goal, Vocabulary vocabulary) {
        List<Integer> pos = new ArrayList<>();
        List<Integer> neg = new ArrayList<>();
        for (Literal l : goal) {
            if (!vocabulary.isFluent(l.atom().indicator()) || !isGround(l.atom())) return null;
            int id = id(PrologTerms.key(groundGoalAtom(l.atom())));
            if (l.positive()) {
                if (id < 0) return null; // never true: leave it to the general test (relaxed reachability says so first)
                pos.add(id);
            } else if (id >= 0) {
                neg.add(id);
            }
        }
        return new FluentGoal(pos.stream().mapToInt(Integer::intValue).toArray(),
                neg.stream().mapToInt(Integer::intValue).toArray());
    }

    static boolean isGround(Atom a) {
        return a.args().stream().allMatch(t -> t instanceof Term.Constant);
    }

    static GroundAtom groundGoalAtom(Atom a) {
        return new GroundAtom(a.predicate(), a.args().stream().map(t -> ((Term.Constant) t).name()).toList());
    }

    /** Whether {@code ground} is an instance of goal atom {@code pattern} (variables bound consistently). */
    static boolean matches(Atom pattern, GroundAtom ground) {
        if (!pattern.predicate().equals(ground.predicate()) || pattern.arity() != ground.args().size()) return false;
        Map<String, String> binding = new HashMap<>();
        for (int i = 0; i < pattern.arity(); i++) {
            Term t = pattern.args().get(i);
            String value = ground.args().get(i);
            if (t instanceof Term.Constant c) {
                if (!PrologTerms.sameConstant(c.name(), value)) return false;
            } else if (t instanceof Term.Variable v) {
                String old = binding.putIfAbsent(v.name(), value);
                if (old != null && !old.equals(value)) return false;
            } else {
                return false;
            }
        }
        return true;
    }

    /** The ids of the atoms that have one, each once, in order (a loop: this runs for every ground action). */
    private static int[] idsOf(List<GroundAtom> list, Map<GroundAtom, Integer> ids) {
        int[] out = new int[list.size()];
        int n = 0;
        for (GroundAtom a : list) {
            Integer id = ids.get(a);
            if (id == null) continue;
            boolean seen = false;
            for (int k = 0; k < n && !seen; k++) seen = out[k] == id;
            if (!seen) out[n++] = id;
        }
        return n == out.length ? out : java.util.Arrays.copyOf(out, n);
    }

    /** The delete-relaxation fixpoint, counter based: marks the candidates whose fluent preconditions become reachable. */
    private static boolean[] relax(List<AtomAction> candidates, Set<GroundAtom> reached) {
        boolean[] enabled = new boolean[candidates.size()];
        int[] missing = new int[candidates.size()];
        Map<GroundAtom, List<Integer>> waiting = new HashMap<>();
        ArrayDeque<Integer> ready = new ArrayDeque<>();
        for (int i = 0; i < candidates.size(); i++) {
            List<GroundAtom> pos = candidates.get(i).pos;
            for (int q = 0; q < pos.size(); q++) {
                GroundAtom a = pos.get(q);
                if (pos.subList(0, q).contains(a)) continue;
                if (!reached.contains(a)) {
                    missing[i]++;
                    waiting.computeIfAbsent(a, k -> new ArrayList<>()).add(i);
                }
            }
            if (missing[i] == 0) ready.add(i);
        }
        while (!ready.isEmpty()) {
            int i = ready.poll();
            enabled[i] = true;
            for (GroundAtom a : candidates.get(i).add) {
                if (reached.add(a)) {
                    for (int j : waiting.getOrDefault(a, List.of())) {
                        if (--missing[j] == 0) ready.add(j);
                    }
                }
            }
        }
        return enabled;
    }

    /** A ground action over atoms, before the relaxed analysis keeps it and its atoms get ids. */
    private record AtomAction(GroundAction action, List<GroundAtom> pos, List<GroundAtom> neg,
                              List<GroundOperator.GroundLiteral> prologPre, List<GroundAtom> add, List<GroundAtom> del) {
        /** This action with its effects on other predicates than {@code keep} left out. */
        AtomAction keeping(Set<String> keep) {
            List<GroundAtom> a = only(add, keep);
            List<GroundAtom> d = only(del, keep);
            return a == add && d == del ? this : new AtomAction(action, pos, neg, prologPre, a, d);
        }

        private static List<GroundAtom> only(List<GroundAtom> atoms, Set<String> keep) {
            for (GroundAtom x : atoms) {
                if (!keep.contains(x.indicator())) {
                    List<GroundAtom> kept = new ArrayList<>(atoms.size());
                    for (GroundAtom y : atoms) if (keep.contains(y.indicator())) kept.add(y);
                    return kept;
                }
            }
            return atoms;
        }
    }

    private static IllegalArgumentException tooManyGroundActions() {
        return new IllegalArgumentException("more than " + MAX_GROUND_ACTIONS
                + " ground actions; too many objects for the operators' parameters");
    }

    private static void ground(OperatorSchema op, PlanningProblem problem, Vocabulary vocabulary, Set<String> keep,
                               List<AtomAction> out) {
        List<Parameter> params = op.parameters();
        List<List<String>> domains = new ArrayList<>();
        for (Parameter p : params) domains.add(problem.objectsOf(p.type()));
        int[] index = new int[params.size()];
        for (List<String> d : domains) if (d.isEmpty()) return;
        List<Map<String, String>> existentials = OperatorVariables.bindings(op, problem, MAX_GROUND_ACTIONS);
        Map<String, String> binding = new HashMap<>();
        while (true) {
            binding.clear();
            List<String> args = new ArrayList<>();
            for (int k = 0; k < params.size(); k++) {
                String value = domains.get(k).get(index[k]);
                binding.put(params.get(k).name(), value);
                args.add(value);
            }
            // One ground action per instance of the precondition's variables: they are not parameters, so each
            // instance is the same step of a plan, applicable when any of them is.
            for (Map<String, String> vars : existentials) {
                out.add(atomAction(op, args, binding, vars, problem, vocabulary, keep));
                if (out.size() > MAX_GROUND_ACTIONS) throw tooManyGroundActions();
            }
            if (!Combinations.next(index, domains)) return;
        }
    }

    private static AtomAction atomAction(OperatorSchema op, List<String> args, Map<String, String> binding,
                                        Map<String, String> vars, PlanningProblem problem, Vocabulary vocabulary,
                                        Set<String> keep) {
        List<GroundAtom> pos = new ArrayList<>();
        List<GroundAtom> neg = new ArrayList<>();
        List<GroundOperator.GroundLiteral> prolog = new ArrayList<>();
        for (Literal l : op.precondition()) {
            for (GroundAtom a : OperatorVariables.instances(l, binding, vars, problem)) {
                if (vocabulary.isFluent(a.indicator())) {
                    (l.positive() ? pos : neg).add(a);
                } else {
                    prolog.add(new GroundOperator.GroundLiteral(l.positive(), a));
                }
            }
        }
        List<GroundAtom> add = new ArrayList<>();
        for (Atom a : op.addEffects()) if (keep == null || keep.contains(a.indicator())) add.add(GroundAtom.substitute(a, binding));
        List<GroundAtom> del = new ArrayList<>();
        for (Atom a : op.deleteEffects()) if (keep == null || keep.contains(a.indicator())) del.add(GroundAtom.substitute(a, binding));
        return new AtomAction(new GroundAction(op.name(), args), pos, neg, prolog, add, del);
    }
}
