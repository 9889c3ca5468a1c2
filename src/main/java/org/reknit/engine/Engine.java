package org.reknit.engine;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import org.reknit.model.Condition;
import org.reknit.model.ModelSet;
import org.reknit.model.Recipe;
import org.reknit.model.Script;
import org.reknit.model.SourceLocation;
import org.reknit.model.Slot;
import org.reknit.model.Step;
import org.reknit.model.TaskClass;
import org.reknit.model.TaskModel;
import org.reknit.model.TaskRef;
import org.reknit.script.RunBudgetSpent;
import org.reknit.script.ScriptFailure;
import org.reknit.script.ScriptRuntime;
import org.reknit.script.Truth;
import org.reknit.trace.EventStream;

/**
 * The reactive engine: executes a goal autonomously with CETask's semantics, one action per {@link #step()},
 * and says exactly when and why it can go no further ({@link Breakdown}). The tree can be changed between
 * steps through {@link TreeSurgery}, which is how repairs are spliced in.
 */
public final class Engine {
    private static final TaskClass AGENDA_TASK = new TaskClass(new TaskRef("urn:reknit:agenda", "(agenda)"),
            List.of(), List.of(), null, null, List.of(), List.of(), List.of(), Map.of(), SourceLocation.UNKNOWN);

    /** The models and what is derived from them; a dialogue may load more models ({@link #addModels}). */
    private ModelSet models;
    private final ScriptRuntime runtime;
    private final EventStream events;
    private final EngineOptions options;
    private ConditionEvaluator conditions;
    private final BindingPropagator bindings;
    /** Per node, made when a script mentions $plan; kept when models are added, since nodes are. */
    private final PlanStandIn plans;
    private Occurrences occurrences;
    private ModelProperties properties;
    private RecipeChooser recipes;
    /** A breakdown found while the host drove the engine ({@link #done}); the next step reports it. */
    private Breakdown pending;
    private EngineHooks hooks = EngineHooks.NONE;
    private final Node agenda;
    private final Epoch epoch = new Epoch();
    private Node goal;
    private int serials;
    /** Every node made, at the index of its serial (the agenda at 0): what {@link #node(int)} looks up. */
    private final List<Node> byId = new ArrayList<>();
    private int primitivesRun;
    private int steps;
    private final List<Node> executed = new ArrayList<>();
    /** The node the current step is at, to say where a script failure that escapes it happened. */
    private Node at;

    public Engine(ModelSet models, ScriptRuntime runtime, EventStream events, EngineOptions options) {
        this.runtime = runtime;
        this.events = events;
        this.options = options;
        this.bindings = new BindingPropagator(runtime, events);
        this.plans = new PlanStandIn(runtime);
        useModels(models);
        this.agenda = new Node(serials++, AGENDA_TASK, null, null, null, runtime.newObject(), false, null, epoch);
        byId.add(agenda);
        this.agenda.decompose(new Decomposition<>(null));
    }

    public ModelSet models() { return models; }

    private void useModels(ModelSet models) {
        this.models = models;
        this.properties = new ModelProperties(models);
        this.conditions = new ConditionEvaluator(runtime, events, properties, plans);
        this.recipes = new RecipeChooser(conditions, properties);
        this.occurrences = new Occurrences(runtime, events, conditions, bindings, new GroundingScripts(models, options), plans);
    }

    /**
     * More models join the running ones, the tree kept (CETask's {@code load} in a session): {@code larger}
     * must hold the current models first, the same objects, then the new ones (or be a prefix of them, to take
     * back models whose init script failed). Returns the init scripts of the new models, which the caller runs.
     *
     * @throws IllegalArgumentException if one model set does not start with the other
     */
    public List<Script> addModels(ModelSet larger) {
        List<TaskModel> now = models.models();
        List<TaskModel> next = larger.models();
        for (int i = 0; i < Math.min(now.size(), next.size()); i++) {
            if (next.get(i) != now.get(i)) throw new IllegalArgumentException("the larger model set must start with the current models");
        }
        List<Script> before = initScripts();
        forgetResume();
        useModels(larger);
        epoch.bump();
        if (!agenda.decomposition().children().isEmpty()) precompileScripts();
        List<Script> added = new ArrayList<>(initScripts());
        added.removeAll(before);
        return added;
    }

    public ScriptRuntime runtime() { return runtime; }

    public EventStream events() { return events; }

    public EngineOptions options() { return options; }

    public void setHooks(EngineHooks hooks) { this.hooks = hooks == null ? EngineHooks.NONE : hooks; }

    /**
     * Runs every model's init scripts, in load order, in the global scope. With Disco's built-in model loaded,
     * its init script (which needs Disco's Java classes) is replaced by {@link DiscoBuiltins#PRELUDE}.
     * A failing init script throws its {@link ScriptFailure}: CETask refuses to load such a model.
     */
    public void runInitScripts() {
        for (Script s : initScripts()) runtime.runGlobal(s.text(), s.location() + ": init script");
    }

    /** The init scripts {@link #runInitScripts()} runs, in order; a host that runs them itself should use these. */
    public List<Script> initScripts() {
        List<Script> out = new ArrayList<>();
        if (DiscoBuiltins.loaded(models)) {
            out.add(new Script(DiscoBuiltins.PRELUDE, true, List.of(), List.of(), null, null, null,
                    new SourceLocation("reknit:disco-builtins", 1, 1)));
        }
        for (TaskModel m : models.models()) {
            if (DiscoBuiltins.isDisco(m)) continue;
            out.addAll(m.initScripts());
        }
        return out;
    }

    /** Makes {@code task} the goal; {@code inputs} are JS values for its slots. */
    public Node start(TaskClass task, Map<String, Object> inputs) {
        if (goal != null) throw new IllegalStateException("the engine already has a goal");
        precompileScripts();
        goal = newNode(task, agenda, null, null, false);
        for (Map.Entry<String, Object> e : inputs.entrySet()) runtime.put(goal.self(), e.getKey(), e.getValue());
        agenda.decomposition().add(null, goal);
        return goal;
    }

    public Node goal() { return goal; }

