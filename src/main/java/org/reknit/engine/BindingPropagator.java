package org.reknit.engine;

import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;

import org.reknit.model.Binding;
import org.reknit.model.Recipe;
import org.reknit.model.Slot;
import org.reknit.model.SlotRef;
import org.reknit.model.TaskClass;
import org.reknit.script.CompiledScript;
import org.reknit.script.ScriptFailure;
import org.reknit.script.ScriptMode;
import org.reknit.script.ScriptRuntime;
import org.reknit.trace.EventStream;

/**
 * CETask's bindings: lazy, monotonic and gated by their dependencies. An identity binding ({@code $b.x})
 * copies a defined value, and between two inputs also upward; any other expression waits until every
 * {@code $step.slot} it mentions is defined; a value of {@code undefined} changes nothing; a task that
 * occurred is never updated.
 */
final class BindingPropagator {
    private static final int MAX_ROUNDS = 10;

    private final ScriptRuntime runtime;
    private final EventStream events;
    private final Map<Binding, Prepared> prepared = new IdentityHashMap<>();
    /** A binding that throws would throw on every propagation; it is reported once per owner node. */
    private final Map<Node, java.util.Set<Binding>> reported = new java.util.WeakHashMap<>();

    BindingPropagator(ScriptRuntime runtime, EventStream events) {
        this.runtime = runtime;
        this.events = events;
    }

    /** A binding's compiled script (none for an identity binding), or why it does not compile. */
    private static final class Prepared {
        CompiledScript script;
        List<String> parameters;
        String failure;
    }

    /** Applies the task-level bindings of a node that has not occurred. They are re-applied each time. */
    void applyTaskBindings(Node node) {
        if (node.occurred()) return;
        for (Binding b : node.task().bindings()) {
            Prepared p = prepare(b, List.of("$this"));
            if (p.failure != null) continue;
            if (!dependenciesDefined(b, node, null)) continue;
            Object value = evaluate(node, b, p, new Object[]{node.self()});
            if (value != null && !runtime.isUndefined(value)) runtime.put(node.self(), b.targetSlot(), value);
        }
    }

    /**
     * Propagates the bindings of a node's recipe until nothing changes. Returns a conflict description if an
     * identity binding met a different value already in place, else null.
     */
    String propagate(Node parent) {
        return propagate(parent, true);
    }

    /**
     * As {@link #propagate(Node)}; with {@code report} false a conflict is not put on the stream (the engine
     * propagates again at each visit, as CETask does when a plan is found live, and reports each conflict once).
     */
    String propagate(Node parent, boolean report) {
        Decomposition<Node> d = parent.decomposition();
        if (d == null || d.recipe() == null || d.recipe().bindings().isEmpty()) return null;
        Recipe recipe = d.recipe();
        List<String> parameters = parameters(recipe);
        String conflict = null;
        for (int round = 0; round < MAX_ROUNDS; round++) {
            boolean changed = false;
            for (Binding b : recipe.bindings()) {
                Node target = resolve(parent, b.target());
                if (target == null || target.isRetried()) continue;
                Prepared p = prepare(b, parameters);
                if (p.failure != null) continue;
                SlotRef identity = b.identity();
                if (identity != null) {
                    Node source = resolve(parent, identity.step());
                    if (source == null || source.isRetried()) continue;
                    Object value = runtime.get(source.self(), identity.slot());
                    Object current = runtime.get(target.self(), b.targetSlot());
                    // An occurred target is frozen, but its inputs may still flow up (a user's done with values).
                    if (!runtime.isUndefined(value)) {
                        if (target.occurred()) continue;
                        if (runtime.isUndefined(current)) {
                            runtime.put(target.self(), b.targetSlot(), value);
                            changed = true;
                        } else if (!runtime.identical(current, value) && conflict == null) {
                            conflict = b.slotExpression() + " is " + runtime.display(current) + " but " + b.value().strip()
                                    + " is " + runtime.display(value);
                            if (report) events.emit(new EngineEvents.BindingConflict(parent.ref(), b.slotExpression(), conflict));
                        }
                    } else if (!runtime.isUndefined(current) && !source.occurred()
                            && isInput(target.task(), b.targetSlot()) && isInput(source.task(), identity.slot())) {
                        runtime.put(source.self(), identity.slot(), current);
                        // A retry clears the goal inputs its decomposition set (§1.9, step 2).
                        if (source == parent) parent.markSetUpward(identity.slot());
                        changed = true;
                    }
                    continue;
                }
                if (target.occurred()) continue;
                if (!runtime.isUndefined(runtime.get(target.self(), b.targetSlot()))) continue;
                if (!dependenciesDefined(b, parent, d)) continue;
                Object value = evaluate(parent, b, p, arguments(parent, d, recipe));
                if (value != null && !runtime.isUndefined(value)) {
                    runtime.put(target.self(), b.targetSlot(), value);
                    changed = true;
                }
            }
            if (!changed) break;
        }
        return conflict;
    }

