package org.reknit.model;

import java.util.List;

/**
 * A {@code <subtasks>} decomposition of {@code goal}. {@code applicable} may be null.
 */
public record Recipe(String id, TaskRef goal, boolean ordered, List<Step> steps, Condition applicable,
                     List<Binding> bindings, SourceLocation location) {
    public Recipe {
        steps = List.copyOf(steps);
        bindings = List.copyOf(bindings);
    }

    public Step step(String name) {
        for (Step s : steps) {
            if (s.name().equals(name)) return s;
        }
        return null;
    }
}
