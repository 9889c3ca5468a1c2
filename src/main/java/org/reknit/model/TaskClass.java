package org.reknit.model;

import java.util.List;
import java.util.Map;

/**
 * A task class. {@code precondition}/{@code postcondition} may be null. {@code scripts} are the grounding
 * scripts nested in the task; {@code bindings} the task-level bindings of the extension namespace.
 * {@code metadata} holds Dublin Core elements (local name to text).
 */
public record TaskClass(TaskRef ref, List<Slot> inputs, List<Slot> outputs, Condition precondition,
                        Condition postcondition, List<Recipe> nestedRecipes, List<Script> scripts,
                        List<Binding> bindings, Map<String, String> metadata, SourceLocation location) {
    public TaskClass {
        inputs = List.copyOf(inputs);
        outputs = List.copyOf(outputs);
        nestedRecipes = List.copyOf(nestedRecipes);
        scripts = List.copyOf(scripts);
        bindings = List.copyOf(bindings);
        metadata = Map.copyOf(metadata);
    }

    public String id() {
        return ref.id();
    }

    public Slot slot(String name) {
        for (Slot s : inputs) if (s.name().equals(name)) return s;
        for (Slot s : outputs) if (s.name().equals(name)) return s;
        return null;
    }
}
