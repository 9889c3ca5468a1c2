package org.reknit.assist;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.reknit.model.Atom;
import org.reknit.model.Literal;
import org.reknit.model.Term;
import org.reknit.model.World;
import org.reknit.script.Truth;
import org.reknit.symbolic.GroundAtom;
import org.reknit.symbolic.PlanResult;
import org.reknit.symbolic.Planner;
import org.reknit.symbolic.PlannerBounds;
import org.reknit.symbolic.PlanningProblem;
import org.reknit.world.WorldSnapshot;

/**
 * The value of a twin in a symbolic state, as the planner reads a goal: {@code ?slot} is the slot's symbol,
 * or existential while the slot has none; variables are existential; {@code not} is negation as failure.
 * Twins over fluents only are decided here; a twin that uses a derived predicate is put to the planner as a
 * goal with no operators (it holds when the empty plan reaches it), so the rules mean what they mean there.
 */
final class TwinEvaluator {
    private static final PlannerBounds ONLY_NOW = new PlannerBounds(0, 10, 2_000);

    private final World world;
    private final Planner planner;

    TwinEvaluator(World world, Planner planner) {
        this.world = world;
        this.planner = planner;
    }

    /** The twin's literals with each {@code ?slot} replaced by its symbol (null: no symbol, existential). */
    static List<Literal> ground(List<Literal> twin, Map<String, String> slotSymbols) {
        List<Literal> out = new ArrayList<>();
        for (Literal l : twin) {
            List<Term> args = new ArrayList<>();
            for (Term t : l.atom().args()) {
                if (t instanceof Term.TaskSlot r) {
                    String symbol = slotSymbols.get(r.slot());
                    args.add(symbol == null ? new Term.Variable("S_" + r.slot(), null) : new Term.Constant(symbol));
                } else {
                    args.add(t);
                }
            }
            out.add(new Literal(l.positive(), new Atom(l.atom().predicate(), args)));
        }
        return out;
    }

    Truth holds(List<Literal> grounded, WorldSnapshot snapshot) {
        if (usesDerived(grounded)) return viaPlanner(grounded, snapshot);
        List<Literal> ordered = new ArrayList<>();
        for (Literal l : grounded) if (l.positive()) ordered.add(l);
        for (Literal l : grounded) if (!l.positive()) ordered.add(l);
        return Truth.of(satisfy(ordered, 0, new HashMap<>(), snapshot));
    }

    private boolean usesDerived(List<Literal> literals) {
        if (world == null) return false;
        for (Literal l : literals) if (world.derived().contains(l.atom().indicator())) return true;
        return false;
    }

    private Truth viaPlanner(List<Literal> goal, WorldSnapshot snapshot) {
        Set<String> fluents = new LinkedHashSet<>();
        for (World.Fluent f : world.fluents()) fluents.add(f.pattern().indicator());
        PlanningProblem p = new PlanningProblem(snapshot.objectsByType(), List.of(), snapshot.state(), goal,
                world.rules(), Set.copyOf(world.derived()), fluents);
        PlanResult r = planner.plan(p, ONLY_NOW);
        if (r.status() == PlanResult.Status.FOUND) return Truth.TRUE;
        if (r.status() == PlanResult.Status.NO_PLAN || r.status() == PlanResult.Status.LIMIT_LENGTH) return Truth.FALSE;
        return Truth.UNKNOWN;
    }

    private static boolean satisfy(List<Literal> literals, int i, Map<String, String> vars, WorldSnapshot snapshot) {
        if (i == literals.size()) return true;
        Literal l = literals.get(i);
        boolean found = false;
        for (GroundAtom a : snapshot.state()) {
            if (!a.predicate().equals(l.atom().predicate()) || a.args().size() != l.atom().arity()) continue;
            Map<String, String> next = unify(l.atom(), a, vars);
            if (next == null) continue;
            if (!l.positive()) return false;
            found = true;
            if (satisfy(literals, i + 1, next, snapshot)) return true;
        }
        return !l.positive() && !found && satisfy(literals, i + 1, vars, snapshot);
    }

    private static Map<String, String> unify(Atom pattern, GroundAtom a, Map<String, String> vars) {
        Map<String, String> next = null;
        for (int k = 0; k < pattern.arity(); k++) {
            Term t = pattern.args().get(k);
            String actual = a.args().get(k);
            if (t instanceof Term.Constant c) {
                if (!c.name().equals(actual)) return null;
            } else if (t instanceof Term.Variable v) {
                String bound = next != null ? next.get(v.name()) : vars.get(v.name());
                if (bound == null) {
                    if (next == null) next = new HashMap<>(vars);
                    next.put(v.name(), actual);
                } else if (!bound.equals(actual)) {
                    return null;
                }
            }
        }
        return next == null ? vars : next;
    }
}
