package org.reknit.interaction;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.reknit.engine.Engine;
import org.reknit.engine.ModelProperties;
import org.reknit.engine.Node;
import org.reknit.model.Condition;
import org.reknit.model.Recipe;
import org.reknit.model.TaskClass;
import org.reknit.script.ScriptRuntime;
import org.reknit.script.Truth;

/**
 * CETask's plan predicates over the engine's task tree, as its Guide sees them (cetask-semantics §1.2):
 * live, done, blocked, optional, passed, exhausted, complete; the lazy expansion of decompositions
 * (decomposeAll, one level of recursion at a time); plan recognition (explain) and the verdicts after an
 * occurrence. The engine keeps the tree, the slots, the bindings and runs the conditions; this class only
 * reads it the way CETask does and asks the engine for single changes.
 */
final class PlanTree {
    private final Engine engine;
    private final ScriptRuntime runtime;
    private ModelProperties properties;
    /** Liveness and postconditions are cached per tick, as CETask does; every change clears them. */
    private final Map<Node, Boolean> live = new IdentityHashMap<>();
    private final Map<Node, Truth> achieved = new IdentityHashMap<>();
    /** The recipes that failed for a plan: no longer candidates, and a plan whose recipe failed is complete but not done. */
    private final Map<Node, Set<Recipe>> failedRecipes = new IdentityHashMap<>();
    /** CETask's execution focus: where the Guide looks first for the next thing to do. */
    private Node focus;

    PlanTree(Engine engine) {
        this.engine = engine;
        this.runtime = engine.runtime();
        this.properties = new ModelProperties(engine.models());
    }

    Engine engine() { return engine; }

    /** The recipes that failed for a plan, by serial, for a snapshot. */
    List<InteractionSnapshot.FailedRecipes> failedRecipes() {
        List<InteractionSnapshot.FailedRecipes> out = new ArrayList<>();
        for (Map.Entry<Node, Set<Recipe>> e : failedRecipes.entrySet()) {
            List<String> ids = new ArrayList<>();
            for (Recipe r : recipes(e.getKey().task())) if (e.getValue().contains(r)) ids.add(r.id());
            out.add(new InteractionSnapshot.FailedRecipes(e.getKey().serial(), ids));
        }
        out.sort(java.util.Comparator.comparingInt(InteractionSnapshot.FailedRecipes::node));
        return out;
    }

    /** Goes on from a snapshot: the engine holds its tree already. */
    void restore(Node focus, List<InteractionSnapshot.FailedRecipes> failed) {
        this.focus = focus;
        for (InteractionSnapshot.FailedRecipes f : failed) {
            Node n = engine.node(f.node());
            Set<Recipe> set = failedRecipes.computeIfAbsent(n, k -> new HashSet<>());
            for (String id : f.recipes()) {
                Recipe found = null;
                for (Recipe r : recipes(n.task())) if (id.equals(r.id())) found = r;
                if (found == null) throw new IllegalArgumentException("the models have no recipe " + id + " for " + n.taskId());
                set.add(found);
            }
        }
        tick();
    }

    ModelProperties properties() { return properties; }

    /** The engine took more models: their properties count from now on. */
    void modelsAdded() {
        properties = new ModelProperties(engine.models());
        tick();
    }

    Node focus() { return focus; }

    List<Node> tops() { return engine.tops(); }

    // ------------------------------------------------------------------ focus

    /**
     * Moves the focus; true when the move leaves a started, unfinished plan for an unrelated one
     * (CETask's "unnecessary focus shift", which the Guide reports as "We have not finished ...").
     */
    boolean setFocus(Node next) {
        if (next == focus) return false;
        Node old = focus;
        focus = next;
        return old != null && isStarted(old) && !isDone(old)
                && (next == null || !(isAncestor(next, old) || isAncestor(old, next)));
    }

    /** The nearest ancestor of {@code n} that still has something to do, or null. */
    Node newFocus(Node n) {
        Node parent = n.parent();
        if (parent == null || isRoot(parent)) return null;
        return isLive(parent) || hasLiveDescendants(parent) ? parent : newFocus(parent);
    }

    void clear() {
        engine.clearTops();
        focus = null;
        failedRecipes.clear();
        tick();
    }

    Node addTop(TaskClass task, Map<String, Object> slots) {
        Node top = engine.addTop(task, slots);
        tick();
        if (!isDone(top)) {
            decomposeAll(top, new ArrayList<>());
            if (focus == null) focus = top;
        }
        return top;
    }

    Node topOf(Node n) {
        Node p = n;
        while (p.parent() != null && !isRoot(p.parent())) p = p.parent();
        return p;
    }

    static boolean isRoot(Node n) { return n.parent() == null; }

