package org.reknit.symbolic;

import java.util.List;
import java.util.Objects;
import org.reknit.model.Atom;
import org.reknit.model.Literal;

/**
 * A lifted STRIPS operator. Parameters appear in the literals as {@code Term.TaskSlot}; a parameter
 * may occur only in the precondition (the planner then chooses it among the objects of its type).
 * An empty precondition means always applicable.
 */
public record OperatorSchema(String name, List<Parameter> parameters, List<Literal> precondition,
                             List<Atom> addEffects, List<Atom> deleteEffects) {
    public OperatorSchema {
        Objects.requireNonNull(name, "operator name");
        parameters = List.copyOf(parameters);
        precondition = List.copyOf(precondition);
        addEffects = List.copyOf(addEffects);
        deleteEffects = List.copyOf(deleteEffects);
    }

    /** The parameter called {@code name}, or null. */
    public Parameter parameter(String name) {
        for (Parameter p : parameters) {
            if (p.name().equals(name)) return p;
        }
        return null;
    }

    @Override
    public String toString() {
        return name + parameters + " pre " + precondition + " add " + addEffects + " del " + deleteEffects;
    }
}
