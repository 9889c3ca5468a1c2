package org.reknit.model;

import java.util.List;

/**
 * A step of a recipe. {@code task} may be null in the extension namespace (matches any task).
 * {@code maxOccurs} is {@link #UNBOUNDED} for "unbounded".
 */
public record Step(String name, TaskRef task, int minOccurs, int maxOccurs, List<String> requires,
                   SourceLocation location) {
    public static final int UNBOUNDED = -1;

    public Step {
        requires = List.copyOf(requires);
    }
}
