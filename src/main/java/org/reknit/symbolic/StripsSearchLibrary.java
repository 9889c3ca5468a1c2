package org.reknit.symbolic;

import alice.tuprolog.Int;
import alice.tuprolog.Library;
import alice.tuprolog.Struct;
import alice.tuprolog.Term;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * The hot loops of the Prolog planner, as tuProlog predicates: the state store and visited set
 * ({@link StateStore}), applicability ({@link SuccessorIndex}), successor construction, the A* open list and
 * h_max, and the bounds. tuProlog indexes only first arguments and has no sort/2, so an assert-based visited
 * set makes breadth-first search quadratic; here a state is an integer handle into the store.
 *
 * <p>Two ways to expand: {@code rk_expand/3} and {@code rk_expand_astar/2} expand states wholly in Java, for
 * tasks whose actions have fluent preconditions only; when some action has a derived or builtin
 * precondition, the theory walks the actions itself ({@code rk_applicable/2}, {@code rk_action/3}) and
 * judges those preconditions in Prolog before {@code rk_next/3} or {@code rk_push/3}.
 */
public final class StripsSearchLibrary extends Library {
    private static final long serialVersionUID = 1L;

    enum Stop { NONE, STATES, TIME }

    private static final Struct STOP = new Struct("stop");
    private static final Struct OPEN = new Struct("open");

    private transient SearchStrategy strategy = SearchStrategy.BREADTH_FIRST;
    private transient GroundTask task;
    private transient SuccessorIndex index;
    private transient StateStore store;
    private transient long[] current;
    private transient long[] next;
    private transient int[] buffer;
    private transient boolean derivedPreconditions;
    private transient int maxStates;
    private transient volatile Stop stop = Stop.NONE;
    private transient Struct[] atomTerms;
    private transient int layerStart;
    private transient int applicableState = -1;
    private transient Term[] applicable = new Term[0];
    private transient GroundTask.FluentGoal fluentGoal;
    // A*
    private transient OpenList open;
    private transient HMax hmax;
    private transient int[] bestG;
    private transient int[] h;
    private transient int maxLength;
    private transient boolean cutByLength;

    @Override
    public String getName() {
        return "reknit.StripsSearchLibrary";
    }

    void strategy(SearchStrategy chosen) {
        strategy = chosen;
    }

    /** Starts a search: forgets the previous one, installs the task's initial state as handle 0. */
    void begin(GroundTask newTask, GroundTask.FluentGoal goal, int[] hmaxTargets, PlannerBounds bounds) {
        task = newTask;
        index = newTask.successorIndex();
        fluentGoal = goal;
        store = new StateStore(newTask.atoms().size());
        current = new long[store.words()];
        next = new long[store.words()];
        buffer = new int[index.size()];
        derivedPreconditions = newTask.operators().stream().anyMatch(op -> !op.prologPre().isEmpty());
        maxStates = bounds.maxStates();
        maxLength = bounds.maxPlanLength();
        stop = Stop.NONE;
        atomTerms = new Struct[newTask.atoms().size()];
        applicableState = -1;
        long[] initial = StateStore.pack(newTask.initial(), store.words());
        store.add(initial, -1, -1);
        layerStart = store.size();
        if (strategy == SearchStrategy.ASTAR_HMAX) {
            hmax = new HMax(newTask, hmaxTargets == null ? new int[0] : hmaxTargets);
            open = new OpenList();
            bestG = new int[64];
            h = new int[64];
            cutByLength = false;
            record(0, 0, hmax.estimate(initial));
        }
    }

    /** Frees the per-search memory (the engine outlives searches). */
    void end() {
        store = null;
        current = null;
        next = null;
        buffer = null;
        task = null;
        index = null;
        atomTerms = null;
        applicableState = -1;
        applicable = new Term[0];
        open = null;
        hmax = null;
        bestG = null;
        h = null;
    }

    void stopForTime() {
        stop = Stop.TIME;
    }

    Stop stopReason() {
        return stop;
    }

    int statesGenerated() {
        return store.size();
    }

    /** The actions leading from the initial state to {@code handle}, in order. */
    List<GroundAction> planTo(int handle) {
        List<GroundAction> reversed = new ArrayList<>();
        for (int s = handle; store.parent(s) >= 0; s = store.parent(s)) reversed.add(index.op(store.via(s)).action());
        java.util.Collections.reverse(reversed);
        return reversed;
    }

