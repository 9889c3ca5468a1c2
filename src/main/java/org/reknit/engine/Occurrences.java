package org.reknit.engine;

import java.util.List;
import java.util.Map;

import org.reknit.model.Condition;
import org.reknit.model.Script;
import org.reknit.model.Slot;
import org.reknit.model.TaskClass;
import org.reknit.script.CompiledScript;
import org.reknit.script.ScriptFailure;
import org.reknit.script.ScriptMode;
import org.reknit.script.ScriptRequest;
import org.reknit.script.ScriptRuntime;
import org.reknit.script.Truth;
import org.reknit.trace.EventStream;

/**
 * What happens when a primitive occurs (cetask-semantics §1.4, §1.10): modified inputs are cloned, the
 * grounding script (or Disco's built-in behaviour) runs, {@code when} is set, skipped optional steps are
 * passed, and the occurrence is judged by its script's {@code success} and its postcondition.
 */
final class Occurrences {
    private final ScriptRuntime runtime;
    private final EventStream events;
    private final ConditionEvaluator conditions;
    private final BindingPropagator bindings;
    private final GroundingScripts groundingScripts;
    private final PlanStandIn plans;

    Occurrences(ScriptRuntime runtime, EventStream events, ConditionEvaluator conditions, BindingPropagator bindings,
                GroundingScripts groundingScripts, PlanStandIn plans) {
        this.plans = plans;
        this.runtime = runtime;
        this.events = events;
        this.conditions = conditions;
        this.bindings = bindings;
        this.groundingScripts = groundingScripts;
    }

    /** The scripts that ground {@code task} as {@link #ground} compiles them: the first candidate and its applicability. */
    List<ScriptRequest> requests(TaskClass task) {
        List<Script> candidates = groundingScripts.candidates(task);
        if (candidates.isEmpty()) return List.of();
        Script s = candidates.get(0);
        List<ScriptRequest> out = new java.util.ArrayList<>(2);
        out.add(groundingRequest(s, task));
        if (s.applicable() != null && !s.applicable().isBlank()) out.add(applicabilityRequest(s, task));
        return out;
    }

    private static ScriptRequest groundingRequest(Script s, TaskClass task) {
        return new ScriptRequest(s.text(), ScriptMode.PROGRAM, PlanStandIn.parameters(s.text()), s.location() + ": grounding script of " + task.id());
    }

    private static ScriptRequest applicabilityRequest(Script s, TaskClass task) {
        return new ScriptRequest(s.applicable().strip(), ScriptMode.EXPRESSION, PlanStandIn.parameters(s.applicable()),
                s.location() + ": script applicability of " + task.id());
    }

    /** Whether something grounds the task: a candidate script, or Disco's built-in behaviour. */
    boolean grounded(TaskClass task) {
        return !groundingScripts.candidates(task).isEmpty() || DiscoBuiltins.evaluates(task);
    }

    /** Whether a script (or built-in behaviour) ran, and its failure message, or null. */
    record Ran(boolean script, String failure) { }

    /** Runs what grounds the primitive: CETask uses the first candidate script only (its applicability false: none). */
    Ran ground(Node n) {
        Map<String, Object> before = modifiedInputs(n);
        try {
            return runGrounding(n);
        } finally {
            if (!before.isEmpty()) n.viewAfterOccurrence(viewWith(n, before));
        }
    }

    private Ran runGrounding(Node n) {
        for (Script s : groundingScripts.candidates(n.task())) {
            if (s.applicable() != null && !s.applicable().isBlank() && scriptDisabled(n, s)) break;
            try {
                ScriptRequest r = groundingRequest(s, n.task());
                CompiledScript cs = runtime.compile(r.source(), r.mode(), r.parameters(), r.origin());
                runtime.call(cs, plans.arguments(s.text(), n, n.self()));
                return new Ran(true, null);
            } catch (ScriptFailure f) {
                events.emit(new EngineEvents.ScriptError(n.ref(), "grounding script of " + n.taskId()
                        + " (" + s.location() + ")", f.getMessage()));
                return new Ran(true, f.getMessage());
            }
        }
        if (DiscoBuiltins.evaluates(n.task())) return new Ran(true, evalSlot(n));
        return new Ran(false, null);
    }

    /** Disco's Say.Eval: after the utterance, its {@code eval} slot is evaluated in the global scope. */
    private String evalSlot(Node n) {
        Object text = runtime.get(n.self(), "eval");
        if (runtime.isUndefined(text) || !(runtime.toJava(text) instanceof String program)) return null;
        try {
            runtime.runGlobal(program, n.task().location() + ": eval slot of " + n.taskId());
            return null;
        } catch (ScriptFailure f) {
            events.emit(new EngineEvents.ScriptError(n.ref(), "eval slot of " + n.taskId(), f.getMessage()));
            return f.getMessage();
        }
    }

