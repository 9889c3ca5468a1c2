package org.reknit.symbolic;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Objects;

import org.reknit.model.Atom;
import org.reknit.model.Term;

/** A ground fluent such as {@code at(robot,room2)} or {@code raining}. Arguments are objects or numbers. */
public record GroundAtom(String predicate, List<String> args) implements Comparable<GroundAtom> {
    public GroundAtom {
        Objects.requireNonNull(predicate, "predicate");
        args = List.copyOf(args);
    }

    public static GroundAtom of(String predicate, String... args) {
        return new GroundAtom(predicate, List.of(args));
    }

    public String indicator() {
        return org.reknit.model.Indicators.of(predicate, args.size());
    }

    @Override
    public int compareTo(GroundAtom o) {
        int c = predicate.compareTo(o.predicate);
        if (c != 0) return c;
        c = Integer.compare(args.size(), o.args.size());
        if (c != 0) return c;
        for (int i = 0; i < args.size(); i++) {
            c = args.get(i).compareTo(o.args.get(i));
            if (c != 0) return c;
        }
        return 0;
    }

    @Override
    public String toString() {
        return args.isEmpty() ? predicate : predicate + "(" + String.join(",", args) + ")";
    }

    /** The atom of an operator with its parameters ({@code ?slot}) replaced by their values in {@code binding}. */
    static GroundAtom substitute(Atom atom, Map<String, String> binding) {
        return substitute(atom, binding, Map.of());
    }

    /** {@code binding} gives the parameters (?slot), {@code vars} the precondition's variables. */
    static GroundAtom substitute(Atom atom, Map<String, String> binding, Map<String, String> vars) {
        List<String> args = new ArrayList<>(atom.arity());
        for (Term t : atom.args()) {
            if (t instanceof Term.Constant c) args.add(c.name());
            else if (t instanceof Term.TaskSlot r) args.add(binding.get(r.slot()));
            else if (t instanceof Term.Variable v && vars.containsKey(v.name())) args.add(vars.get(v.name()));
            else throw new IllegalArgumentException("not ground: " + atom);
        }
        return new GroundAtom(atom.predicate(), args);
    }
}
