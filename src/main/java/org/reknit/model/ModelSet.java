package org.reknit.model;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Models loaded together, in load order. Task references resolve across them; the recipes of a task are
 * the ones nested in it followed by top-level {@code <subtasks goal>} of every model, in load order.
 */
public final class ModelSet {
    private final List<TaskModel> models;
    private final Map<TaskRef, TaskClass> tasks = new LinkedHashMap<>();
    private final Map<TaskRef, List<Recipe>> recipes = new LinkedHashMap<>();

    public ModelSet(List<TaskModel> models) {
        this.models = List.copyOf(models);
        for (TaskModel m : this.models) {
            for (TaskClass t : m.tasks()) {
                tasks.put(t.ref(), t);
                recipes.computeIfAbsent(t.ref(), k -> new ArrayList<>()).addAll(t.nestedRecipes());
            }
        }
        for (TaskModel m : this.models) {
            for (Recipe r : m.recipes()) {
                recipes.computeIfAbsent(r.goal(), k -> new ArrayList<>()).add(r);
            }
        }
        recipes.replaceAll((k, v) -> List.copyOf(v));
    }

    public List<TaskModel> models() {
        return models;
    }

    public TaskClass task(TaskRef ref) {
        return tasks.get(ref);
    }

    public Iterable<TaskClass> tasks() {
        return Collections.unmodifiableCollection(tasks.values());
    }

    public List<Recipe> recipesFor(TaskRef ref) {
        return recipes.getOrDefault(ref, List.of());
    }

    /**
     * The task a scenario or command line names: its qualified name ({@code about#id}) or its local id
     * (as {@link #findById}); null if none.
     */
    public TaskClass findByName(String name) {
        for (TaskClass t : tasks.values()) {
            if (t.ref().qualified().equals(name)) return t;
        }
        return findById(name);
    }

    /** The first task with this local id, searching the last-loaded model first (the user's model). */
    public TaskClass findById(String id) {
        for (int i = models.size() - 1; i >= 0; i--) {
            TaskClass t = models.get(i).task(id);
            if (t != null) return t;
        }
        return null;
    }
}