    /** The model's conditions and grounding scripts in one batch: one parse instead of thousands (ScriptRuntime#precompile). */
    private void precompileScripts() {
        List<org.reknit.script.ScriptRequest> requests = new ArrayList<>();
        for (TaskClass t : models.tasks()) {
            for (org.reknit.model.Condition c : java.util.Arrays.asList(t.precondition(), t.postcondition())) {
                if (c != null && c.hasScript()) requests.add(ConditionEvaluator.request(t, c));
            }
            for (org.reknit.model.Recipe r : models.recipesFor(t.ref())) {
                if (r.applicable() != null && r.applicable().hasScript()) requests.add(ConditionEvaluator.request(t, r.applicable()));
            }
            requests.addAll(occurrences.requests(t));
        }
        runtime.precompile(requests);
    }

    /** The hidden root above the goal; repair plans for the goal's own precondition are spliced under it. */
    Node agenda() { return agenda; }

    /** Primitives in the order they ran, repair steps included. */
    public List<Node> executed() { return List.copyOf(executed); }

    public int primitivesRun() { return primitivesRun; }

    /** The node an event's {@link NodeRef#id()} names, or null if this engine made no such node. */
    public Node node(int id) {
        return id >= 0 && id < byId.size() ? byId.get(id) : null;
    }

    /** How many conditions ran as JavaScript so far (the benchmark divides time by it). */
    public int conditionsEvaluated() { return conditions.evaluations(); }

    public TreeSurgery surgery() { return new TreeSurgery(new Editing()); }

    /** What {@link TreeSurgery} may do to this engine's tree (so that it does not depend on the engine). */
    private final class Editing implements LiveTree {
        @Override
        public Node newRepairNode(TaskClass task, Node parent, RepairStep repair) {
            return newNode(task, parent, null, null, false, repair);
        }

        @Override
        public void expand(Node n, Recipe recipe) {
            applyRecipe(n, recipe);
        }

        @Override
        public void treeChanged() {
            epoch.bump();
        }

        @Override
        public void emit(org.reknit.trace.TraceEvent e) {
            events.emit(e);
        }

        @Override
        public ScriptRuntime runtime() {
            return runtime;
        }
    }

    // ---------------------------------------------------------------- stepping

    /**
     * Does the next thing: runs one primitive, or makes one change to the tree, or says why it cannot. A
     * {@link ScriptFailure} that escapes (the engine could not read or write a script value: a getter that
     * throws or loops, a frozen {@code $this}) names the task the engine was at. While one thread is in a step,
     * another's {@code step()} is refused at once ({@link ScriptRuntime#enter}) and changes nothing.
     */
    public StepResult step() {
        // One claim of the runtime per step: a second thread is refused here, before the step touches the tree.
        boolean entered = runtime.enter();
        try {
            return stepInside();
        } finally {
            runtime.leave(entered);
        }
    }

    private StepResult stepInside() {
        at = null;
        try {
            return advance();
        } catch (ScriptFailure f) {
            forgetResume();
            throw at == null ? f : f.at(at.taskId() + " (" + at.task().location() + ", node " + at.path() + ")");
        } catch (RunBudgetSpent | IllegalStateException e) {
            // The run's budget, a closed runtime, a goal missing: the host's to handle.
            forgetResume();
            throw e;
        } catch (RuntimeException e) {
            return fault(e);
        }
    }

    /**
     * Nothing a model does may end a run as a defect (exit 3): any other error that escaped the step (the
     * script runtime refusing a value, a host hook) fails the task being worked on, reported as a script
     * error, and is judged like any failure (a retry, else a breakdown).
     */
    private StepResult fault(RuntimeException e) {
        forgetResume();
        Node n = at != null ? at : goal;
        String message = e.getMessage() == null ? e.getClass().getSimpleName() : e.getMessage();
        events.emit(new EngineEvents.ScriptError(n.ref(), "the step working on " + n.taskId(), message));
        if (!n.isFinished()) fail(n, "an error stopped the step: " + message);
        Found f = afterFailure(n, BreakdownKind.POSTCONDITION);
        if (f instanceof Found.Stuck s) return brokeDown(s.breakdown());
        return new StepResult.Progressed("retried after an error in " + n.path());
    }

    private StepResult advance() {
        if (goal == null) throw new IllegalStateException("no goal: call start() first");
        if (pending != null) {
            Breakdown b = pending;
            pending = null;
            return brokeDown(b);
        }
        if (goal.isFinished()) return new StepResult.Finished(goal.status().isDone());
        if (++steps > options.maxSteps()) return new StepResult.StepLimit(options.maxSteps());
        Found found = visitAgenda();
        if (found instanceof Found.Execute ex) return execute(ex.node());
        if (found instanceof Found.Progress p) return goal.isFinished()
                ? new StepResult.Finished(goal.status().isDone()) : new StepResult.Progressed(p.what());
        if (found instanceof Found.Stuck s) {
            Breakdown b = s.breakdown();
            return brokeDown(b);
        }
        if (found instanceof Found.Ask a) {
            events.emit(new EngineEvents.Waiting(a.node().ref(), a.question()));
            return new StepResult.Waiting(a.node(), a.question());
        }
        if (found instanceof Found.Wait w) {
            events.emit(new EngineEvents.Waiting(w.node().ref(), w.reason()));
            return new StepResult.Waiting(w.node(), w.reason());
        }
        if (goal.isFinished()) return new StepResult.Finished(goal.status().isDone());
        events.emit(new EngineEvents.Waiting(goal.ref(), "nothing can be done"));
        return new StepResult.Waiting(goal, "nothing can be done");
    }

    /**
     * Steps while the tree makes progress (a primitive ran, the tree changed) and returns the first result
     * that is not progress: a breakdown, a wait, the end of the goal or the step bound.
     */
    public StepResult runUntilStopped() {
        while (true) {
            StepResult r = step();
            if (!(r instanceof StepResult.Executed) && !(r instanceof StepResult.Progressed)) return r;
        }
    }

    private StepResult brokeDown(Breakdown b) {
        events.emit(new EngineEvents.BreakdownDetected(b.kind(), b.node().ref(), b.detail()));
        return new StepResult.BrokeDown(b);
    }

    private sealed interface Found {
        record Execute(Node node) implements Found { }
        record Progress(String what) implements Found { }
        record Stuck(Breakdown breakdown) implements Found { }
        record Wait(Node node, String reason) implements Found { }
        /** A question for the host that stops the walk (an optional step Disco asks about). */
        record Ask(Node node, String question) implements Found { }
        record Nothing() implements Found { }
    }

    private static final Found NOTHING = new Found.Nothing();

    /** The goal, and any repair steps spliced before it (for a plan to the goal's own precondition). */
    private Found visitAgenda() {
        for (Node c : agenda.children()) {
            if (c.isFinished() || c.isBlocked()) continue;
            return walk(c);
        }
        return NOTHING;
    }

