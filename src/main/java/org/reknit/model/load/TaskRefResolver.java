package org.reknit.model.load;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.reknit.model.Recipe;
import org.reknit.model.Script;
import org.reknit.model.Step;
import org.reknit.model.TaskClass;
import org.reknit.model.TaskModel;
import org.reknit.model.TaskRef;

/**
 * Turns Disco's abbreviated task references into the ids they stand for: {@code disco:Say.Agent} and
 * {@code disco:Say$Agent} name {@code edu.wpi.disco.lang.Say$Agent}. A reference that is already exact,
 * or matches nothing or several tasks, is left as written (the meaning check reports what is unknown).
 */
final class TaskRefResolver {
    private final Map<String, TaskModel> byUri = new HashMap<>();

    private TaskRefResolver(List<TaskModel> models) {
        for (TaskModel m : models) byUri.putIfAbsent(m.about(), m);
    }

    static List<TaskModel> resolve(List<TaskModel> models, Diagnostics diagnostics) {
        TaskRefResolver r = new TaskRefResolver(models);
        List<TaskModel> out = new ArrayList<>();
        for (TaskModel m : models) out.add(r.model(m));
        return out;
    }

    /** The canonical reference, or the reference itself. */
    TaskRef canonical(TaskRef ref) {
        if (ref == null) return null;
        TaskModel target = byUri.get(ref.modelUri());
        if (target == null || target.task(ref.id()) != null) return ref;
        String dollar = ref.id().replace('.', '$');
        TaskRef found = null;
        for (TaskClass t : target.tasks()) {
            String id = t.id();
            if (id.equals(dollar) || id.endsWith("." + dollar)) {
                if (found != null) return ref;
                found = t.ref();
            }
        }
        return found == null ? ref : found;
    }

    private TaskModel model(TaskModel m) {
        List<TaskClass> tasks = m.tasks().stream().map(this::task).toList();
        List<Recipe> recipes = m.recipes().stream().map(this::recipe).toList();
        return new TaskModel(m.about(), m.file(), tasks, recipes, m.scripts().stream().map(this::script).toList(),
                m.initScripts(), m.world(), m.metadata(), m.properties());
    }

    private TaskClass task(TaskClass t) {
        return new TaskClass(t.ref(), t.inputs(), t.outputs(), t.precondition(), t.postcondition(),
                t.nestedRecipes().stream().map(this::recipe).toList(), t.scripts(), t.bindings(), t.metadata(),
                t.location());
    }

    private Recipe recipe(Recipe r) {
        List<Step> steps = r.steps().stream()
                .map(s -> new Step(s.name(), canonical(s.task()), s.minOccurs(), s.maxOccurs(), s.requires(), s.location()))
                .toList();
        return new Recipe(r.id(), canonical(r.goal()), r.ordered(), steps, r.applicable(), r.bindings(), r.location());
    }

    private Script script(Script s) {
        return new Script(s.text(), s.init(), s.tasks().stream().map(this::canonical).toList(), s.models(),
                s.platform(), s.deviceType(), s.applicable(), s.location());
    }
}