    private Object evaluate(Node owner, Binding b, Prepared p, Object[] args) {
        try {
            return runtime.call(p.script, args);
        } catch (ScriptFailure f) {
            if (reported.computeIfAbsent(owner, k -> new java.util.HashSet<>()).add(b)) {
                events.emit(new EngineEvents.ScriptError(owner.ref(),
                        "binding " + b.slotExpression() + " (" + b.location() + ")", f.getMessage()));
            }
            return null;
        }
    }

    private boolean dependenciesDefined(Binding b, Node parent, Decomposition<Node> d) {
        for (SlotRef r : b.dependencies()) {
            Node n = r.isThis() ? parent : d == null ? null : d.step(r.step());
            if (n == null) return false;
            // CETask waits only on slots that bindings or the goal can define: a slot the task does not declare
            // is no dependency (Sandwich's "$boil.egg == undefined ? new Egg() : $boil.undefined").
            if (!declares(n.task(), r.slot())) continue;
            if (runtime.isUndefined(runtime.get(n.self(), r.slot()))) return false;
        }
        return true;
    }

    private static boolean declares(TaskClass task, String slot) {
        return task.slot(slot) != null || BUILT_IN_SLOTS.contains(slot);
    }

    private static final java.util.Set<String> BUILT_IN_SLOTS = java.util.Set.of("external", "success", "when");

    private static Node resolve(Node parent, String target) {
        if (target.equals("this")) return parent;
        return parent.decomposition() == null ? null : parent.decomposition().step(target);
    }

    private static boolean isInput(TaskClass task, String slot) {
        for (Slot s : task.inputs()) if (s.name().equals(slot)) return true;
        return false;
    }

    static List<String> parameters(Recipe recipe) {
        List<String> ps = new ArrayList<>();
        ps.add("$this");
        for (var s : recipe.steps()) ps.add("$" + s.name());
        return ps;
    }

    private Object[] arguments(Node parent, Decomposition<Node> d, Recipe recipe) {
        Object[] args = new Object[recipe.steps().size() + 1];
        args[0] = parent.self();
        for (int i = 0; i < recipe.steps().size(); i++) {
            Node n = d.step(recipe.steps().get(i).name());
            args[i + 1] = n == null ? runtime.undefined() : n.self();
        }
        return args;
    }

    private Prepared prepare(Binding b, List<String> parameters) {
        Prepared p = prepared.get(b);
        if (p != null) return p;
        p = new Prepared();
        if (!b.isIdentity()) {
            try {
                p.script = runtime.compile(b.value().strip(), ScriptMode.EXPRESSION, parameters,
                        b.location() + ": binding " + b.slotExpression());
            } catch (ScriptFailure f) {
                p.failure = f.getMessage();
            }
        }
        prepared.put(b, p);
        return p;
    }
}
