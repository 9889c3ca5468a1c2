package org.reknit.model;

/**
 * An argument of a symbolic atom: a constant (Prolog atom or number), a {@code ?slot} reference, or a
 * variable (upper-case start; {@code type} is set in {@code <s:world>} fluent patterns such as
 * {@code D:Door}, null elsewhere).
 */
public sealed interface Term {
    record Constant(String name) implements Term {
        @Override public String toString() { return name; }
    }

    record SlotRef(String slot) implements Term {
        @Override public String toString() { return "?" + slot; }
    }

    record Variable(String name, String type) implements Term {
        @Override public String toString() { return type == null ? name : name + ":" + type; }
    }
}