    private static int handle(Term t) {
        return ((alice.tuprolog.Number) t.getTerm()).intValue();
    }

    private boolean isGoal(long[] state) {
        return SuccessorIndex.holdsAll(state, fluentGoal.pos()) && SuccessorIndex.holdsNone(state, fluentGoal.neg());
    }

    // ---- predicates called from strips-search.pl ----

    public boolean rk_initial_1(Term s) {
        return unify(s, new Int(0));
    }

    /** Which loop the theory runs: {@code bfs(E)} or {@code astar(E)}, E = java (whole states here) or prolog. */
    public boolean rk_strategy_1(Term chosen) {
        Struct expand = new Struct(derivedPreconditions ? "prolog" : "java");
        return unify(chosen, new Struct(strategy == SearchStrategy.ASTAR_HMAX ? "astar" : "bfs", expand));
    }

    /**
     * Expands the states {@code From .. To-1} in order, in Java (breadth-first, no derived preconditions).
     * Result: {@code found(S)} for the first goal state generated (when the goal is ground fluents), else
     * {@code open(G0, G1)} or {@code stop(G0, G1)} (a bound was hit) with the handles generated, which the
     * theory still has to test when the goal needs Prolog (the range is empty when Java tested it).
     */
    public boolean rk_expand_3(Term from, Term to, Term result) {
        int first = store.size();
        int end = handle(to);
        for (int s = handle(from); s < end; s++) {
            store.read(s, current);
            int n = index.applicable(current, buffer);
            for (int k = 0; k < n; k++) {
                if (stop != Stop.NONE) return unify(result, range("stop", first));
                index.apply(current, buffer[k], next);
                if (store.find(next) >= 0) continue;
                if (store.size() >= maxStates) {
                    stop = Stop.STATES;
                    return unify(result, range("stop", first));
                }
                int added = store.add(next, s, buffer[k]);
                if (fluentGoal != null && isGoal(next)) return unify(result, new Struct("found", new Int(added)));
            }
        }
        return unify(result, range("open", first));
    }

    private Struct range(String name, int first) {
        int from = fluentGoal != null ? store.size() : first;
        return new Struct(name, new Int(from), new Int(store.size()));
    }

    /**
     * Per-action expansion, for tasks with derived preconditions: N = the number of ground actions applicable
     * in S on fluents alone whose result is worth trying (breadth-first: a state not generated before; A*: not
     * reached before by a path as short); they are remembered, in problem order, for rk_action/3.
     */
    public boolean rk_applicable_2(Term s, Term count) {
        int from = handle(s);
        store.read(from, current);
        int found = index.applicable(current, buffer);
        if (applicable.length < found) applicable = new Term[Math.max(found, applicable.length * 2)];
        int n = 0;
        for (int k = 0; k < found; k++) {
            int i = buffer[k];
            // an action leading to a state already generated would fail in rk_next: leave it out here,
            // where it costs a bit-set copy rather than a round of Prolog resolution
            index.apply(current, i, next);
            int old = store.find(next);
            if (old >= 0 && (open == null || bestG[old] <= bestG[from] + 1)) continue;
            applicable[n++] = index.op(i).prologPre().isEmpty() ? new Int(i) : new Struct("d", new Int(i));
        }
        applicableState = from;
        return unify(count, new Int(n));
    }

    public boolean rk_action_3(Term s, Term k, Term action) {
        if (handle(s) != applicableState) {
            throw new IllegalStateException("rk_action/3 before rk_applicable/2 for state " + handle(s));
        }
        return unify(action, applicable[handle(k)]);
    }

    /** Breadth-first: S2 = result of action I in S if that state is new; fails on a duplicate; stop at a bound. */
    public boolean rk_next_3(Term s, Term action, Term result) {
        int from = handle(s);
        if (stop != Stop.NONE) return unify(result, STOP);
        store.read(from, current);
        index.apply(current, handle(action), next);
        if (store.find(next) >= 0) return false;
        if (store.size() >= maxStates) {
            stop = Stop.STATES;
            return unify(result, STOP);
        }
        return unify(result, new Int(store.add(next, from, handle(action))));
    }

    public boolean rk_take_layer_2(Term from, Term to) {
        int start = layerStart;
        layerStart = store.size();
        return unify(from, new Int(start)) && unify(to, new Int(layerStart));
    }

    // ---- A* ----

