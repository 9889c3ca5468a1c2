package org.reknit.model;

/**
 * An argument of a symbolic atom: a constant (Prolog atom or number), a {@code ?slot} (the value of a slot
 * of the task, an operator's parameter), or a variable (upper-case start; {@code type} is set in
 * {@code <s:world>} fluent patterns such as {@code D:Door}, null elsewhere). Not {@link SlotRef}, which is
 * a {@code $step.slot} in a binding or a condition.
 */
public sealed interface Term {
    record Constant(String name) implements Term {
        @Override public String toString() { return name; }
    }

    record TaskSlot(String slot) implements Term {
        @Override public String toString() { return "?" + slot; }
    }

    record Variable(String name, String type) implements Term {
        @Override public String toString() { return type == null ? name : name + ":" + type; }
    }
}
