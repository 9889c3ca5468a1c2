package org.reknit.model;

import java.util.List;

/**
 * A script: a grounding script nested in a task ({@code tasks} empty), a top-level script for the tasks
 * it names, or an init script. {@code platform}, {@code deviceType} and {@code applicable} may be null.
 */
public record Script(String text, boolean init, List<TaskRef> tasks, List<String> models, String platform,
                     String deviceType, String applicable, SourceLocation location) {
    public Script {
        tasks = List.copyOf(tasks);
        models = List.copyOf(models);
    }
}