    /** The node occurs: {@code when} is set, and skipped optional steps before it (or an ancestor) are passed. */
    void occur(Node n) {
        n.occur();
        runtime.put(n.self(), "when", runtime.fromJava((double) System.currentTimeMillis()));
        // An ancestor settled before had all its ancestors settled in the same walk: stop there, so an
        // occurrence does not cost the depth of the tree (a settled node stays settled within an epoch).
        for (Node a = n; a != null && !a.settled(); a = a.parent()) {
            passUnstartedPredecessors(a);
            a.settle();
        }
    }

    /**
     * §1.6: an optional step nobody started is passed once a successor starts; looked-through ones too.
     * Latest first: in an ordered recipe, the steps before a done one were settled when it started.
     */
    private static void passUnstartedPredecessors(Node n) {
        List<Node> predecessors = n.predecessorList();
        for (int i = predecessors.size() - 1; i >= 0; i--) {
            Node p = predecessors.get(i);
            if (p.isOptionalStep() && !p.isAccepted() && !p.isPassed() && !p.isStarted() && !p.isFinished()) {
                p.pass();
                passUnstartedPredecessors(p);
            } else if (n.isChained() && p.status().isDone()) {
                break;
            }
        }
    }

    /**
     * §1.4 after an occurrence: a {@code success} the script set is taken; a false postcondition wins over it;
     * a true one decides only if it is sufficient; unknown changes nothing. Then bindings flow to the parent.
     */
    void judge(Node n, boolean scriptFailed) {
        Object success = runtime.get(n.self(), "success");
        if (!runtime.isUndefined(success) && runtime.toJava(success) instanceof Boolean b) {
            n.judge(b ? Verdict.SUCCESS : Verdict.FAILURE);
        }
        if (scriptFailed) n.judge(Verdict.FAILURE);
        Condition post = n.task().postcondition();
        Truth value = conditions.evaluate(n, post, null);
        if (value == Truth.FALSE) n.judge(Verdict.FAILURE);
        else if (value == Truth.TRUE && n.verdict() == Verdict.UNDECIDED && post.sufficient()) n.judge(Verdict.SUCCESS);
        if (n.parent() != null) bindings.propagate(n.parent());
    }

    private boolean scriptDisabled(Node n, Script s) {
        try {
            ScriptRequest r = applicabilityRequest(s, n.task());
            CompiledScript cs = runtime.compile(r.source(), r.mode(), r.parameters(), r.origin());
            return runtime.condition(cs, plans.arguments(s.applicable(), n, n.self())) == Truth.FALSE;
        } catch (ScriptFailure f) {
            events.emit(new EngineEvents.ScriptError(n.ref(), "script applicability", f.getMessage()));
            return true;
        }
    }

    /** CETask's edu_wpi_cetask_clone in ES5 (no Object.assign: trusted scripts run with Nashorn compatibility). */
    private static final String CLONE = "x == null || typeof x != 'object' ? x : typeof x.clone == 'function' ? x.clone()"
            + " : (function () { var c = Object.create(Object.getPrototypeOf(x));"
            + " for (var p in x) if (Object.prototype.hasOwnProperty.call(x, p)) c[p] = x[p]; return c; })()";
    private static final String SHALLOW = "(function () { var c = {};"
            + " for (var p in x) if (Object.prototype.hasOwnProperty.call(x, p)) c[p] = x[p]; return c; })()";
    private static final List<String> X = List.of("x");

    /**
     * §1.10 as CETask does it: the output of a modified input is the input object itself, which the script then
     * changes; a copy taken before the script is its "before" value. Returns the copies by input name.
     */
    private Map<String, Object> modifiedInputs(Node n) {
        Map<String, Object> copies = new java.util.LinkedHashMap<>();
        for (Slot in : n.task().inputs()) {
            if (in.modified() == null) continue;
            Object value = runtime.get(n.self(), in.name());
            if (runtime.isUndefined(value) || runtime.isNull(value) || !"object".equals(runtime.typeOf(value))) continue;
            if (runtime.isUndefined(runtime.get(n.self(), in.modified()))) runtime.put(n.self(), in.modified(), value);
            try {
                copies.put(in.name(), runtime.call(runtime.compile(CLONE, ScriptMode.EXPRESSION, X, "clone of a modified input"), value));
            } catch (ScriptFailure f) {
                events.emit(new EngineEvents.ScriptError(n.ref(), "clone of the modified input '" + in.name()
                        + "' of " + n.taskId(), f.getMessage()));
            }
        }
        return copies;
    }

    /** What conditions see after the occurrence: {@code $this} with each modified input at its "before" value. */
    private Object viewWith(Node n, Map<String, Object> before) {
        try {
            Object view = runtime.call(runtime.compile(SHALLOW, ScriptMode.EXPRESSION, X, "view of a modified task"), n.self());
            before.forEach((slot, copy) -> runtime.put(view, slot, copy));
            return view;
        } catch (ScriptFailure f) {
            events.emit(new EngineEvents.ScriptError(n.ref(), "view of the modified inputs of " + n.taskId(), f.getMessage()));
            return null;
        }
    }
}
