package org.reknit.engine;

import java.util.ArrayList;
import java.util.Collection;
import java.util.Collections;
import java.util.EnumMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.reknit.model.Condition;
import org.reknit.model.Recipe;
import org.reknit.model.Step;
import org.reknit.model.TaskClass;
import org.reknit.script.Truth;

/**
 * A task instance in the live tree. Its slots live in the JS object {@link #self()} ({@code $this}). The
 * engine changes a node only through the transitions below (occur, judge, complete, supersede, retry, ...);
 * its {@link #status()} is derived from the few facts they set, so there is one place that says what a node is.
 */
public final class Node {
    private final int serial;
    private final TaskClass task;
    private final Node parent;
    private final String stepName;
    private final Step step;
    private final Object self;
    private final boolean optional;
    /** Null for a node of the model. */
    private final RepairStep repair;
    /** Null for a node made outside an engine: nothing is cached. */
    private final Epoch epoch;

    private boolean occurred;
    private Verdict verdict = Verdict.UNDECIDED;
    private boolean complete;
    private boolean superseded;
    private boolean retried;
    private boolean passed;
    private boolean inapplicable;
    private boolean beforeFired;
    /** An optional step someone said yes to (CETask's should = true): it is no longer optional. */
    private boolean accepted;
    /** Someone said the system may do it although the model says {@code @authorized=false} (Disco's "You should"). */
    private boolean authorized;
    /** Failed occurrences of a primitive that {@code @retry} made it do again (CETask's retry copies). */
    private int failedAttempts;
    /**
     * Its required steps are done and Disco is asking about a trailing optional step: CETask's plan is done
     * then (Retry2: "[A] -done" above "[D] -optionalStep -optional -live"), though not finished: D may still be done.
     */
    private boolean doneWhileAsked;
    /** Set when a repair made this node resume with a plan after it had run: it counts as started. */
    private boolean resumedByRepair;
    private Decomposition<Node> decomposition;
    private final Set<Recipe> triedRecipes = new HashSet<>();
    /** Input slots of this node that its decomposition's input-to-input bindings set upward. */
    private final Set<String> setUpward = new LinkedHashSet<>();
    private final List<Node> predecessors = new ArrayList<>();
    private final List<Node> predecessorsView = Collections.unmodifiableList(predecessors);
    /**
     * True when the predecessors are those of an ordered recipe: every earlier sibling, so the last one's
     * predecessors include all the others. Lets {@link #isBlocked()} look at the last one only.
     */
    private boolean chained;
    /** For the copies name$1... of a repeated step, the first copy, whose slot values they receive (§1.6). */
    private Node firstCopy;
    /** The epoch in which this node was found not blocked; -1 if never. */
    private int releasedIn = -1;
    /** The epoch in which the optional steps before it were passed as it started; -1 if never. */
    private int settledIn = -1;
    /**
     * For a task with modified inputs that occurred: {@code $this} with those inputs at their values before the
     * script (CETask's clonedInputs), which its conditions see from then on; null otherwise.
     */
    private Object conditionView;
    private final Map<Condition.Kind, Truth> evaluated = new EnumMap<>(Condition.Kind.class);
    private final Map<Recipe, Truth> applicability = new LinkedHashMap<>();
    /** Recipes tried before a retry, kept for the printout. */
    private final List<Decomposition<Node>> history = new ArrayList<>();
    /** Made on first use: parent, step name and task never change, so neither does the reference. */
    private NodeRef ref;

    Node(int serial, TaskClass task, Node parent, String stepName, Step step, Object self, boolean optional,
         RepairStep repair, Epoch epoch) {
        this.serial = serial;
        this.task = task;
        this.parent = parent;
        this.stepName = stepName;
        this.step = step;
        this.self = self;
        this.optional = optional;
        this.repair = repair;
        this.epoch = epoch;
    }

    // ---------------------------------------------------------------- what it is

    public int serial() { return serial; }

    public TaskClass task() { return task; }

    public String taskId() { return task.id(); }

    public Node parent() { return parent; }

    /** The step name in the parent's recipe; null for the goal and for repair steps. */
    public String stepName() { return stepName; }

    public Step step() { return step; }

    /** The {@code $this} JS object holding the slots. */
    public Object self() { return self; }

    /** The {@code $this} its conditions see: after an occurrence with modified inputs, their "before" values. */
    Object conditionSelf() { return occurred && conditionView != null ? conditionView : self; }

    /** What its conditions see once it occurred (see {@link #conditionSelf()}). */
    void viewAfterOccurrence(Object view) { conditionView = view; }

