package org.reknit.engine;

import java.util.Map;

import org.reknit.model.TaskClass;

/**
 * A step to splice into the tree: the task, the JS values of its input slots, and how reports name it
 * (the ground operator, e.g. {@code unlock(door1)}).
 */
public record PlannedStep(TaskClass task, Map<String, Object> inputs, String label) {
    public PlannedStep {
        inputs = Map.copyOf(inputs);
    }
}
