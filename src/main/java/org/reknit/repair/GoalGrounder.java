package org.reknit.repair;

import java.util.ArrayList;
import java.util.List;

import org.reknit.engine.Node;
import org.reknit.model.Atom;
import org.reknit.model.Literal;
import org.reknit.model.SymbolicCondition;
import org.reknit.model.Term;
import org.reknit.script.ScriptRuntime;
import org.reknit.symbolic.WorldSnapshot;

/**
 * Turns a candidate's symbolic condition into a planner goal: {@code ?slot} becomes the symbol of the slot's
 * current value, or an existential variable while the slot is undefined (the contract, section 2).
 */
final class GoalGrounder {
    private final ScriptRuntime runtime;

    GoalGrounder(ScriptRuntime runtime) {
        this.runtime = runtime;
    }

    /** Thrown when a slot holds a value that names no object: the goal cannot be said symbolically. */
    static final class Unsayable extends Exception {
        Unsayable(String message) {
            super(message);
        }
    }

    List<Literal> ground(SymbolicCondition condition, Node owner, WorldSnapshot world) throws Unsayable {
        List<Literal> out = new ArrayList<>();
        for (Literal l : condition.literals()) {
            List<Term> args = new ArrayList<>();
            for (Term t : l.atom().args()) args.add(ground(t, owner, world));
            out.add(new Literal(l.positive(), new Atom(l.atom().predicate(), args)));
        }
        return out;
    }

    private Term ground(Term t, Node owner, WorldSnapshot world) throws Unsayable {
        if (!(t instanceof Term.SlotRef ref)) return t;
        if (owner == null) return new Term.Variable("S_" + ref.slot(), null);
        Object value = runtime.get(owner.self(), ref.slot());
        if (runtime.isUndefined(value) || runtime.isNull(value)) return new Term.Variable("S_" + ref.slot(), null);
        String symbol = world.symbolOf(value);
        if (symbol == null) {
            throw new Unsayable("slot " + ref.slot() + " of " + owner.taskId() + " holds " + runtime.display(value)
                    + ", which is no object of the world");
        }
        return new Term.Constant(symbol);
    }

    static String show(List<Literal> goal) {
        StringBuilder s = new StringBuilder();
        for (Literal l : goal) {
            if (s.length() > 0) s.append(", ");
            s.append(l);
        }
        return s.toString();
    }
}