    public boolean isOptionalStep() { return optional; }

    /** A copy name$1, name$2... of a repeated step (§1.6). */
    public boolean isRepeatCopy() { return firstCopy != null; }

    public boolean isAccepted() { return accepted; }

    public boolean occurred() { return occurred; }

    public Verdict verdict() { return verdict; }

    public Decomposition<Node> decomposition() { return decomposition; }

    public List<Node> children() {
        return decomposition == null ? List.of() : decomposition.children();
    }

    public List<Node> predecessors() { return List.copyOf(predecessors); }

    /** The repair that spliced this node, or null for a node of the model. */
    public RepairStep repair() { return repair; }

    public boolean isRepairStep() { return repair != null; }

    /** The number of the repair that spliced this node, or 0. */
    public int repairNumber() { return repair == null ? 0 : repair.number(); }

    /** 0 for nodes of the model; n for a node spliced by a repair whose nesting is n. */
    public int repairDepth() { return repair == null ? 0 : repair.depth(); }

    public boolean isSuperseded() { return superseded; }

    boolean isRetried() { return retried; }

    boolean isPassed() { return passed; }

    boolean isComplete() { return complete; }

    boolean isChained() { return chained; }

    Node firstCopy() { return firstCopy; }

    /** CETask's repeat step: 0 for a step or the first copy, n for the copy {@code name$n} (step names have no '$'). */
    int repeatIndex() {
        return firstCopy == null ? 0 : Integer.parseInt(stepName.substring(stepName.lastIndexOf('$') + 1));
    }

    /** Read-only, for the engine's loops over predecessors. */
    List<Node> predecessorList() { return predecessorsView; }

    Set<String> setUpward() { return Collections.unmodifiableSet(setUpward); }

    boolean hasTried(Recipe recipe) { return triedRecipes.contains(recipe); }

    /** The recorded value of a condition, or null if it was never evaluated. */
    public Truth evaluated(Condition.Kind kind) { return evaluated.get(kind); }

    /** The recorded applicability of each recipe evaluated for this node, in evaluation order. */
    public Map<Recipe, Truth> applicability() { return Collections.unmodifiableMap(applicability); }

    public List<Decomposition<Node>> history() { return List.copyOf(history); }

    public Set<Recipe> triedRecipes() { return Set.copyOf(triedRecipes); }

    // ---------------------------------------------------------------- transitions (the engine's, and TreeSurgery's)

    void record(Condition.Kind kind, Truth value) { evaluated.put(kind, value); }

    void forget(Condition.Kind kind) { evaluated.remove(kind); }

    void recordApplicability(Recipe recipe, Truth value) { applicability.put(recipe, value); }

    /** Before it chooses a recipe again: forget that its recipes were all inapplicable. */
    void reconsiderRecipes() {
        inapplicable = false;
        applicability.clear();
    }

    void inapplicable(boolean value) { inapplicable = value; }

    /** True the first time only: the host's "before" hook fires once per node. */
    boolean firstVisit() {
        if (beforeFired) return false;
        beforeFired = true;
        return true;
    }

    void accept() { accepted = true; }

    boolean isAuthorized() { return authorized; }

    void authorize() { authorized = true; }

    /** How many times it failed and was done again ({@code @retry}). */
    public int failedAttempts() { return failedAttempts; }

    /** A failed primitive is done again (CETask's Plan.retry of a {@code @retry} primitive): it is open once more. */
    void retryOccurrence() {
        failedAttempts++;
        occurred = false;
        verdict = Verdict.UNDECIDED;
        complete = false;
        conditionView = null;
        evaluated.remove(Condition.Kind.POSTCONDITION);
    }

    void occur() { occurred = true; }

    void judge(Verdict v) { verdict = v; }

    /** Its required steps are done, or its sufficient postcondition holds; the verdict is given apart. */
    void complete() { complete = true; }

    /** See {@link #doneWhileAsked}. */
    void doneWhileOptionalStepIsAsked() { doneWhileAsked = true; }

    /**
     * An ancestor finished without the descendants that had not (TailRecursion's inner openDrawerHarder, once
     * the goal succeeded fortuitously): they are passed, as CETask shows them neither live nor done. With a
     * stack, since the tree may be deep.
     */
    void passOpenDescendants() {
        java.util.ArrayDeque<Node> todo = new java.util.ArrayDeque<>(children());
        while (!todo.isEmpty()) {
            Node c = todo.pop();
            if (!c.status().isFinished()) c.passed = true;
            todo.addAll(c.children());
        }
    }

