package org.reknit.model;

import java.util.List;
import java.util.Map;

/**
 * One loaded model file, immutable. {@code tasks} in document order; {@code recipes} are the top-level
 * {@code <subtasks goal=...>}; {@code scripts} the top-level non-init scripts; {@code world} may be null.
 * {@code properties} are the entries of the companion {@code .properties} file, if any.
 */
public record TaskModel(String about, String file, List<TaskClass> tasks, List<Recipe> recipes,
                        List<Script> scripts, List<Script> initScripts, World world,
                        Map<String, String> metadata, Map<String, String> properties) {
    public TaskModel {
        tasks = List.copyOf(tasks);
        recipes = List.copyOf(recipes);
        scripts = List.copyOf(scripts);
        initScripts = List.copyOf(initScripts);
        metadata = Map.copyOf(metadata);
        properties = Map.copyOf(properties);
    }

    public TaskClass task(String id) {
        for (TaskClass t : tasks) if (t.id().equals(id)) return t;
        return null;
    }
}