    /**
     * A node whose children the walk is visiting: the next child to look at, the current one, and the first
     * breakdown and wait found among the children so far. {@code passes} says the walk would come down
     * through it the same way next time (see {@link #remember}).
     */
    private static final class Frame {
        final Node node;
        int next;
        int current = -1;
        boolean prefix = true;
        boolean passes;
        Found stuck;
        Found wait;

        Frame(Node node, int next) {
            this.node = node;
            this.next = next;
        }
    }

    /** The walk's stack, kept between steps; its first {@link #passing} frames may be taken up again. */
    private final List<Frame> stack = new ArrayList<>();
    private int passing;
    private boolean resumable;
    private int resumeEpoch = -1;

    /**
     * Depth first, left to right from {@code top}: the first thing to do. A stack of frames instead of
     * recursion, so a recursive recipe may grow the tree to any depth.
     */
    private Found walk(Node top) {
        Found r = top == goal && resumeInto() ? null : restart(top);
        while (true) {
            if (r == null) {
                r = nextChild();
                if (r == null) continue;
            }
            if (r instanceof Found.Execute || r instanceof Found.Progress) {
                remember();
                return r;
            }
            if (r instanceof Found.Ask) {
                forgetResume();
                return r;
            }
            if (stack.isEmpty()) {
                // The walk unwound to a wait, a breakdown or nothing: no frame is left to take up.
                forgetResume();
                return r;
            }
            Frame f = stack.get(stack.size() - 1);
            if (r instanceof Found.Stuck && f.stuck == null) f.stuck = r;
            if (r instanceof Found.Wait && f.wait == null) f.wait = r;
            r = null;
        }
    }

    private Found restart(Node top) {
        stack.clear();
        passing = 0;
        return enter(top);
    }

    /** The top frame looks at its next child: enters it (null: a frame was pushed), or gives the frame's verdict. */
    private Found nextChild() {
        int depth = stack.size() - 1;
        Frame f = stack.get(depth);
        Decomposition<Node> d = f.node.decomposition();
        List<Node> children = d.children();
        for (int i = f.next; i < children.size(); i++) {
            Node c = children.get(i);
            if (c.isFinished()) {
                if (f.prefix) d.finishedUpTo(i + 1, epoch);
                continue;
            }
            boolean afterFinished = f.prefix;
            f.prefix = false;
            if (c.isBlocked()) continue;
            if (declined(c)) {
                // Disco asks before an optional step ("Shall we do B?") and the dialogue waits for the answer.
                if (askAboutOptionalSteps) {
                    if (requiredChildrenDone(f.node)) f.node.doneWhileOptionalStepIsAsked();
                    return new Found.Ask(c, "shall we do the optional step " + c.path() + "?");
                }
                continue;
            }
            f.next = i + 1;
            f.current = i;
            f.passes = afterFinished && passesThrough(f.node);
            if (passing > depth) passing = depth;
            if (passing == depth && f.passes) passing = depth + 1;
            return enter(c);
        }
        stack.remove(depth);
        if (passing > depth) passing = depth;
        if (f.stuck != null) return f.stuck;
        if (f.wait != null) return f.wait;
        if (requiredChildrenDone(f.node)) return complete(f.node);
        return NOTHING;
    }

    /**
     * The walk acted. The bottom frames that pass through (started nodes that do nothing of their own at a
     * visit: no sufficient postcondition, no task binding; their current child reached past finished ones
     * only) stay: until something bumps the epoch or the host acts, a walk from the goal would come down the
     * same way, so the next step starts where they end, and a step costs the same at any depth.
     */
    private void remember() {
        resumable = passing > 0 && stack.get(0).node == goal;
        resumeEpoch = epoch.value();
    }

    private static boolean passesThrough(Node n) {
        Condition post = n.task().postcondition();
        return n.decomposition() != null && n.task().bindings().isEmpty() && (post == null || !post.sufficient())
                && (n.decomposition().recipe() == null || n.decomposition().recipe().bindings().isEmpty())
                && n.isStarted() && !n.isFinished();
    }

    /** Takes up the frames that pass through: the top one looks at its current child again. */
    private boolean resumeInto() {
        if (!resumable || resumeEpoch != epoch.value() || passing == 0 || passing > stack.size()) return false;
        stack.subList(passing, stack.size()).clear();
        Frame top = stack.get(passing - 1);
        top.next = top.current;
        top.prefix = true;
        passing--;
        return true;
    }

    /** The host changed the tree or its verdicts: the next walk starts from the goal. */
    private void forgetResume() {
        resumable = false;
    }

    /** What a visit does at {@code n} itself; null when it goes on to n's children (a frame was pushed). */
    private Found enter(Node n) {
        at = n;
        boolean started = n.isStarted();
        if (!started && n.firstCopy() != null) inheritFromFirstCopy(n);
        bindings.applyTaskBindings(n);
        if (!started && n.firstVisit()) hooks.before(n);
        // A sufficient postcondition that holds makes a plan not live, started or not (§1.4, DEF's FF).
        Condition post = n.task().postcondition();
        if (post != null && post.sufficient() && conditions.evaluate(n, post, null) == Truth.TRUE) {
            n.complete();
            n.judge(Verdict.SUCCESS);
            n.passOpenDescendants();
            finished(n, "its sufficient postcondition already holds");
            return new Found.Progress("fortuitous success of " + n.path());
        }
        // The precondition is only checked before the start (§1.3).
        if (!started && conditions.evaluate(n, n.task().precondition(), null) == Truth.FALSE) {
            return new Found.Stuck(new Breakdown(BreakdownKind.PRECONDITION, n,
                    "the precondition of " + n.taskId() + " is false"));
        }
        if (n.decomposition() == null) {
            List<Recipe> recipes = models.recipesFor(n.task().ref());
            if (recipes.isEmpty()) {
                String procedural = properties.of(n.task()).decomposition();
                if (procedural != null) {
                    String failure = proceduralDecomposition(n, procedural);
                    if (failure == null) return new Found.Progress("decomposed " + n.path() + " by its @decomposition script");
                    return new Found.Wait(n, n.taskId() + " is decomposed by the @decomposition script '" + procedural
                            + "', which " + failure + "; Reknit emulates only $plan.add(new edu.wpi.cetask.Plan("
                            + "$disco.getTaskClass(id).newInstance())) with Disco.xml loaded");
                }
                if (properties.of(n.task()).notPrimitive()) {
                    return new Found.Wait(n, n.taskId() + " is not primitive (@primitive=false) but has no recipe");
                }
                return primitive(n);
            }
            return decompose(n, recipes);
        }
        // CETask propagates bindings when a plan is found live: a default whose slot was removed comes back (Default2).
        if (!n.isFinished() && n.decomposition().recipe() != null) bindings.propagate(n, false);
        stack.add(new Frame(n, n.decomposition().finishedPrefix(epoch)));
        return null;
    }

