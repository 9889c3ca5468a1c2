package org.reknit.model;

import java.util.List;
import java.util.stream.Collectors;

/** A predicate applied to terms; {@code raining} has no arguments. */
public record Atom(String predicate, List<Term> args) {
    public Atom {
        args = List.copyOf(args);
    }

    public int arity() {
        return args.size();
    }

    /** The predicate indicator, e.g. {@code at/2}. */
    public String indicator() {
        return Indicators.of(predicate, args.size());
    }

    @Override
    public String toString() {
        if (args.isEmpty()) return predicate;
        return predicate + args.stream().map(Object::toString).collect(Collectors.joining(", ", "(", ")"));
    }
}