    /** Takes back a failure verdict, so that a repair or a retry can resume the node. */
    void clearFailure() {
        if (verdict != Verdict.FAILURE) return;
        verdict = Verdict.UNDECIDED;
        complete = false;
    }

    /** A plan made it unnecessary; a failed step may be superseded, a done one not. Returns false if nothing changed. */
    boolean supersede() {
        if (superseded || retried || passed || status().isDone()) return false;
        superseded = true;
        return true;
    }

    /** An optional step skipped because a later step started or its parent completed without it. */
    void pass() { passed = true; }

    void decompose(Decomposition<Node> d) {
        if (d.recipe() != null) triedRecipes.add(d.recipe());
        decomposition = d;
    }

    /** The recipe was not applied after all (a binding conflict). */
    void undoDecomposition() { decomposition = null; }

    /**
     * The parent retries another recipe: this decomposition and the subtree below it are kept as history,
     * the node is open again. Returns the input slots its bindings had set upward, which the caller clears.
     */
    List<String> retryAnotherRecipe() {
        markRetried(decomposition);
        history.add(decomposition);
        decomposition = null;
        complete = false;
        verdict = Verdict.UNDECIDED;
        List<String> up = List.copyOf(setUpward);
        setUpward.clear();
        return up;
    }

    private static void markRetried(Decomposition<Node> d) {
        java.util.ArrayDeque<Node> todo = new java.util.ArrayDeque<>(d.children());
        while (!todo.isEmpty()) {
            Node c = todo.pop();
            c.retried = true;
            todo.addAll(c.children());
        }
    }

    /**
     * A repair makes it resume with the plan as its remaining steps, whether it had run (and failed) or not:
     * either way it is under way now, so its precondition is not checked again and its postcondition will be.
     */
    void resumeByRepair() {
        if (decomposition == null) decomposition = new Decomposition<>(null);
        occurred = false;
        resumedByRepair = true;
        verdict = Verdict.UNDECIDED;
        complete = false;
        evaluated.remove(Condition.Kind.POSTCONDITION);
    }

    void addPredecessor(Node p) { predecessors.add(p); }

    void addPredecessors(Collection<Node> ps) { predecessors.addAll(ps); }

    /** Every earlier sibling of an ordered recipe precedes it (see {@link #chained}). */
    void chainAfter(List<Node> earlier) {
        predecessors.addAll(earlier);
        chained = true;
    }

    void copyOf(Node first) { firstCopy = first; }

    void markSetUpward(String slot) { setUpward.add(slot); }

    // ---------------------------------------------------------------- derived

    /**
     * It or a descendant that still counts (not superseded, not retried) occurred. Searched with a stack, not
     * recursion, so a tree of any depth is fine; the search stops at the first started node it meets.
     */
    public boolean isStarted() {
        if (startedHere()) return true;
        if (decomposition == null) return false;
        // The children first, by index and allocating nothing: the first child of a started recipe usually
        // answers at once, and an unstarted one's children mostly have no steps of their own yet.
        List<Node> children = decomposition.children();
        boolean deeper = false;
        for (int i = 0; i < children.size(); i++) {
            Node c = children.get(i);
            if (c.superseded || c.retried) continue;
            if (c.startedHere()) return true;
            deeper |= c.decomposition != null && !c.decomposition.children().isEmpty();
        }
        return deeper && startedBelow();
    }

    /** The whole subtree, depth first. */
    private boolean startedBelow() {
        // A stack of iterators, not of nodes: copying each child list would cost the width of a recipe at
        // every call.
        java.util.ArrayDeque<java.util.Iterator<Node>> todo = new java.util.ArrayDeque<>();
        todo.push(decomposition.children().iterator());
        while (!todo.isEmpty()) {
            java.util.Iterator<Node> siblings = todo.peek();
            if (!siblings.hasNext()) {
                todo.pop();
                continue;
            }
            Node c = siblings.next();
            if (c.superseded || c.retried) continue;
            if (c.startedHere()) return true;
            if (c.decomposition != null && !c.decomposition.children().isEmpty()) todo.push(c.decomposition.children().iterator());
        }
        return false;
    }

    private boolean startedHere() {
        return occurred || complete || resumedByRepair;
    }

    /** Finished, whichever way: successors and the parent stop waiting for it. */
    public boolean isFinished() { return status().isFinished() && !(doneWhileAsked && !complete && verdict == Verdict.UNDECIDED); }