    /**
     * Runs a {@code @decomposition} script (§1.7) with a {@code $plan} stand-in that records the plans it adds
     * ({@code new edu.wpi.cetask.Plan(task)} and {@code $disco.getTaskClass(id).newInstance()} come from
     * {@link DiscoBuiltins#PRELUDE}); when it returns true and added some, they become the node's steps, in
     * order. Returns null when it did, else what went wrong.
     */
    private String proceduralDecomposition(Node n, String script) {
        if (!DiscoBuiltins.loaded(models)) return "needs Disco's plan API (Disco.xml is not loaded)";
        List<String> added = new ArrayList<>();
        try {
            Object plan = runtime.evalGlobal("(function () { var added = []; return { added: added,"
                    + " add: function (p) { added.push(String(p && p.goal && p.goal.taskId)); } }; })()", "$plan of " + n.taskId());
            Object result = runtime.call(runtime.compile(script, org.reknit.script.ScriptMode.EXPRESSION,
                    List.of("$plan", "$this"), n.task().location() + ": @decomposition of " + n.taskId()), plan, n.self());
            if (!Boolean.TRUE.equals(runtime.toJava(result))) return "did not return true";
            Object list = runtime.get(plan, "added");
            for (String key : runtime.keys(list)) added.add(String.valueOf(runtime.toJava(runtime.get(list, key))));
        } catch (ScriptFailure f) {
            events.emit(new EngineEvents.ScriptError(n.ref(), "@decomposition of " + n.taskId(), f.getMessage()));
            return "failed: " + f.getMessage();
        }
        if (added.isEmpty()) return "added no step";
        List<TaskClass> tasks = new ArrayList<>();
        for (String id : added) {
            TaskClass t = models.findById(id);
            if (t == null) return "added the unknown task " + id;
            tasks.add(t);
        }
        Decomposition<Node> d = new Decomposition<>(null);
        n.decompose(d);
        for (TaskClass t : tasks) d.add(null, newNode(t, n, t.id(), null, false));
        events.emit(new EngineEvents.Decomposed(n.ref(), "@decomposition"));
        return null;
    }

    /** §1.6: bindings reach only the first copy of a repeated step; later copies receive its input values. */
    private void inheritFromFirstCopy(Node n) {
        Object from = n.firstCopy().self();
        for (String slot : inheritedSlots(n.task())) {
            Object v = runtime.get(from, slot);
            if (!runtime.isUndefined(v) && runtime.isUndefined(runtime.get(n.self(), slot))) runtime.put(n.self(), slot, v);
        }
    }

    private static List<String> inheritedSlots(TaskClass task) {
        List<String> out = new ArrayList<>();
        for (Slot s : task.inputs()) out.add(s.name());
        out.add("external");
        return out;
    }

    private Found primitive(Node n) {
        Object external = runtime.get(n.self(), "external");
        if (runtime.isUndefined(external) ? false : Boolean.TRUE.equals(runtime.toJava(external))) {
            return new Found.Wait(n, n.taskId() + " is for the user to do (external = true)");
        }
        if (Boolean.FALSE.equals(properties.of(n.task()).authorized()) && !n.isAuthorized()) {
            return new Found.Wait(n, n.taskId() + " is not authorized for the system (@authorized=false)");
        }
        if (guide && !occurrences.grounded(n.task())) {
            return new Found.Wait(n, n.taskId() + " has no grounding script: the user's to do (CETask's Guide: \"Please execute "
                    + n.taskId() + ".\")");
        }
        for (Slot s : n.task().inputs()) {
            if (optionalSlot(n.task(), s.name())) continue;
            if (runtime.isUndefined(runtime.get(n.self(), s.name()))) {
                return new Found.Wait(n, n.taskId() + " needs its input '" + s.name() + "'");
            }
        }
        return new Found.Execute(n);
    }

    private boolean optionalSlot(TaskClass task, String slot) {
        return properties.of(task).optionalSlots().contains(slot);
    }

    private Found decompose(Node n, List<Recipe> recipes) {
        RecipeChooser.Choice choice = this.recipes.choose(n, recipes);
        Recipe chosen = choice.recipe();
        if (chosen == null) {
            if (!choice.anyUntried()) {
                fail(n, "every recipe of " + n.taskId() + " was tried and failed");
                return afterFailure(n, BreakdownKind.POSTCONDITION);
            }
            if (choice.onlyUnauthorized()) {
                return new Found.Wait(n, "the recipes of " + n.taskId() + " left are not authorized (@authorized=false)");
            }
            n.inapplicable(true);
            return new Found.Stuck(new Breakdown(BreakdownKind.APPLICABILITY, n,
                    "no recipe of " + n.taskId() + " is applicable"));
        }
        n.inapplicable(false);
        applyRecipe(n, chosen);
        return new Found.Progress("decomposed " + n.path() + " by " + chosen.id());
    }

    private void applyRecipe(Node n, Recipe recipe) {
        Decomposition<Node> d = new Decomposition<>(recipe);
        n.decompose(d);
        List<Node> previous = new ArrayList<>();
        java.util.Map<String, List<Node>> copies = new java.util.HashMap<>();
        for (Step step : recipe.steps()) {
            TaskClass task = step.task() == null ? null : models.task(step.task());
            if (task == null) task = placeholder(step);
            int max = step.maxOccurs() == Step.UNBOUNDED ? options.unboundedOccurs() : Math.max(1, step.maxOccurs());
            max = Math.max(max, step.minOccurs());
            List<Node> mine = new ArrayList<>();
            for (int i = 0; i < max; i++) {
                String name = i == 0 ? step.name() : step.name() + "$" + i;
                Node child = newNode(task, n, name, step, i >= step.minOccurs());
                if (i > 0) child.copyOf(mine.get(0));
                if (recipe.ordered()) child.chainAfter(previous);
                else if (i > 0) child.addPredecessor(mine.get(i - 1));
                d.add(name, child);
                mine.add(child);
                previous.add(child);
            }
            copies.put(step.name(), mine);
        }
        if (!recipe.ordered()) {
            for (Step step : recipe.steps()) {
                Node first = copies.get(step.name()).get(0);
                for (String req : step.requires()) {
                    List<Node> required = copies.get(req);
                    if (required != null) first.addPredecessors(required);
                }
            }
        }
        if (events.hasListeners()) events.emit(new EngineEvents.Decomposed(n.ref(), recipe.id()));
        String conflict = bindings.propagate(n);
        if (conflict != null) {
            n.undoDecomposition();
            events.emit(new EngineEvents.BindingConflict(n.ref(), recipe.id(), "recipe not applied: " + conflict));
        }
    }

