package org.reknit.engine;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

import org.reknit.model.ModelSet;
import org.reknit.model.Script;
import org.reknit.model.TaskClass;
import org.reknit.model.TaskModel;

/**
 * Chooses a primitive's grounding script as CETask does: the task's own scripts matching the engine's
 * platform and device type, else a top-level script naming the task (or its model), else a top-level
 * script that names only a platform. Scripts whose {@code applicable} is false are passed over by the caller.
 */
final class GroundingScripts {
    private final ModelSet models;
    private final EngineOptions options;

    GroundingScripts(ModelSet models, EngineOptions options) {
        this.models = models;
        this.options = options;
    }

    /** Candidate scripts in the order CETask would try them. */
    List<Script> candidates(TaskClass task) {
        List<Script> out = new ArrayList<>();
        for (Script s : task.scripts()) if (matches(s)) out.add(s);
        if (!out.isEmpty()) return out;
        for (TaskModel m : models.models()) {
            for (Script s : m.scripts()) {
                if (s.tasks().contains(task.ref()) || s.models().contains(task.ref().modelUri())) out.add(s);
            }
        }
        if (!out.isEmpty()) return out;
        for (TaskModel m : models.models()) {
            for (Script s : m.scripts()) {
                if (s.tasks().isEmpty() && s.models().isEmpty() && s.platform() != null
                        && Objects.equals(s.platform(), options.platform())) out.add(s);
            }
        }
        return out;
    }

    private boolean matches(Script s) {
        return Objects.equals(s.platform(), options.platform()) && Objects.equals(s.deviceType(), options.deviceType())
                || s.platform() == null && s.deviceType() == null && options.platform() == null;
    }
}
