package org.reknit.symbolic;

import java.util.Objects;

/** A typed operator parameter; in the operator's literals it appears as {@code Term.TaskSlot(name)}. */
public record Parameter(String name, String type) {
    public Parameter {
        Objects.requireNonNull(name, "parameter name");
        Objects.requireNonNull(type, "parameter type");
    }

    @Override
    public String toString() {
        return "?" + name + " - " + type;
    }
}