    private TaskClass placeholder(Step step) {
        // A step without a task (extension namespace) matches any task; autonomously it can only occur.
        return new TaskClass(new TaskRef("urn:reknit:any", "(any)"), List.of(), List.of(), null, null, List.of(),
                List.of(), List.of(), Map.of(), step.location());
    }

    /**
     * An optional step nobody started, which the autonomous agent declines (Disco asks first). CETask's
     * Plan.isOptional: a step whose precondition is true is not optional any more, so it is done.
     */
    private boolean declined(Node c) {
        if (!c.isOptionalStep() || c.isAccepted() || c.isStarted()) return false;
        return conditions.evaluate(c, c.task().precondition(), null) != Truth.TRUE;
    }

    private static boolean requiredChildrenDone(Node n) {
        for (Node c : n.children()) {
            NodeStatus s = c.status();
            if (s.isDone() || s == NodeStatus.PASSED || s == NodeStatus.SUPERSEDED || s == NodeStatus.RETRIED) continue;
            if (c.isOptionalStep() && !c.isAccepted() && !c.isStarted()
                    && c.evaluated(Condition.Kind.PRECONDITION) != Truth.TRUE) continue;
            return false;
        }
        return true;
    }

    /** A decomposed node whose required steps are done: its postcondition gives the verdict. */
    private Found complete(Node n) {
        n.complete();
        for (Node c : n.children()) {
            if (c.isOptionalStep() && !c.isStarted() && !c.isFinished()) c.pass();
        }
        Truth post = conditions.evaluate(n, n.task().postcondition(), null);
        if (post == Truth.FALSE) {
            n.judge(Verdict.FAILURE);
            finished(n, "its postcondition is false");
            return afterFailure(n, BreakdownKind.POSTCONDITION);
        }
        if (post == Truth.TRUE && (!cetaskSuccess || n.task().postcondition().sufficient())) n.judge(Verdict.SUCCESS);
        if (n.parent() != null) bindings.propagate(n.parent());
        finished(n, null);
        hooks.after(n);
        return new Found.Progress("completed " + n.path());
    }

    private StepResult execute(Node n) {
        at = n;
        if (hooks.beforePrimitive(primitivesRun + 1, n)) {
            if (conditions.evaluate(n, n.task().precondition(), null) == Truth.FALSE) {
                Breakdown b = new Breakdown(BreakdownKind.PRECONDITION, n, "the precondition of " + n.taskId() + " is false");
                return brokeDown(b);
            }
        }
        // An optional input nobody gave is null when the task runs, as Disco's "I don't want to specify" leaves it.
        for (Slot in : n.task().inputs()) {
            if (optionalSlot(n.task(), in.name()) && runtime.isUndefined(runtime.get(n.self(), in.name()))) {
                runtime.put(n.self(), in.name(), runtime.fromJava(null));
            }
        }
        Occurrences.Ran ran = occurrences.ground(n);
        String scriptFailure = ran.failure();
        occurrences.occur(n);
        primitivesRun++;
        executed.add(n);
        if (events.hasListeners()) events.emit(new EngineEvents.Executed(n.ref(), primitivesRun, n.isRepairStep(), ran.script()));
        occurrences.judge(n, scriptFailure != null);
        if (n.verdict() == Verdict.FAILURE) {
            finished(n, scriptFailure != null ? "its grounding script failed: " + scriptFailure : "its postcondition is false");
            // A script that failed (the sandbox refused it, it threw, ran out of time) is the cause, not the postcondition.
            Found f = afterFailure(n, BreakdownKind.POSTCONDITION, scriptFailure == null ? null
                    : "the grounding script of " + n.taskId() + " failed: " + scriptFailure);
            if (f instanceof Found.Stuck s) {
                Breakdown b = s.breakdown();
                return brokeDown(b);
            }
            return new StepResult.Executed(n);
        }
        finished(n, null);
        hooks.after(n);
        return new StepResult.Executed(n);
    }

    // ---------------------------------------------------------------- failure and retry

    private void fail(Node n, String reason) {
        n.judge(Verdict.FAILURE);
        finished(n, reason);
    }

    /**
     * Disco's own recovery: the nearest ancestor with an untried recipe that is not inapplicable is retried.
     * Only when there is none is the failure a breakdown (ancestors are failed later, if repair gives up).
     */
    private Found afterFailure(Node failed, BreakdownKind kind) {
        return afterFailure(failed, kind, null);
    }

    /** {@code cause} says why the breakdown happened when it is not that the postcondition is false. */
    private Found afterFailure(Node failed, BreakdownKind kind, String cause) {
        // CETask's Plan.retry: a primitive is retriable only with @retry=true; it is then done again.
        if (failed.decomposition() == null && failed.occurred() && Boolean.TRUE.equals(properties.of(failed.task()).retry())) {
            retryOccurrence(failed);
            return new Found.Progress("retried " + failed.path());
        }
        for (Node a = failed.decomposition() != null ? failed : failed.parent(); a != null && a != agenda; a = a.parent()) {
            if (Boolean.FALSE.equals(properties.of(a.task()).retry())) continue;
            if (a.decomposition() != null && a.decomposition().recipe() != null && hasUntriedRecipe(a)) {
                failBetween(failed, a);
                retry(a);
                return new Found.Progress("retried " + a.path());
            }
        }
        return new Found.Stuck(new Breakdown(kind, failed,
                cause != null ? cause : "the postcondition of " + failed.taskId() + " is false"));
    }