    /** The next state to expand: its handle, or {@code exhausted} / {@code length_limit} when none is left. */
    public boolean rk_pop_1(Term result) {
        int s = popBest();
        return unify(result, s >= 0 ? new Int(s) : new Struct(cutByLength ? "length_limit" : "exhausted"));
    }

    /**
     * A* steps in Java (no derived preconditions). When the goal is ground fluents, pops, tests and expands up
     * to 64 states; result {@code found(S)}, {@code open} (more to do), {@code exhausted}, {@code length_limit}
     * or {@code stop}. Otherwise pops one state and answers {@code test(S)}: the theory tests the goal and
     * expands it with rk_expand_astar/2.
     */
    public boolean rk_astar_steps_1(Term result) {
        for (int steps = 0; steps < (fluentGoal == null ? 1 : 64); steps++) {
            int s = popBest();
            if (s < 0) return unify(result, new Struct(cutByLength ? "length_limit" : "exhausted"));
            if (fluentGoal == null) return unify(result, new Struct("test", new Int(s)));
            store.read(s, current);
            if (isGoal(current)) return unify(result, new Struct("found", new Int(s)));
            if (!expandAstar(s)) return unify(result, STOP);
        }
        return unify(result, OPEN);
    }

    private int popBest() {
        while (!open.isEmpty()) {
            int g = open.peekG();
            int s = open.pop();
            if (g == bestG[s]) return s;
        }
        return -1;
    }

    /** Pushes the successors of {@code from}, whose bits are in {@link #current}; false at a bound. */
    private boolean expandAstar(int from) {
        int n = index.applicable(current, buffer);
        for (int k = 0; k < n; k++) {
            if (!push(from, buffer[k])) return false;
        }
        return true;
    }

    /** A*: pushes every successor of S (fluent preconditions only). Result: open, or stop at a bound. */
    public boolean rk_expand_astar_2(Term s, Term result) {
        int from = handle(s);
        store.read(from, current);
        return unify(result, expandAstar(from) ? OPEN : STOP);
    }

    /** A*: pushes the successor of S by action I (its derived precondition already judged). open or stop. */
    public boolean rk_push_3(Term s, Term action, Term result) {
        int from = handle(s);
        store.read(from, current);
        return unify(result, push(from, handle(action)) ? OPEN : STOP);
    }

    /** False when a bound stops the search. {@link #current} holds state {@code from}. */
    private boolean push(int from, int action) {
        if (stop != Stop.NONE) return false;
        index.apply(current, action, next);
        int g = bestG[from] + 1;
        int old = store.find(next);
        if (old >= 0) {
            if (bestG[old] <= g) return true;
            store.reparent(old, from, action);
            record(old, g, h[old]);
            return true;
        }
        if (store.size() >= maxStates) {
            stop = Stop.STATES;
            return false;
        }
        int added = store.add(next, from, action);
        record(added, g, hmax.estimate(next));
        return true;
    }

    private void record(int s, int g, int estimate) {
        if (s >= bestG.length) {
            bestG = Arrays.copyOf(bestG, Math.max(s + 1, bestG.length * 2));
            h = Arrays.copyOf(h, bestG.length);
        }
        bestG[s] = g;
        h[s] = estimate;
        if (estimate == HMax.UNREACHABLE) return; // a dead end, even relaxed
        if ((long) g + estimate > maxLength) {
            cutByLength = true;
            return;
        }
        open.push(s, g, estimate);
    }

    // ---- goal and rule support ----

    /** The goal test when the goal is ground fluent literals only (the theory's goal/1 then calls this). */
    public boolean rk_goal_1(Term s) {
        store.read(handle(s), current);
        return isGoal(current);
    }

    public boolean rk_holds_2(Term s, Term atom) {
        String key = PrologTerms.key(atom);
        if (key == null) return false;
        int id = task.id(key);
        return id >= 0 && store.get(handle(s), id);
    }

    public boolean rk_atoms_3(Term s, Term template, Term list) {
        Term t = template.getTerm();
        if (!(t instanceof Struct pattern)) return false;
        int state = handle(s);
        List<Term> out = new ArrayList<>();
        for (int id : task.idsOf(PrologTerms.indicator(pattern))) {
            if (store.get(state, id)) out.add(atomTerm(id));
        }
        return unify(list, PrologTerms.list(out));
    }

    private Struct atomTerm(int id) {
        Struct term = atomTerms[id];
        if (term == null) {
            term = PrologTerms.atom(task.atom(id));
            atomTerms[id] = term;
        }
        return term;
    }
}
