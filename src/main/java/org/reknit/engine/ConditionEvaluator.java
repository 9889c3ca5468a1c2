package org.reknit.engine;

import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;

import org.reknit.model.Condition;
import org.reknit.model.Recipe;
import org.reknit.model.TaskClass;
import org.reknit.script.CompiledScript;
import org.reknit.script.ScriptFailure;
import org.reknit.script.ScriptMode;
import org.reknit.script.ScriptRequest;
import org.reknit.script.ScriptRuntime;
import org.reknit.script.Truth;
import org.reknit.trace.EventStream;

/**
 * Evaluates conditions with CETask's strict three-valued rule: a condition that mentions an undefined
 * {@code $this.slot} of its task is unknown and is not run. Each condition is prepared once (compiled,
 * its slot references found); a condition that ran past its time budget is not run again, so one bad
 * condition cannot stall every later tick.
 */
final class ConditionEvaluator {
    private final ScriptRuntime runtime;
    private final EventStream events;
    private final ModelProperties properties;
    private final PlanStandIn plans;
    private final Map<Condition, Prepared> prepared = new IdentityHashMap<>();
    private int evaluations;

    ConditionEvaluator(ScriptRuntime runtime, EventStream events, ModelProperties properties, PlanStandIn plans) {
        this.runtime = runtime;
        this.plans = plans;
        this.events = events;
        this.properties = properties;
    }

    /** How many conditions actually ran as JavaScript (strict skips and unknown-without-script excluded). */
    int evaluations() {
        return evaluations;
    }

    private static final class Prepared {
        final CompiledScript script;
        final List<String> strictSlots;
        boolean timedOut;
        final String failure;

        Prepared(CompiledScript script, List<String> strictSlots, String failure) {
            this.script = script;
            this.strictSlots = strictSlots;
            this.failure = failure;
        }
    }

    /** Evaluates, records on the node and puts an event on the stream. A null condition is unknown, unrecorded. */
    Truth evaluate(Node node, Condition condition, Recipe recipe) {
        if (condition == null) return Truth.UNKNOWN;
        Prepared p = prepare(node.task(), condition);
        Truth value;
        boolean strictSkip = false;
        if (p.script == null) {
            value = Truth.UNKNOWN;
            if (p.failure != null) scriptError(node, condition, p.failure);
        } else if (p.timedOut) {
            value = Truth.UNKNOWN;
        } else if (anyUndefined(node, p.strictSlots)) {
            value = Truth.UNKNOWN;
            strictSkip = true;
        } else {
            try {
                evaluations++;
                value = runtime.condition(p.script, plans.arguments(condition.script(), node, node.conditionSelf()));
            } catch (ScriptFailure f) {
                if (f.reason() == ScriptFailure.Reason.TIMEOUT) p.timedOut = true;
                scriptError(node, condition, f.getMessage());
                value = Truth.UNKNOWN;
            }
        }
        if (condition.kind() != Condition.Kind.APPLICABILITY) node.record(condition.kind(), value);
        else node.recordApplicability(recipe, value);
        if (events.hasListeners()) events.emit(new EngineEvents.ConditionEvaluated(node.ref(), condition.kind(),
                recipe == null ? null : recipe.id(), value, strictSkip));
        return value;
    }

    private void scriptError(Node node, Condition condition, String message) {
        events.emit(new EngineEvents.ScriptError(node.ref(), condition.kind().label() + " of "
                + node.taskId() + " (" + condition.location() + ")", message));
    }


    private boolean anyUndefined(Node node, List<String> slots) {
        for (String s : slots) {
            if (runtime.isUndefined(runtime.get(node.conditionSelf(), s))) return true;
        }
        return false;
    }

    private Prepared prepare(TaskClass task, Condition condition) {
        Prepared p = prepared.get(condition);
        if (p != null) return p;
        if (!condition.hasScript()) {
            p = new Prepared(null, List.of(), null);
        } else {
            ScriptRequest r = request(task, condition);
            try {
                CompiledScript script = runtime.compile(r.source(), r.mode(), r.parameters(), r.origin());
                // Task@strict=false turns CETask's strict rule off for that task's conditions.
                boolean strict = properties.of(task).strict();
                p = new Prepared(script, strict ? strictSlots(task, condition) : List.of(), null);
            } catch (ScriptFailure f) {
                p = new Prepared(null, List.of(), f.getMessage());
            }
        }
        prepared.put(condition, p);
        return p;
    }

    /** How a condition of {@code task} with a script is compiled (also ahead of time, by the engine). */
    static ScriptRequest request(TaskClass task, Condition condition) {
        return new ScriptRequest(condition.script().strip(), ScriptMode.EXPRESSION,
                PlanStandIn.parameters(condition.script()),
                condition.location() + ": " + condition.kind().label() + " of " + task.id());
    }

    /** The declared slots of the task that the condition mentions as {@code $this.slot}. */
    static List<String> strictSlots(TaskClass task, Condition condition) {
        List<String> out = new ArrayList<>();
        for (String slot : condition.thisSlots()) if (task.slot(slot) != null) out.add(slot);
        return out;
    }
}