    /** True when {@code ancestor} is a proper ancestor of {@code n}. */
    static boolean isAncestor(Node ancestor, Node n) {
        for (Node p = n.parent(); p != null; p = p.parent()) if (p == ancestor) return true;
        return false;
    }

    // ------------------------------------------------------------------ ticks

    /** Forgets cached liveness and postconditions, refreshes bindings, and looks for fortuitous successes. */
    void tick() {
        live.clear();
        achieved.clear();
        for (Node top : tops()) refresh(top);
        live.clear();
        achieved.clear();
        for (Node top : tops()) checkSuccess(top);
    }

    private void refresh(Node n) {
        engine.refreshSlots(n);
        if (n.decomposition() != null) engine.propagateBindings(n);
        for (Node c : n.children()) refresh(c);
    }

    /** §1.4 fortuitous success: a plan that is not live because its sufficient postcondition holds succeeds. */
    private void checkSuccess(Node n) {
        if (isLive(n)) {
            for (Node c : n.children()) checkSuccess(c);
        } else if (success(n) == null && sufficient(n) && isLiveAchieved(n) && achieved(n) == Truth.TRUE) {
            engine.setSuccess(n, true);
            live.clear();
            achieved.clear();
        }
    }

    // ------------------------------------------------------------------ predicates

    /** A primitive whose failed occurrence a repair replaced by a plan has that plan as its steps: not primitive now. */
    boolean isPrimitive(Node n) { return isPrimitive(n.task()) && n.decomposition() == null; }

    boolean isPrimitive(TaskClass t) {
        if (Boolean.FALSE.equals(properties.flag(t.id() + "@primitive"))) return false;
        if (Boolean.TRUE.equals(properties.flag(t.id() + "@primitive"))) return true;
        return engine.models().recipesFor(t.ref()).isEmpty() && properties.get(t.id() + "@decomposition") == null;
    }

    /**
     * {@code Task@simulated=true}: the task's grounding script simulates the act in the model's world (a
     * person's act, in a world the host does not observe), so the user's {@code done} runs it as {@code execute} does.
     */
    boolean simulated(Node n) {
        return Boolean.TRUE.equals(properties.flag(n.task().id() + "@simulated")) && engine.hasGroundingScript(n.task());
    }

    boolean isDecomposed(Node n) { return n.decomposition() != null; }

    /** CETask's success slot: true, false, or null while undecided. */
    static Boolean success(Node n) {
        return switch (n.verdict()) {
            case SUCCESS -> Boolean.TRUE;
            case FAILURE -> Boolean.FALSE;
            case UNDECIDED -> null;
        };
    }

    boolean isFailed(Node n) { return Boolean.FALSE.equals(success(n)); }

    boolean isSucceeded(Node n) { return Boolean.TRUE.equals(success(n)); }

    boolean isDone(Node n) { return (n.occurred() || isSucceeded(n) || isComplete(n)) && !isFailed(n); }

    boolean isComplete(Node n) {
        if (!isDecomposed(n)) return false;
        Recipe mine = n.decomposition().recipe();
        if (mine != null && failedRecipes.getOrDefault(n, Set.of()).contains(mine)) return true;
        for (Node step : n.children()) {
            if (!isDone(step) && !step.isOptionalStep() && !step.isSuperseded()) return false;
        }
        return true;
    }

    /** It or a step below that counts occurred, or a repair resumed it (superseded steps do not count). */
    boolean isStarted(Node n) { return n.isStarted(); }

    boolean isLive(Node n) {
        Boolean cached = live.get(n);
        if (cached != null) return cached;
        boolean value = !isComplete(n) && isLivePlan(n);
        live.put(n, value);
        if (value) engine.refreshSlots(n);
        return value;
    }

    private boolean isLivePlan(Node n) {
        if (isRoot(n)) return true;
        return !n.isSuperseded() && success(n) == null && isLiveAchieved(n)
                && !(sufficient(n) && achieved(n) == Truth.TRUE)
                && isLivePlan(n.parent());
    }

    private boolean isLiveAchieved(Node n) {
        return !n.occurred() && !isPassed(n) && isRequiredDone(n)
                && (isStarted(n) || engine.precondition(n) != Truth.FALSE)
                && !isFailed(n);
    }

    private boolean sufficient(Node n) {
        Condition post = n.task().postcondition();
        return post != null && post.sufficient();
    }

    Truth achieved(Node n) {
        Truth t = achieved.get(n);
        if (t == null) {
            t = engine.postcondition(n);
            achieved.put(n, t);
        }
        return t;
    }

    boolean isOptional(Node n) {
        if (isRoot(n) || isStarted(n)) return false;
        if (n.isOptionalStep() && engine.precondition(n) != Truth.TRUE) return true;
        return n.parent() != null && !isRoot(n.parent()) && isOptional(n.parent());
    }

