package org.reknit.engine;

import java.util.HashMap;
import java.util.HashSet;
import java.util.IdentityHashMap;
import java.util.LinkedHashSet;
import java.util.Map;
import java.util.Set;

import org.reknit.model.ModelSet;
import org.reknit.model.Recipe;
import org.reknit.model.Slot;
import org.reknit.model.TaskClass;
import org.reknit.model.TaskModel;

/**
 * The companion {@code .properties} entries that change how CETask/Disco executes a model
 * ({@code @authorized}, {@code @strict}, {@code @primitive}, {@code @decomposition}, {@code .slot@optional},
 * {@code @retry}),
 * resolved once per task and per recipe. A later model's entry wins, as Disco reads them in load order and
 * later puts overwrite earlier ones.
 */
public final class ModelProperties {
    /**
     * What the properties say about one task: {@code authorized} is null when unset; {@code strict} is false
     * only for {@code @strict=false}; {@code notPrimitive} for {@code @primitive=false}; {@code decomposition}
     * the {@code @decomposition} script's name or null; {@code optionalSlots} the inputs with {@code @optional=true};
     * {@code retry} the {@code @retry} flag or null.
     */
    record TaskProperties(Boolean authorized, boolean strict, boolean notPrimitive, String decomposition,
                          Set<String> optionalSlots, Boolean retry) { }

    private final Map<String, String> merged = new HashMap<>();
    // Identity maps: the model's records are compared by value, which would hash whole tasks per lookup.
    private final Map<TaskClass, TaskProperties> byTask = new IdentityHashMap<>();
    private final Map<Recipe, Boolean> recipeAuthorized = new IdentityHashMap<>();

    /** What a task no key mentions has: every lookup of {@link #of} would find nothing. */
    private static final TaskProperties NONE = new TaskProperties(null, true, false, null, Set.of(), null);
    /** Every prefix of a key that ends before a '.' or '@': the task ids the keys may be about. */
    private final Set<String> mentioned = new HashSet<>();

    public ModelProperties(ModelSet models) {
        for (TaskModel m : models.models()) {
            for (Map.Entry<String, String> e : m.properties().entrySet()) merged.put(e.getKey(), e.getValue().strip());
        }
        for (String key : merged.keySet()) {
            for (int i = 0; i < key.length(); i++) if (key.charAt(i) == '.' || key.charAt(i) == '@') mentioned.add(key.substring(0, i));
        }
    }

    TaskProperties of(TaskClass task) {
        // Most tasks have no properties: answer them without building the keys (a step visits each new task).
        if (!mentioned.contains(task.id())) return NONE;
        TaskProperties p = byTask.get(task);
        if (p == null) {
            String id = task.id();
            Set<String> optional = new LinkedHashSet<>();
            for (Slot s : task.inputs()) {
                if (Boolean.TRUE.equals(flag(id + "." + s.name() + "@optional"))) optional.add(s.name());
            }
            p = new TaskProperties(flag(id + "@authorized"), !Boolean.FALSE.equals(flag(id + "@strict")),
                    Boolean.FALSE.equals(flag(id + "@primitive")), merged.get(id + "@decomposition"), Set.copyOf(optional),
                    flag(id + "@retry"));
            byTask.put(task, p);
        }
        return p;
    }

    /** A recipe's {@code @authorized}, or null when unset (or the recipe has no id). */
    Boolean authorized(Recipe recipe) {
        if (recipe.id() == null) return null;
        return recipeAuthorized.computeIfAbsent(recipe, r -> flag(r.id() + "@authorized"));
    }

    /** The value of any key (a dialogue's {@code @format}, {@code .slot@definite}, ...), stripped, or null. */
    public String get(String key) {
        return merged.get(key);
    }

    /** {@code Boolean.TRUE}/{@code FALSE} when the key is set to true/false, else null. */
    public Boolean flag(String key) {
        String v = merged.get(key);
        if (v == null) return null;
        if (v.equalsIgnoreCase("true")) return Boolean.TRUE;
        if (v.equalsIgnoreCase("false")) return Boolean.FALSE;
        return null;
    }
}
