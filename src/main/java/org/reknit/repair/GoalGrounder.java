package org.reknit.repair;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

import org.reknit.engine.Node;
import org.reknit.model.Atom;
import org.reknit.model.Binding;
import org.reknit.model.Literal;
import org.reknit.model.SymbolicCondition;
import org.reknit.model.Term;
import org.reknit.script.ScriptRuntime;
import org.reknit.world.WorldSnapshot;

/**
 * Turns a candidate's symbolic condition into a planner goal: {@code ?slot} becomes the symbol of the slot's
 * current value, or an existential variable while the slot is undefined (the contract, section 2). A step
 * inside a task not yet expanded has no slots yet; it gets the values that identity bindings
 * ({@code $step.x = $this.y}) of the recipes on the way would give it, and variables for the rest.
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

    List<Literal> ground(Candidate c, WorldSnapshot world) throws Unsayable {
        Map<String, Object> slots = c.isVirtual() ? virtualSlots(c) : null;
        Node owner = c.node();
        List<Literal> out = new ArrayList<>();
        for (Literal l : c.condition().literals()) {
            List<Term> args = new ArrayList<>();
            for (Term t : l.atom().args()) {
                if (!(t instanceof Term.TaskSlot ref)) {
                    args.add(t);
                    continue;
                }
                Object value = slots != null ? slots.get(ref.slot()) : runtime.get(owner.self(), ref.slot());
                args.add(term(ref.slot(), value, c, world));
            }
            out.add(new Literal(l.positive(), new Atom(l.atom().predicate(), args)));
        }
        return out;
    }

    private Term term(String slot, Object value, Candidate c, WorldSnapshot world) throws Unsayable {
        if (value == null || runtime.isUndefined(value) || runtime.isNull(value)) return new Term.Variable("S_" + slot, null);
        String symbol = world.symbolOf(value);
        if (symbol == null) {
            throw new Unsayable("slot " + slot + " of " + c.where() + " holds " + runtime.display(value)
                    + ", which is no object of the world");
        }
        return new Term.Constant(symbol);
    }

    /** The slot values the steps on the candidate's path would receive from {@code $this.x} identity bindings. */
    private Map<String, Object> virtualSlots(Candidate c) {
        Map<String, Object> current = null;
        for (Candidate.Hop hop : c.inside()) {
            Map<String, Object> next = new HashMap<>();
            for (Binding b : hop.recipe().bindings()) {
                if (!b.target().equals(hop.step().name())) continue;
                if (b.identity() == null || !b.identity().isThis()) continue;
                String from = b.identity().slot();
                Object v = current == null ? runtime.get(c.node().self(), from) : current.get(from);
                if (v != null && !runtime.isUndefined(v)) next.put(b.targetSlot(), v);
            }
            current = next;
        }
        return current == null ? Map.of() : current;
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