    boolean isPassed(Node n) {
        Node parent = n.parent();
        if (parent == null || isRoot(parent)) return false;
        for (Node sibling : parent.children()) {
            if (sibling.predecessors().contains(n) && isStarted(sibling)) return true;
        }
        return isPassed(parent);
    }

    boolean isBlocked(Node n) {
        return !isRequiredDone(n) || (n.parent() != null && !isRoot(n.parent()) && isBlocked(n.parent()));
    }

    private boolean isRequiredDone(Node n) {
        for (Node p : n.predecessors()) {
            if (!n.isRepeatCopy() && p.isOptionalStep() && isOptional(p)) {
                if (!isRequiredDone(p)) return false;
            } else if (!isDone(p) && !p.isSuperseded()) {
                return false;
            }
        }
        return true;
    }

    private boolean isExhausted(Node n) {
        if (n.isSuperseded() || success(n) != null || isMoot(n) || !isRequiredDone(n)
                || (!isStarted(n) && engine.precondition(n) == Truth.FALSE)) return true;
        if (isPrimitive(n)) return !isLive(n);
        if (isDecomposed(n)) {
            for (Node c : n.children()) if (!isExhausted(c)) return false;
            return true;
        }
        return isDone(n) && !hasLiveChild(n);
    }

    private boolean isMoot(Node n) { return !isComplete(n) && isMooted(n); }

    private boolean isMooted(Node n) {
        Node p = n.parent();
        return p != null && !isRoot(p) && (p.occurred() || isSucceeded(p) || isMooted(p));
    }

    private boolean hasLiveChild(Node n) {
        for (Node c : n.children()) if (isLive(c)) return true;
        return false;
    }

    /** The live plans below {@code n}, each after its own live descendants (CETask's order). */
    List<Node> liveDescendants(Node n) {
        List<Node> out = new ArrayList<>();
        collectLive(n, out);
        return out;
    }

    private void collectLive(Node n, List<Node> out) {
        for (Node c : n.children()) {
            collectLive(c, out);
            if (isLive(c)) out.add(c);
        }
    }

    boolean hasLiveDescendants(Node n) {
        for (Node c : n.children()) if (isLive(c) || hasLiveDescendants(c)) return true;
        return false;
    }

    List<Node> liveChildren(Node n) {
        List<Node> out = new ArrayList<>();
        for (Node c : n.children()) if (isLive(c)) out.add(c);
        return out;
    }

    // ------------------------------------------------------------------ decompositions

    List<Recipe> recipes(TaskClass t) { return engine.models().recipesFor(t.ref()); }

    /** The recipes this plan may still take: not inapplicable, not failed for it (CETask's getDecompositions). */
    List<Recipe> candidates(Node n) {
        List<Recipe> out = new ArrayList<>();
        for (Recipe r : recipes(n.task())) {
            if (failedRecipes.getOrDefault(n, Set.of()).contains(r)) continue;
            if (engine.applicable(n, r) == Truth.FALSE) continue;
            out.add(r);
        }
        return out;
    }

    /** After a repair: verdicts it took back are forgotten here too (a failed recipe the plan resumes is live again). */
    void repaired() {
        failedRecipes.keySet().removeIf(n -> !isFailed(n));
        tick();
    }

    Boolean authorized(Recipe r) { return r.id() == null ? null : properties.flag(r.id() + "@authorized"); }

    boolean apply(Node n, Recipe r) {
        boolean applied = engine.decompose(n, r);
        tick();
        return applied;
    }

    /** Expands every top-level plan as far as CETask would now; true if anything was decomposed. */
    boolean decomposeAll() {
        boolean applied = false;
        for (Node top : tops()) {
            if (!isDone(top) && decomposeAll(top, new ArrayList<>())) {
                applied = true;
                tick();
            }
        }
        return applied;
    }

    /**
     * CETask's Plan.decomposeAll: the unique known recipe (not de-authorized, not inapplicable) is applied to
     * a plan that is not decomposed, but a recursive recipe only once per path unless the plan is the focus
     * or a child of it, or is live under a started recursive parent: recursion unrolls one level at a time.
     */
    private boolean decomposeAll(Node n, List<Recipe> stack) {
        boolean applied = false;
        if (!(isPrimitive(n) || isDecomposed(n) || isDone(n))) {
            List<Recipe> known = recipes(n.task());
            Recipe r = known.size() == 1 && !Boolean.FALSE.equals(authorized(known.get(0))) ? known.get(0) : null;
            if (r != null && engine.applicable(n, r) != Truth.FALSE) {
                boolean nearFocus = focus != null && (focus == n || focus.children().contains(n));
                if (!stack.contains(r) || nearFocus || (isLive(n) && startedRecursiveParent(n, r))) {
                    engine.decompose(n, r);
                    live.clear();
                    achieved.clear();
                    applied = true;
                }
            }
        }
        Recipe mine = n.decomposition() == null ? null : n.decomposition().recipe();
        if (mine != null) stack.add(mine);
        for (Node c : n.children()) if (decomposeAll(c, stack)) applied = true;
        if (mine != null) stack.remove(stack.size() - 1);
        return applied;
    }