    /** Finished so that successors may go on. Superseded and passed steps count: nothing waits for them. */
    boolean letsSuccessorsGo() {
        NodeStatus s = status();
        return s.isDone() || s == NodeStatus.PASSED || s == NodeStatus.SUPERSEDED;
    }

    /**
     * True when a predecessor, here or of an ancestor, is not done. Unstarted optional predecessors are looked
     * through. The ancestors not known to be released are checked from the top down, without recursion.
     */
    public boolean isBlocked() {
        if (knownReleased()) return false;
        if (parent == null || parent.knownReleased()) {
            // The usual case, without a list: the walk asks about the children of a node it came down to.
            if (ownPredecessorsBlock()) return true;
            if (epoch != null) releasedIn = epoch.value();
            return false;
        }
        List<Node> unknown = new ArrayList<>();
        for (Node a = this; a != null && !a.knownReleased(); a = a.parent) unknown.add(a);
        for (int i = unknown.size() - 1; i >= 0; i--) {
            Node a = unknown.get(i);
            if (a.ownPredecessorsBlock()) return true;
            if (a.epoch != null) a.releasedIn = a.epoch.value();
        }
        return false;
    }

    private boolean knownReleased() {
        return epoch != null && releasedIn == epoch.value();
    }

    /** Its unstarted optional predecessors were passed in this epoch (see Occurrences#occur). */
    boolean settled() {
        return epoch != null && settledIn == epoch.value();
    }

    void settle() {
        if (epoch != null) settledIn = epoch.value();
    }

    private boolean ownPredecessorsBlock() {
        if (chained && !predecessors.isEmpty()) {
            Node last = predecessors.get(predecessors.size() - 1);
            if (!predecessorDone(last)) return true;
            // Our predecessors are last's and last itself: if last is not blocked, none of the others blocks us.
            if (!last.isBlocked()) return false;
        }
        for (Node p : predecessors) if (!predecessorDone(p)) return true;
        return false;
    }

    private static boolean predecessorDone(Node p) {
        if (p.letsSuccessorsGo()) return true;
        if (p.optional && !p.accepted && !p.isStarted() && !p.isFinished()) {
            for (Node pp : p.predecessors) if (!predecessorDone(pp)) return false;
            return true;
        }
        return false;
    }

    /** The one place a node's status is decided. */
    public NodeStatus status() {
        // A failed attempt's nodes keep the status they finished with, as CETask's do (GHIJ: "[User execute I] -failed").
        if (retried && !passed && verdict == Verdict.UNDECIDED && !occurred && !complete) return NodeStatus.RETRIED;
        if (superseded) return NodeStatus.SUPERSEDED;
        if (passed) return NodeStatus.PASSED;
        if (verdict == Verdict.FAILURE) return NodeStatus.FAILED;
        if (verdict == Verdict.SUCCESS) return NodeStatus.SUCCEEDED;
        if (occurred || complete || doneWhileAsked) return NodeStatus.DONE;
        if (isStarted()) return NodeStatus.STARTED;
        // An optional step shows as optional whether or not its predecessors are done (AnnexB's selectPreset).
        if (optional && !accepted) return NodeStatus.OPTIONAL;
        if (isBlocked()) return NodeStatus.BLOCKED;
        if (inapplicable || evaluated.get(Condition.Kind.PRECONDITION) == Truth.FALSE) return NodeStatus.INAPPLICABLE;
        return NodeStatus.LIVE;
    }

    /** This node as events name it. */
    public NodeRef ref() {
        if (ref != null) return ref;
        List<Node> uncached = new ArrayList<>();
        for (Node a = this; a != null && a.ref == null; a = a.parent) uncached.add(a);
        for (int i = uncached.size() - 1; i >= 0; i--) uncached.get(i).makeRef();
        return ref;
    }

    /**
     * Made from the parent's, which is made already. A run of more than {@link #RUN} equal step names (a
     * recursive recipe) is written once with its length, {@code Loop/b{5000}/a}, so a path stays short at any depth.
     */
    private void makeRef() {
        if (parent == null || parent.parent == null) {
            ref = new NodeRef(serial, task.id(), task.id());
            return;
        }
        runSegment = pathStep();
        boolean continuesRun = runSegment.equals(parent.runSegment);
        runLength = continuesRun ? parent.runLength + 1 : 1;
        runPrefix = continuesRun ? parent.runPrefix : parent.ref.path();
        String path = runPrefix + "/" + (runLength > RUN ? runSegment + "{" + runLength + "}"
                : String.join("/", Collections.nCopies(runLength, runSegment)));
        ref = new NodeRef(serial, path, task.id());
    }