    /**
     * The nodes between a failed step and the ancestor that retries fail with it, as in CETask (GHIJ: "[Achieve H
     * by decomp4] -failed" when J fails and G retries); they then move to that ancestor's history.
     */
    private void failBetween(Node failed, Node retrying) {
        for (Node a = failed; a != retrying; a = a.parent()) {
            if (a.verdict() == Verdict.UNDECIDED) fail(a, "a step failed and " + retrying.path() + " retries another recipe");
        }
    }

    /** The failed occurrence is kept as a count; its outputs, success and when are cleared (CETask's retryCopy). */
    private void retryOccurrence(Node n) {
        epoch.bump();
        forgetResume();
        n.retryOccurrence();
        for (Slot out : n.task().outputs()) runtime.remove(n.self(), out.name());
        runtime.remove(n.self(), "success");
        runtime.remove(n.self(), "when");
        events.emit(new EngineEvents.Retried(n.ref(), null));
    }

    private boolean hasUntriedRecipe(Node a) {
        return recipes.hasUntried(a, models.recipesFor(a.task().ref()));
    }

    private void retry(Node a) {
        epoch.bump();
        Recipe failed = a.decomposition().recipe();
        List<String> setUpward = a.retryAnotherRecipe();
        for (Slot out : a.task().outputs()) runtime.remove(a.self(), out.name());
        for (String in : setUpward) runtime.remove(a.self(), in);
        for (Node up = a.parent(); up != null; up = up.parent()) up.clearFailure();
        events.emit(new EngineEvents.Retried(a.ref(), failed.id()));
    }

    /** Marks the goal and the ancestors of a node that broke down as failed: repair is off or found nothing. */
    public void giveUp(Breakdown b) {
        forgetResume();
        Node n = b.node();
        if (n.verdict() == Verdict.UNDECIDED) n.judge(Verdict.FAILURE);
        for (Node a = n.parent(); a != null && a != agenda; a = a.parent()) {
            if (a.verdict() == Verdict.UNDECIDED) {
                a.judge(Verdict.FAILURE);
                finished(a, "a step broke down and was not repaired");
            }
        }
    }

    private void finished(Node n, String reason) {
        // Every step makes these events: none is built for a stream nobody listens to (a bare engine).
        if (events.hasListeners()) events.emit(new EngineEvents.Finished(n.ref(), n.status(), reason));
    }

    // ---------------------------------------------------------------- the host drives

    /**
     * Someone else (a user in a dialogue) did a task: {@link #report}. Returns the node, or null if no open
     * node of that task could be it.
     */
    public Node done(String taskId, Map<String, Object> slots) {
        return report(taskId, slots) instanceof DoneResult.Explained e ? e.node() : null;
    }

    /**
     * Someone else did a task (CETask's {@code done}): the first open node of that task, depth first, whose
     * slot values do not contradict the reported ones, occurs with them and is judged like any occurrence. A
     * report that no open node can explain (a bound input says 9, the user did it with 6) changes nothing.
     */
    public DoneResult report(String taskId, Map<String, Object> slots) {
        forgetResume();
        Node n = findOpen(goal, taskId, slots);
        if (n == null) {
            String reason = findOpen(goal, taskId, Map.of()) == null ? "no open step of " + taskId + " is waiting"
                    : "every open step of " + taskId + " has a value that contradicts the one reported";
            DoneResult.Unexplained u = new DoneResult.Unexplained(taskId, reason);
            unexplained.add(u);
            events.emit(new EngineEvents.Unexplained(taskId, reason));
            return u;
        }
        for (Map.Entry<String, Object> e : slots.entrySet()) runtime.put(n.self(), e.getKey(), e.getValue());
        // A script that simulates the person's act in the model's world (Task@simulated) runs, as the dialogue's done.
        String failure = Boolean.TRUE.equals(properties.flag(n.task().id() + "@simulated")) ? occurrences.ground(n).failure() : null;
        occurrences.occur(n);
        events.emit(new EngineEvents.DoneByOther(n.ref()));
        occurrences.judge(n, failure != null);
        finished(n, n.verdict() == Verdict.FAILURE ? "its postcondition is false" : null);
        if (n.verdict() == Verdict.FAILURE) {
            if (afterFailure(n, BreakdownKind.POSTCONDITION) instanceof Found.Stuck s) pending = s.breakdown();
        } else {
            hooks.after(n);
        }
        return new DoneResult.Explained(n);
    }

    private final List<DoneResult.Unexplained> unexplained = new ArrayList<>();

    /** The reported occurrences that nothing in the tree explained, in order. */
    public List<DoneResult.Unexplained> unexplained() { return List.copyOf(unexplained); }

    /** A value already in a slot that differs from the reported one: the node cannot be that occurrence. */
    private boolean contradicts(Node n, Map<String, Object> slots) {
        for (Map.Entry<String, Object> e : slots.entrySet()) {
            Object current = runtime.get(n.self(), e.getKey());
            if (runtime.isUndefined(current) || runtime.isUndefined(e.getValue())) continue;
            if (!runtime.identical(current, e.getValue())) return true;
        }
        return false;
    }

    private Node findOpen(Node root, String taskId, Map<String, Object> slots) {
        java.util.ArrayDeque<Node> todo = new java.util.ArrayDeque<>();
        todo.push(root);
        while (!todo.isEmpty()) {
            Node n = todo.pop();
            if (n.isFinished() || n.isBlocked()) continue;
            if (n.taskId().equals(taskId) && n.decomposition() == null && !n.occurred() && !contradicts(n, slots)) return n;
            List<Node> kids = n.children();
            for (int i = kids.size() - 1; i >= 0; i--) todo.push(kids.get(i));
        }
        return null;
    }

    /**
     * The host says yes to an optional step (Disco's "Shall we do X?" answered yes): the agent will do it, and
     * the steps after it wait for it. Returns false if the node is not an optional step that is still open.
     */
    public boolean accept(Node n) {
        if (!n.isOptionalStep() || n.isStarted() || n.isFinished()) return false;
        n.accept();
        epoch.bump();
        forgetResume();
        return true;
    }

    // ---------------------------------------------------------------- a dialogue host drives the tree

    /*
     * CETask's Guide (org.reknit.interaction) keeps several top-level goals, decides itself when to decompose,
     * who does what and when, and asks the engine only for these single operations.
     */

    /** Adds a top-level goal beside the others; the first one is also {@link #goal()}. */
    public Node addTop(TaskClass task, Map<String, Object> inputs) {
        if (agenda.decomposition().children().isEmpty()) precompileScripts();
        Node top = newNode(task, agenda, null, null, false);
        for (Map.Entry<String, Object> e : inputs.entrySet()) runtime.put(top.self(), e.getKey(), e.getValue());
        agenda.decomposition().add(null, top);
        if (goal == null) goal = top;
        return top;
    }