    private boolean startedRecursiveParent(Node n, Recipe r) {
        for (Node p = n.parent(); p != null && !isRoot(p); p = p.parent()) {
            if (p.decomposition() != null && p.decomposition().recipe() == r) return isStarted(p);
        }
        return false;
    }

    // ------------------------------------------------------------------ recognition

    /** The plan an occurrence (or a named goal) belongs to: under the focus, then its top, then anywhere. */
    Node explainBest(TaskClass task, Object slots) {
        List<Node> found = new ArrayList<>();
        Node top = null;
        if (focus != null) {
            if (isLive(focus) && matches(focus, task, slots)) found.add(focus);
            for (Node c : focus.children()) explain(c, task, slots, found, null);
            if (!found.isEmpty()) return found.get(0);
            top = topOf(focus);
            explain(top, task, slots, found, focus);
            if (!found.isEmpty()) return found.get(0);
        }
        for (Node t : tops()) explain(t, task, slots, found, top);
        return found.isEmpty() ? null : found.get(0);
    }

    private void explain(Node n, TaskClass task, Object slots, List<Node> found, Node exclude) {
        if (n == exclude || !isLive(n)) return;
        if (matches(n, task, slots)) found.add(n);
        for (Node c : n.children()) explain(c, task, slots, found, exclude);
    }

    /** Same task, and no slot defined on both sides with different values. */
    boolean matches(Node n, TaskClass task, Object slots) {
        if (!n.task().ref().equals(task.ref())) return false;
        for (String name : slotNames(task)) {
            Object mine = runtime.get(n.self(), name);
            Object theirs = runtime.get(slots, name);
            if (runtime.isUndefined(mine) || runtime.isUndefined(theirs)) continue;
            if (!runtime.identical(mine, theirs)) return false;
        }
        return true;
    }

    /** Declared inputs and outputs, then CETask's predefined {@code external} and {@code success}. */
    static List<String> slotNames(TaskClass task) {
        List<String> out = new ArrayList<>();
        for (var s : task.inputs()) out.add(s.name());
        for (var s : task.outputs()) out.add(s.name());
        out.add("external");
        out.add("success");
        return out;
    }

    /** Copies the defined slot values of an occurrence into the plan it matched. */
    void copyInto(Node n, Object slots) {
        if (n.occurred()) return;
        for (String name : runtime.keys(slots)) {
            Object v = runtime.get(slots, name);
            if (!runtime.isUndefined(v)) runtime.put(n.self(), name, v);
        }
        if (n.parent() != null && !isRoot(n.parent())) engine.propagateBindings(n.parent());
        if (n.decomposition() != null) engine.propagateBindings(n);
        tick();
    }

    // ------------------------------------------------------------------ verdicts

    /** After an occurrence: each started and exhausted plan from here up is judged by its postcondition. */
    void checkAchieved(Node n) {
        tick();
        for (Node p = n; p != null && !isRoot(p); p = p.parent()) {
            if (isStarted(p) && isExhausted(p)) {
                Boolean success = judge(p);
                if (p.decomposition() != null && (Boolean.FALSE.equals(success) || (success == null && hasFailedChild(p)))) {
                    // A repair's plan under a primitive has no recipe to count as failed.
                    Recipe r = p.decomposition().recipe();
                    if (r != null) failedRecipes.computeIfAbsent(p, k -> new HashSet<>()).add(r);
                    engine.setSuccess(p, false);
                }
                live.clear();
                achieved.clear();
            }
        }
        tick();
    }

    private Boolean judge(Node p) {
        Truth condition = achieved(p);
        if (condition != Truth.UNKNOWN) {
            boolean value = condition == Truth.TRUE;
            if (success(p) == null) {
                if (!value || sufficient(p)) engine.setSuccess(p, value);
            } else if (!value && success(p)) {
                engine.setSuccess(p, false);
            }
        }
        return success(p);
    }

    private boolean hasFailedChild(Node p) {
        for (Node c : p.children()) if (isFailed(c)) return true;
        return false;
    }

    /** True if the inputs CETask requires before an occurrence are all defined. */
    boolean definedInputs(TaskClass task, Object slots) {
        for (var s : task.inputs()) if (runtime.isUndefined(runtime.get(slots, s.name()))) return false;
        return true;
    }

    Set<String> undefinedInputs(Node n) {
        Set<String> out = new HashSet<>();
        for (var s : n.task().inputs()) if (runtime.isUndefined(runtime.get(n.self(), s.name()))) out.add(s.name());
        return out;
    }
}