    /** Runs of equal step names up to this length are written out, so ordinary paths read as before. */
    static final int RUN = 8;
    private String runPrefix;
    private String runSegment;
    private int runLength;

    private String pathStep() {
        if (repair != null) return repair.label();
        return stepName == null ? task.id() : stepName;
    }

    /**
     * A stable path for reports: the goal's task id, then step names, e.g. {@code Transport/navigate/walkthrough};
     * a repair step's name is its {@link RepairStep#label()}.
     */
    public String path() {
        return ref().path();
    }

    public int depth() {
        int d = 0;
        for (Node n = parent; n != null; n = n.parent) d++;
        return d;
    }

    // ---------------------------------------------------------------- snapshot (EngineState)

    /** The view its conditions see after an occurrence with modified inputs, or null (for a snapshot). */
    Object conditionView() { return conditionView; }

    /** This node's facts as data; {@code self} and {@code view} index the JavaScript values the caller keeps. */
    EngineState.NodeState exportState(String stepRecipe, int self, int view) {
        Map<Condition.Kind, Truth> conditions = new EnumMap<>(Condition.Kind.class);
        conditions.putAll(evaluated);
        List<EngineState.Applicability> applied = new ArrayList<>();
        applicability.forEach((r, t) -> applied.add(new EngineState.Applicability(r.id(), t)));
        List<EngineState.DecompositionState> past = new ArrayList<>();
        for (Decomposition<Node> d : history) past.add(exportDecomposition(d));
        return new EngineState.NodeState(serial, task.ref(), parent == null ? -1 : parent.serial, stepRecipe, stepName,
                optional, repair, self, view, occurred, verdict, complete, superseded, retried, passed, inapplicable,
                beforeFired, accepted, authorized, failedAttempts, resumedByRepair,
                decomposition == null ? null : exportDecomposition(decomposition), past,
                triedRecipes.stream().map(Recipe::id).sorted().toList(), List.copyOf(setUpward),
                predecessors.stream().map(Node::serial).toList(), chained, firstCopy == null ? -1 : firstCopy.serial,
                conditions, applied);
    }

    private static EngineState.DecompositionState exportDecomposition(Decomposition<Node> d) {
        Map<String, Integer> steps = new LinkedHashMap<>();
        d.stepMap().forEach((name, n) -> steps.put(name, n.serial));
        return new EngineState.DecompositionState(d.recipe() == null ? null : d.recipe().id(),
                d.children().stream().map(Node::serial).toList(), steps);
    }

    /**
     * Takes the facts of a snapshot (the node was made with its task, parent, step and {@code $this}); every node
     * of the snapshot exists already, so that {@code nodes} finds decompositions' children and predecessors.
     */
    void importState(EngineState.NodeState s, java.util.function.IntFunction<Node> nodes,
                     java.util.function.Function<String, Recipe> recipes, Object view) {
        occurred = s.occurred();
        verdict = s.verdict();
        complete = s.complete();
        superseded = s.superseded();
        retried = s.retried();
        passed = s.passed();
        inapplicable = s.inapplicable();
        beforeFired = s.beforeFired();
        accepted = s.accepted();
        authorized = s.authorized();
        failedAttempts = s.failedAttempts();
        resumedByRepair = s.resumedByRepair();
        decomposition = s.decomposition() == null ? null : importDecomposition(s.decomposition(), nodes, recipes);
        for (EngineState.DecompositionState d : s.history()) history.add(importDecomposition(d, nodes, recipes));
        for (String id : s.triedRecipes()) triedRecipes.add(recipes.apply(id));
        setUpward.addAll(s.setUpward());
        for (int p : s.predecessors()) predecessors.add(nodes.apply(p));
        chained = s.chained();
        firstCopy = s.firstCopy() < 0 ? null : nodes.apply(s.firstCopy());
        conditionView = view;
        evaluated.putAll(s.evaluated());
        for (EngineState.Applicability a : s.applicability()) applicability.put(recipes.apply(a.recipe()), a.value());
    }

    private static Decomposition<Node> importDecomposition(EngineState.DecompositionState s,
            java.util.function.IntFunction<Node> nodes, java.util.function.Function<String, Recipe> recipes) {
        Decomposition<Node> d = new Decomposition<>(s.recipe() == null ? null : recipes.apply(s.recipe()));
        for (int c : s.children()) d.add(null, nodes.apply(c));
        s.steps().forEach((name, c) -> d.restoreStep(name, nodes.apply(c)));
        return d;
    }

    @Override
    public String toString() {
        return path() + "[" + status().label() + "]";
    }
}