    /** The top-level goals, in the order they were added. */
    public List<Node> tops() { return List.copyOf(agenda.decomposition().children()); }

    /** Forgets every top-level goal (CETask's {@code clear}); the global scope stays. */
    public void clearTops() {
        forgetResume();
        agenda.decompose(new Decomposition<>(null));
        goal = null;
        epoch.bump();
    }

    /** Decomposes {@code n} by {@code recipe}; false when an identity binding contradicts a value in place. */
    public boolean decompose(Node n, Recipe recipe) {
        forgetResume();
        applyRecipe(n, recipe);
        epoch.bump();
        return n.decomposition() != null;
    }

    public Truth precondition(Node n) { return conditions.evaluate(n, n.task().precondition(), null); }

    public Truth postcondition(Node n) { return conditions.evaluate(n, n.task().postcondition(), null); }

    public Truth applicable(Node n, Recipe recipe) { return conditions.evaluate(n, recipe.applicable(), recipe); }

    /** What a visit does before looking at a node: its task-level bindings, and a repeat copy's first-copy values. */
    public void refreshSlots(Node n) {
        if (!n.isStarted() && n.firstCopy() != null) inheritFromFirstCopy(n);
        bindings.applyTaskBindings(n);
    }

    /** Whether the system has a grounding script for {@code task} (the Guide offers only such tasks). */
    public boolean hasGroundingScript(TaskClass task) { return !occurrences.requests(task).isEmpty(); }

    /** Propagates the bindings of {@code n}'s recipe (after a host changed a slot). */
    public void propagateBindings(Node n) {
        forgetResume();
        bindings.propagate(n);
    }

    /**
     * A primitive occurs on a host's word: by the user ({@code external}) or by the system, with its grounding
     * script run first when {@code runScript}; it is then judged as any occurrence. Returns the script's
     * failure message, or null.
     */
    public String occur(Node n, boolean external, boolean runScript) {
        forgetResume();
        runtime.put(n.self(), "external", runtime.fromJava(external));
        String failure = runScript ? occurrences.ground(n).failure() : null;
        occurrences.occur(n);
        if (runScript) {
            primitivesRun++;
            executed.add(n);
            events.emit(new EngineEvents.Executed(n.ref(), primitivesRun, n.isRepairStep(), true));
        } else {
            events.emit(new EngineEvents.DoneByOther(n.ref()));
        }
        occurrences.judge(n, failure != null);
        epoch.bump();
        return failure;
    }

    /** Sets a node's {@code success} (a verdict the host reached: fortuitous success, a failed decomposition). */
    public void setSuccess(Node n, boolean success) {
        forgetResume();
        n.judge(success ? Verdict.SUCCESS : Verdict.FAILURE);
        epoch.bump();
        finished(n, success ? null : "a step failed");
    }

    private boolean askAboutOptionalSteps;
    private boolean guide;

    /**
     * With true, the engine decides who executes a step as CETask's Guide does (§1.8): the system only executes
     * a primitive that has a grounding script; a script-less one is the user's ("Please execute GG."), which
     * the host reports. By default, as Disco's agent, a script-less primitive just occurs.
     */
    public void guideExecutesOnlyScriptedSteps(boolean on) {
        guide = on;
        forgetResume();
    }

    private boolean cetaskSuccess;

    /**
     * With true, a decomposed task whose postcondition is true but not sufficient ends DONE, not SUCCEEDED, as
     * CETask's checkAchieved has it (Sandwich1's "[Prepare a peanut butter and jelly sandwich] -done"), the rule
     * primitives follow anyway. By default the hybrid contract's (§5): a completed task is judged by its postcondition.
     */
    public void successOnlyFromSufficientPostconditions(boolean on) {
        cetaskSuccess = on;
    }

    /**
     * With true, the engine stops at an optional step nobody answered for, as Disco asks "Shall we do X?"
     * ({@link StepResult.Waiting} on that node); {@link #accept} or {@link #reject} answers. By default an
     * autonomous run declines them.
     */
    public void askAboutOptionalSteps(boolean ask) {
        askAboutOptionalSteps = ask;
        forgetResume();
    }

    /**
     * The host says no to an optional step: it is passed, and the steps after it go on. For a copy of a
     * repeated step ("Should we do B again?" "No.") the later copies are passed too.
     */
    public HostAnswer reject(Node n) {
        if (!n.isOptionalStep() || n.isStarted() || n.isFinished()) {
            return new HostAnswer.Refused(n, n.path() + " is not an optional step that is still open");
        }
        n.pass();
        if (n.step() != null && n.parent() != null) {
            boolean after = false;
            for (Node c : n.parent().children()) {
                if (c == n) after = true;
                else if (after && c.step() == n.step() && c.isOptionalStep() && !c.isStarted() && !c.isFinished()) c.pass();
            }
        }
        epoch.bump();
        forgetResume();
        return new HostAnswer.Taken(n);
    }

    /**
     * The host lets the system do a task the model does not authorize ({@code @authorized=false}): Disco's
     * "You should execute X." Refused for a finished node.
     */
    public HostAnswer authorize(Node n) {
        if (n.isFinished()) return new HostAnswer.Refused(n, n.path() + " is finished");
        n.authorize();
        forgetResume();
        return new HostAnswer.Taken(n);
    }

    /**
     * The host chooses how a task is done (Disco's "by duration"): the recipe of that id is applied to the
     * node, which must not be decomposed yet; refused when no recipe of the task has that id, it was tried
     * already, or its applicability is false.
     */
    public HostAnswer chooseRecipe(Node n, String recipeId) {
        if (n.isFinished() || n.decomposition() != null) return new HostAnswer.Refused(n, n.path() + " is already decomposed or finished");
        for (Recipe r : models.recipesFor(n.task().ref())) {
            if (!r.id().equals(recipeId)) continue;
            if (n.hasTried(r)) return new HostAnswer.Refused(n, recipeId + " was tried already for " + n.path());
            if (conditions.evaluate(n, r.applicable(), r) == Truth.FALSE) {
                return new HostAnswer.Refused(n, recipeId + " is not applicable to " + n.path());
            }
            forgetResume();
            applyRecipe(n, r);
            return n.decomposition() != null ? new HostAnswer.Taken(n)
                    : new HostAnswer.Refused(n, recipeId + " contradicts a binding of " + n.path());
        }
        return new HostAnswer.Refused(n, n.taskId() + " has no recipe " + recipeId);
    }

