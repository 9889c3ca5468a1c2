package org.reknit.api;

import java.util.ArrayList;
import java.util.List;

import org.reknit.engine.EngineHooks;
import org.reknit.engine.Node;
import org.reknit.script.ScriptFailure;
import org.reknit.script.ScriptRuntime;
import org.reknit.trace.EventStream;
import org.reknit.scenario.Scenario;
import org.reknit.scenario.ScenarioEvent;

/** Fires a scenario's events at the engine's hooks, each at most {@code times} times. */
final class ScenarioHooks implements EngineHooks {
    private final ScriptRuntime runtime;
    private final EventStream events;
    private final List<ScenarioEvent> scenarioEvents;
    private final int[] remaining;

    ScenarioHooks(Scenario scenario, ScriptRuntime runtime, EventStream events) {
        this.runtime = runtime;
        this.events = events;
        this.scenarioEvents = new ArrayList<>(scenario.events());
        this.remaining = scenarioEvents.stream().mapToInt(ScenarioEvent::times).toArray();
    }

    /** How often each event may still fire, in the scenario's order (for a snapshot). */
    List<Integer> remaining() {
        return java.util.Arrays.stream(remaining).boxed().toList();
    }

    /** Goes on from a snapshot: each event may fire as often as it still could then. */
    void resumeFrom(List<Integer> left) {
        if (left.size() != remaining.length) {
            throw new IllegalArgumentException("the snapshot counts " + left.size() + " scenario events; the scenario has "
                    + remaining.length);
        }
        for (int i = 0; i < remaining.length; i++) remaining[i] = left.get(i);
    }

    @Override
    public boolean before(Node node) {
        return fire(ScenarioEvent.Trigger.BEFORE, node, 0);
    }

    @Override
    public boolean after(Node node) {
        return fire(ScenarioEvent.Trigger.AFTER, node, 0);
    }

    @Override
    public boolean beforePrimitive(int step, Node node) {
        return fire(ScenarioEvent.Trigger.AT_STEP, node, step);
    }

    private boolean fire(ScenarioEvent.Trigger trigger, Node node, int step) {
        boolean any = false;
        for (int i = 0; i < scenarioEvents.size(); i++) {
            ScenarioEvent e = scenarioEvents.get(i);
            if (remaining[i] == 0 || e.trigger() != trigger) continue;
            boolean matches = trigger == ScenarioEvent.Trigger.AT_STEP ? e.atStep() == step
                    : e.taskId().equals(node.taskId()) || e.taskId().equals(node.task().ref().qualified());
            if (!matches) continue;
            remaining[i]--;
            String error = null;
            try {
                runtime.runGlobal(e.script(), e.scriptLocation() + ": event \"" + e.label() + "\"");
            } catch (ScriptFailure f) {
                error = f.getMessage();
            }
            events.emit(new WorldEventFired(e.label(), trigger, node.ref(), error));
            any = true;
        }
        return any;
    }
}
