package org.reknit.engine;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

import org.reknit.model.ModelSet;
import org.reknit.model.Script;
import org.reknit.model.TaskClass;
import org.reknit.model.TaskModel;

/**
 * Chooses a primitive's grounding script as CETask's {@code Task.getScript} does: the task's own scripts
 * whose platform and device type are unspecified or equal the engine's; if none, the top-level scripts
 * naming the task or its model; if none, the top-level script naming neither (the last one; top-level
 * scripts are not filtered by platform). The first candidate is the script; the caller runs it unless its
 * {@code applicable} is false, in which case the task occurs without a script.
 */
final class GroundingScripts {
    private final ModelSet models;
    private final EngineOptions options;

    GroundingScripts(ModelSet models, EngineOptions options) {
        this.models = models;
        this.options = options;
    }

    /** Candidate scripts in the order CETask lists them; only the first is used. */
    List<Script> candidates(TaskClass task) {
        List<Script> out = new ArrayList<>();
        for (Script s : task.scripts()) if (matches(s)) out.add(s);
        if (!out.isEmpty()) return out;
        Script global = null;
        for (TaskModel m : models.models()) {
            for (Script s : m.scripts()) {
                if (s.tasks().contains(task.ref()) || s.models().contains(task.ref().modelUri())) out.add(s);
                else if (s.tasks().isEmpty() && s.models().isEmpty()) global = s;
            }
        }
        if (out.isEmpty() && global != null) out.add(global);
        return out;
    }

    private boolean matches(Script s) {
        return (s.platform() == null || Objects.equals(s.platform(), options.platform()))
                && (s.deviceType() == null || Objects.equals(s.deviceType(), options.deviceType()));
    }
}
