package org.reknit.model;

import java.util.List;
import java.util.stream.Collectors;

/** The {@code s:strips} twin of a condition: a conjunction of literals, with the text as written. */
public record SymbolicCondition(List<Literal> literals, String source, SourceLocation location) {
    public SymbolicCondition {
        literals = List.copyOf(literals);
    }

    @Override
    public String toString() {
        return literals.stream().map(Object::toString).collect(Collectors.joining(", "));
    }
}