    // ---------------------------------------------------------------- snapshot

    /**
     * The engine's state as data (a session's snapshot): every node and the counters. Each node's {@code $this}
     * and condition view are appended to {@code values}, which the caller keeps with the JavaScript world, and
     * named by their index there.
     *
     * @param values receives the JavaScript values the state refers to
     * @return the state
     */
    public EngineState exportState(List<Object> values) {
        List<EngineState.NodeState> nodes = new ArrayList<>(byId.size());
        for (Node n : byId) {
            values.add(n.self());
            int self = values.size() - 1;
            int view = -1;
            if (n.conditionView() != null) {
                values.add(n.conditionView());
                view = values.size() - 1;
            }
            nodes.add(n.exportState(stepRecipe(n), self, view));
        }
        EngineState.Pending p = pending == null ? null
                : new EngineState.Pending(pending.kind(), pending.node().serial(), pending.detail());
        return new EngineState(steps, primitivesRun, executed.stream().map(Node::serial).toList(),
                goal == null ? -1 : goal.serial(), guide, askAboutOptionalSteps, p,
                unexplained.stream().map(u -> new EngineState.Unexplained(u.task(), u.reason())).toList(), nodes);
    }

    /**
     * How a refusal names each value {@link #exportState} appended, in its order: {@code $this of Transport/navigate},
     * {@code the condition view of ...}.
     *
     * @param state what {@link #exportState} returned
     * @return one label per value
     */
    public List<String> valueLabels(EngineState state) {
        List<String> labels = new ArrayList<>();
        for (EngineState.NodeState n : state.nodes()) {
            String where = n.serial() == 0 ? "the agenda" : node(n.serial()).path();
            labels.add("$this of " + where);
            if (n.view() >= 0) labels.add("the condition view of " + where);
        }
        return labels;
    }

    /** The id of the recipe whose step {@code n} is, or null (the goal, a repair step, a script's step). */
    private String stepRecipe(Node n) {
        if (n.step() == null || n.parent() == null) return null;
        for (Recipe r : models.recipesFor(n.parent().task().ref())) {
            for (Step s : r.steps()) if (s == n.step()) return r.id();
        }
        throw new IllegalStateException(n.path() + ": its step belongs to no recipe of " + n.parent().taskId());
    }

    /**
     * Takes the state {@link #exportState} gave, into this engine, which must be new (no goal): the same models,
     * and the JavaScript values restored with the world, in the order {@code exportState} appended them. Nothing
     * runs: no script, no hook; the next {@link #step()} goes on where the exported engine would have.
     *
     * @param state  what {@link #exportState} returned
     * @param values the JavaScript values it refers to, restored
     * @throws IllegalArgumentException when the state names a task, recipe or step the models do not have
     */
    public void importState(EngineState state, List<Object> values) {
        if (goal != null || byId.size() != 1) throw new IllegalStateException("the engine has started already");
        if (state.nodes().isEmpty() || state.nodes().get(0).serial() != 0) {
            throw new IllegalArgumentException("the state has no agenda");
        }
        precompileScripts();
        for (EngineState.NodeState s : state.nodes().subList(1, state.nodes().size())) {
            if (s.serial() != byId.size() || s.parent() < 0 || s.parent() >= byId.size()) {
                throw new IllegalArgumentException("node " + s.serial() + " is out of order");
            }
            Node parent = byId.get(s.parent());
            Step step = stepOf(parent, s);
            TaskClass task = s.task().modelUri().equals("urn:reknit:any") && step != null ? placeholder(step) : models.task(s.task());
            if (task == null) throw new IllegalArgumentException("the models have no task " + s.task().qualified());
            byId.add(new Node(s.serial(), task, parent, s.stepName(), step, values.get(s.self()), s.optional(), s.repair(), epoch));
        }
        for (EngineState.NodeState s : state.nodes()) {
            Node n = byId.get(s.serial());
            java.util.function.Function<String, Recipe> recipes = id -> recipe(n.task(), id);
            if (s.serial() == 0) {
                // The agenda's task is not in the models; its decomposition lists the top-level goals.
                n.importState(s, byId::get, id -> { throw new IllegalArgumentException("the agenda has no recipes"); },
                        null);
                continue;
            }
            n.importState(s, byId::get, recipes, s.view() < 0 ? null : values.get(s.view()));
        }
        serials = byId.size();
        steps = state.steps();
        primitivesRun = state.primitivesRun();
        for (int serial : state.executed()) executed.add(byId.get(serial));
        goal = state.goal() < 0 ? null : byId.get(state.goal());
        guide = state.guide();
        askAboutOptionalSteps = state.askAboutOptionalSteps();
        pending = state.pending() == null ? null
                : new Breakdown(state.pending().kind(), byId.get(state.pending().node()), state.pending().detail());
        for (EngineState.Unexplained u : state.unexplained()) unexplained.add(new DoneResult.Unexplained(u.task(), u.reason()));
        epoch.bump();
        forgetResume();
    }

    private Step stepOf(Node parent, EngineState.NodeState s) {
        if (s.stepRecipe() == null) return null;
        Recipe r = recipe(parent.task(), s.stepRecipe());
        String name = s.stepName() == null ? "" : s.stepName();
        int copy = name.indexOf('$');
        String stepName = copy < 0 ? name : name.substring(0, copy);
        for (Step step : r.steps()) if (step.name().equals(stepName)) return step;
        throw new IllegalArgumentException("the recipe " + r.id() + " has no step " + stepName);
    }

    private Recipe recipe(TaskClass task, String id) {
        for (Recipe r : models.recipesFor(task.ref())) if (r.id().equals(id)) return r;
        throw new IllegalArgumentException("the models have no recipe " + id + " for " + task.id());
    }

    // ---------------------------------------------------------------- nodes

    private Node newNode(TaskClass task, Node parent, String stepName, Step step, boolean optional) {
        return newNode(task, parent, stepName, step, optional, null);
    }

    private Node newNode(TaskClass task, Node parent, String stepName, Step step, boolean optional, RepairStep repair) {
        Node n = new Node(serials++, task, parent, stepName, step, runtime.newObject(), optional, repair, epoch);
        byId.add(n);
        return n;
    }

}
