package org.reknit.interaction;

import java.io.OutputStream;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.reknit.engine.Engine;
import org.reknit.engine.EngineOptions;
import org.reknit.engine.Node;
import org.reknit.model.ModelSet;
import org.reknit.model.Recipe;
import org.reknit.model.Script;
import org.reknit.model.TaskClass;
import org.reknit.model.load.LoadResult;
import org.reknit.model.load.ModelDigest;
import org.reknit.script.GraalScriptRuntime;
import org.reknit.script.ScriptFailure;
import org.reknit.script.ScriptPolicy;
import org.reknit.script.ScriptRuntime;
import org.reknit.trace.EventListener;
import org.reknit.trace.EventStream;

/**
 * A mixed-initiative session on a task model, with the rules of CETask's Guide: several top-level goals
 * with one focus; the user's turns ({@link #task}, {@link #done}, {@link #answer}, {@link #by},
 * {@link #yes}, {@link #no}) each return a typed {@link Turn}, after which the system takes its own turn
 * (it proposes, or executes what was accepted); {@link #next()} gives typed {@link Reply.Advice}. Who does what
 * follows CETask: a primitive whose {@code external} is true is the user's, false the system's; the system
 * offers only tasks it has a grounding script for and all inputs of. Every turn and reply goes through the
 * one event stream ({@link #subscribe}).
 * <pre>
 *   try (Interaction i = Interaction.open(loaded, InteractionOptions.trusted())) {
 *       i.task("Borrow", Map.of());
 *       Reply.Advice a = i.next().advice().orElseThrow();   // "Please go to the library."
 *   }
 * </pre>
 */
public final class Interaction implements AutoCloseable {
    private ModelSet models;
    /** The models as loaded, for their digests in a snapshot. */
    private LoadResult loaded;
    /** Turns taken, every command counted (a snapshot keeps it). */
    private long turnsTaken;
    private final GraalScriptRuntime runtime;
    private final EventStream events = new EventStream();
    private final Engine engine;
    private final PlanTree tree;
    private final Phrasing phrasing;
    private final InteractionOptions options;
    private final StatusTree status;
    /** Null for models without a symbolic layer. */
    private DialogueRepair repair;
    private List<Reply> replies = new ArrayList<>();
    /** The Guide's discourse state: what it proposed, and what the user accepted or rejected. */
    private Node proposed;
    private Node accepted;
    private Node rejected;
    private boolean authorized;

    private Interaction(LoadResult loaded, InteractionOptions options, InteractionSnapshot from) {
        this.models = loaded.modelSet();
        this.loaded = loaded;
        this.options = options;
        OutputStream scriptOut = options.scriptOutput() == null ? System.out : options.scriptOutput();
        // A restored interaction can be snapshot again, whatever the options say.
        this.runtime = new GraalScriptRuntime(new ScriptPolicy(options.trustScripts(),
                options.scriptTimeout() == null ? ScriptPolicy.DEFAULT_TIMEOUT : options.scriptTimeout())
                .withSnapshots(options.snapshots() || from != null), scriptOut);
        try {
            this.engine = new Engine(models, runtime, events, EngineOptions.defaults());
            for (Script s : engine.initScripts()) runtime.runGlobal(s.text(), s.location() + ": init script");
            runtime.rememberInitWorld();
            this.tree = new PlanTree(engine);
            this.phrasing = new Phrasing(tree);
            this.status = new StatusTree(tree, phrasing);
            this.repair = DialogueRepair.forModels(tree, phrasing, options.repair());
            if (from != null) restoreFrom(from);
        } catch (RuntimeException e) {
            runtime.close();
            throw e;
        }
    }

    /** Puts a snapshot's state into this interaction, just opened on its models (the init scripts ran). */
    private void restoreFrom(InteractionSnapshot from) {
        try {
            List<Object> values = runtime.loadWorld(from.world());
            engine.importState(from.engine(), values);
            tree.restore(engine.node(from.focus()), from.failedRecipes());
            proposed = engine.node(from.proposed());
            accepted = engine.node(from.accepted());
            rejected = engine.node(from.rejected());
            authorized = from.authorized();
            phrasing.setVerbose(from.verbose());
            turnsTaken = from.turnsTaken();
            if (repair != null && from.repair() != null) repair.restore(from.repair());
        } catch (org.reknit.script.WorldNotKept | IllegalArgumentException | IllegalStateException | IndexOutOfBoundsException
                 | NullPointerException e) {
            throw new InteractionException("the snapshot could not be restored: " + e.getMessage());
        }
    }

    /**
     * Opens an interaction on loaded models and runs their init scripts. Throws {@link InteractionException}
     * with a located message when the models have errors or an init script fails.
     *
     * @param loaded  the models, loaded in order
     * @param options how scripts run
     * @return the open interaction, with no goal yet
     */
    public static Interaction open(LoadResult loaded, InteractionOptions options) {
        if (!loaded.ok()) throw new InteractionException("the models have errors: " + loaded.errors().get(0));
        try {
            return new Interaction(loaded, options, null);
        } catch (ScriptFailure f) {
            String hint = options.trustScripts() ? "" : " (scripts that need Java run only with --trust-scripts)";
            throw new InteractionException("an init script failed: " + f.getMessage() + hint);
        }
    }

    /**
     * Goes on from a snapshot in a fresh interaction, in this JVM or another (docs/SESSIONS.md, "Dialogues"):
     * the init scripts of every model run again (they make the world's constructors and functions), then the
     * tree, the world and the Guide's state are the snapshot's. No grounding script runs again; the next turn
     * is answered as the snapshot's interaction would have answered it.
     *
     * @param loaded   the models the snapshot names (those loaded during the dialogue included), in its order
     * @param snapshot what {@link #snapshot()} gave
     * @param options  how scripts run and repair (trust comes from the person running, as ever)
     * @return the interaction at the snapshot's point
     * @throws InteractionException when the models are not those of the snapshot (each file's digest), an init
     *                              script fails, or the snapshot names what the models no longer make
     */
    public static Interaction restore(LoadResult loaded, InteractionSnapshot snapshot, InteractionOptions options) {
        if (!loaded.ok()) throw new InteractionException("the models have errors: " + loaded.errors().get(0));
        String mismatch = ModelDigest.mismatch(loaded, snapshot.models());
        if (mismatch != null) throw new InteractionException(mismatch);
        try {
            return new Interaction(loaded, options, snapshot);
        } catch (ScriptFailure f) {
            throw new InteractionException("the snapshot could not be restored: " + f.describe());
        }
    }

    /**
     * The whole state between two turns (docs/SESSIONS.md, "Dialogues"): the tree, the world, the focus, what
     * was proposed, accepted or rejected, authorized mode, verbose phrasing, the turns taken and the repair
     * bookkeeping.
     *
     * @return the snapshot; write it with {@link InteractionSnapshot#write}
     * @throws InteractionException naming the path to a value a snapshot cannot keep (a function made after the
     *                              init scripts, a getter, a Java object under trust, ...), or a model not read from a file
     * @throws IllegalStateException when the interaction was opened without
     *                               {@link InteractionOptions#withSnapshots snapshots}
     */
    public InteractionSnapshot snapshot() {
        if (!runtime.keepsWorld()) {
            throw new IllegalStateException("this interaction was opened without snapshots: open it with "
                    + "InteractionOptions.withSnapshots(true) to snapshot it (docs/SESSIONS.md)");
        }
        List<org.reknit.model.load.ModelDigest> digests;
        try {
            digests = ModelDigest.of(loaded);
        } catch (IllegalArgumentException e) {
            throw new InteractionException(e.getMessage());
        }
        List<Object> values = new ArrayList<>();
        org.reknit.engine.EngineState state = engine.exportState(values);
        try {
            return new InteractionSnapshot(InteractionSnapshot.FORMAT, InteractionSnapshot.VERSION, digests, state,
                    runtime.saveWorld(engine.valueLabels(state), values), serial(tree.focus()), serial(proposed),
                    serial(accepted), serial(rejected), authorized, phrasing.verbose(), turnsTaken, tree.failedRecipes(),
                    repair == null ? null : repair.state());
        } catch (org.reknit.script.WorldNotKept e) {
            throw new InteractionException("the dialogue cannot be snapshot: " + e.getMessage()
                    + " (a snapshot keeps data, the init scripts' objects and functions, and built-ins; docs/SESSIONS.md)");
        }
    }

    private static int serial(Node n) { return n == null ? -1 : n.serial(); }

    /** {@return the turns taken so far (every command, through restores)} */
    public long turnsTaken() { return turnsTaken; }

    /**
     * Loads more models into the running interaction, as CETask's {@code load} does: the tree, the focus
     * and the global scope stay; the new models' init scripts run, and their tasks, recipes, properties and
     * symbolic layer count from now on. {@code loaded} is the current models' files followed by the new ones,
     * loaded together (so references to the earlier models resolve); the current models are kept as they are.
     *
     * @param loaded the current models (their files, in order) and then the new ones
     * @return the turn ({@code CHANGED})
     * @throws InteractionException if the models have errors, do not start with the current ones, or an init
     *                              script fails (then nothing changed)
     */
    public Turn load(LoadResult loaded) {
        if (!loaded.ok()) throw new InteractionException("the models have errors: " + loaded.errors().get(0));
        List<org.reknit.model.TaskModel> now = models.models();
        List<org.reknit.model.TaskModel> all = loaded.modelSet().models();
        for (int i = 0; i < now.size(); i++) {
            if (i >= all.size() || !java.util.Objects.equals(all.get(i).about(), now.get(i).about())) {
                throw new InteractionException("the models loaded must start with the current ones, in order");
            }
        }
        List<org.reknit.model.TaskModel> joined = new ArrayList<>(now);
        joined.addAll(all.subList(now.size(), all.size()));
        ModelSet previous = models;
        ModelSet larger = new ModelSet(joined);
        taken(new InteractionEvents.TurnTaken(InteractionEvents.Command.LOAD, null));
        List<Script> init = engine.addModels(larger);
        try {
            for (Script s : init) runtime.runGlobal(s.text(), s.location() + ": init script");
        } catch (ScriptFailure f) {
            engine.addModels(previous);
            throw new InteractionException("an init script failed: " + f.getMessage());
        }
        models = larger;
        this.loaded = loaded;
        runtime.rememberInitWorld();
        tree.modelsAdded();
        repair = DialogueRepair.forModels(tree, phrasing, options.repair(), repair);
        return ended(InteractionEvents.Command.LOAD, new Turn(Turn.Kind.CHANGED, null, List.of()));
    }

    /** {@return the models the interaction runs} */
    public ModelSet models() { return models; }

    /** {@return the engine that holds the tree (for hosts that read it)} */
    public Engine engine() { return engine; }

    /** {@return the JavaScript runtime of the models' scripts} */
    public ScriptRuntime runtime() { return runtime; }

    /** {@return the one event stream: turns, replies and the engine's events} */
    public EventStream events() { return events; }

    /**
     * Adds a listener to the interaction's event stream.
     *
     * @param listener called with every event, in order
     */
    public void subscribe(EventListener listener) { events.subscribe(listener); }

    /** {@return the top-level plans, in the order they were started} */
    public List<Node> tops() { return tree.tops(); }

    /** {@return CETask's focus: the plan the Guide looks under first; null when there is none} */
    public Node focus() { return tree.focus(); }

    /**
     * Turns verbose phrasing on or off.
     *
     * @param verbose verbose phrasing: step names in the status tree, the recipe of every plan, {@code @verbose} formats
     */
    public void setVerbose(boolean verbose) { phrasing.setVerbose(verbose); }

    /** {@return whether phrasing is verbose} */
    public boolean verbose() { return phrasing.verbose(); }

    /**
     * How CETask names a plan's task.
     *
     * @param n a plan of the tree
     * @return the sentence CETask says for its task with its slot values ("execute C on 2 and 1 producing 3")
     */
    public String say(Node n) { return phrasing.task(n.task(), n.self()); }

    /** {@return the tree in CETask's status format ({@code -live <-focus}, {@code -done}, ...); empty if no task} */
    public String status() {
        tree.tick();
        return status.print(tree.tops(), tree.focus());
    }

    /**
     * The Guide's authorized mode.
     *
     * @param authorized true: the system executes the tasks it would propose, without asking
     * @return the turn (the system's own move after it among its replies)
     */
    public Turn authorize(boolean authorized) {
        return turn(InteractionEvents.Command.AUTHORIZE, null, () -> {
            this.authorized = authorized;
            return new Turn(Turn.Kind.CHANGED, null, replies);
        });
    }

    // ------------------------------------------------------------------ slot values

    /**
     * A JavaScript expression for a slot value, evaluated in the global scope when the turn is taken.
     *
     * @param source the expression
     */
    public record Js(String source) { }

    /**
     * The order in which positional values name slots (CETask's console): declared inputs, declared outputs,
     * {@code external}, then {@code success}.
     *
     * @param task a task class
     * @return its slot names in that order
     */
    public static List<String> slotOrder(TaskClass task) { return PlanTree.slotNames(task); }

    private Object occurrence(Map<String, ?> slots) {
        Object self = runtime.newObject();
        for (Map.Entry<String, ?> e : slots.entrySet()) {
            Object v = toJs(e.getValue());
            if (!runtime.isUndefined(v)) runtime.put(self, e.getKey(), v);
        }
        return self;
    }

    private Object toJs(Object v) {
        if (v instanceof Js js) return runtime.evalGlobal(js.source(), "slot value");
        if (v == null || v instanceof String || v instanceof Boolean) return runtime.fromJava(v);
        if (v instanceof Number n) return runtime.fromJava(n.doubleValue());
        return v;
    }

    /**
     * Evaluates JavaScript in the global scope (CETask's {@code eval}); the world may have changed.
     *
     * @param js a JavaScript program or expression
     * @return its value, a JavaScript value
     */
    public Object eval(String js) {
        taken(new InteractionEvents.TurnTaken(InteractionEvents.Command.EVAL, null));
        Object value;
        try {
            value = runtime.evalGlobal(js, "eval");
        } catch (ScriptFailure f) {
            if (f.reason() != ScriptFailure.Reason.SYNTAX) throw f;
            // Not one expression: a program (var declarations, several statements), which CETask evaluates too;
            // its value is null, as Nashorn's for a declaration ("# Returned 'null'").
            runtime.runGlobal(js, "eval");
            value = runtime.fromJava(null);
        }
        if (repair != null) repair.acted();
        tree.tick();
        ended(InteractionEvents.Command.EVAL, new Turn(Turn.Kind.CHANGED, null, List.of()));
        return value;
    }

    /**
     * How the console prints a script's value.
     *
     * @param jsValue a JavaScript value
     * @return the value as the console prints it ("# Returned '...'")
     */
    public String text(Object jsValue) { return phrasing.value(jsValue); }

    /**
     * The task class of that name.
     *
     * @param name a task's id or qualified name
     * @return the task class
     * @throws InteractionException if the models have no such task
     */
    public TaskClass taskNamed(String name) {
        TaskClass t = models.findByName(name);
        if (t == null) throw new InteractionException("Unknown task id " + name);
        return t;
    }

    // ------------------------------------------------------------------ turns

    /**
     * Names a goal, with slot values: if a live plan matches, it becomes the focus and receives the values
     * ("Ok."); otherwise the task is a new top-level goal ("Let's start to ...").
     *
     * @param name  the task's id
     * @param slots slot values (Java strings, numbers, booleans, {@link Js} expressions or JavaScript values)
     * @return the turn: {@code STARTED} or {@code MATCHED}
     */
    public Turn task(String name, Map<String, ?> slots) {
        TaskClass t = taskNamed(name);
        return turn(InteractionEvents.Command.TASK, t.id(), () -> startOrMatch(t, occurrence(slots)));
    }

    /**
     * Answers the input the Guide asked for (or gives values of the proposed task): "task / value".
     *
     * @param slots slot values for the task asked about
     * @return the turn: {@code MATCHED}, or {@code IGNORED} if nothing was asked
     */
    public Turn answer(Map<String, ?> slots) {
        if (proposed == null) return ignored(InteractionEvents.Command.ANSWER, "Nothing was asked.");
        TaskClass t = proposed.task();
        return turn(InteractionEvents.Command.ANSWER, t.id(), () -> startOrMatch(t, occurrence(slots)));
    }

    /**
     * Answers one input of the task asked about: "What is the book to choose?" answered by a value.
     *
     * @param slot  the input
     * @param value its value
     * @return the turn, as {@link #answer(Map)}
     */
    public Turn answer(String slot, Object value) {
        Map<String, Object> one = new LinkedHashMap<>();
        one.put(slot, value);
        return answer(one);
    }

    private Turn startOrMatch(TaskClass t, Object slots) {
        propose(null);
        Node match = tree.explainBest(t, slots);
        Turn.Kind kind;
        if (match != null) {
            tree.copyInto(match, slots);
            say(new Reply.Ok(word("ok@word")));
            kind = Turn.Kind.MATCHED;
        } else {
            match = tree.addTop(t, copy(slots));
            // CETask makes every top-level task T reachable from JavaScript as $T.
            runtime.call(runtime.compile("(function () { return this; })()[name] = value", org.reknit.script.ScriptMode.EXPRESSION,
                    List.of("name", "value"), "reknit: $" + t.id()), runtime.fromJava("$" + t.id()), match.self());
            if (!tree.isPrimitive(t)) say(new Reply.Started(match, phrasing.sentence("top@word", say(match), false)));
            kind = Turn.Kind.STARTED;
        }
        setFocus(match);
        return new Turn(kind, match, replies);
    }

    private Map<String, Object> copy(Object slots) {
        Map<String, Object> out = new LinkedHashMap<>();
        for (String k : runtime.keys(slots)) out.put(k, runtime.get(slots, k));
        return out;
    }

    /**
     * The user did a task ({@code name} null: the one proposed), with slot values ({@code success} among
     * them if given). A live plan that matches receives it; otherwise it is unexplained. As in CETask the
     * task's grounding script does not run (the person acted in the world, the host keeps the world's
     * values), unless the model says the script simulates the person's act ({@code Task@simulated=true}).
     *
     * @param name  the task's id, or null for the task proposed
     * @param slots slot values of the occurrence
     * @return the turn: {@code DONE}, {@code UNEXPLAINED}, or {@code IGNORED} (an input undefined)
     */
    public Turn done(String name, Map<String, ?> slots) {
        // As CETask, the user's act is reported, not run; only a task whose script simulates the act in the
        // model's world (Task@simulated=true) runs it, so the world learns what the person did.
        return userOccurrence(InteractionEvents.Command.DONE, name, slots, false);
    }

    /**
     * As {@link #done}, but the task's grounding script runs first (CETask's console {@code execute}).
     *
     * @param name  the task's id, or null for the task proposed
     * @param slots slot values of the occurrence
     * @return the turn, as {@link #done}
     */
    public Turn execute(String name, Map<String, ?> slots) {
        return userOccurrence(InteractionEvents.Command.EXECUTE, name, slots, true);
    }

    private Turn userOccurrence(InteractionEvents.Command command, String name, Map<String, ?> slots, boolean runScript) {
        TaskClass t = name == null ? (proposed == null ? null : proposed.task()) : taskNamed(name);
        if (t == null) return ignored(command, "Missing task argument (and no focus).");
        return turn(command, t.id(), () -> {
            Object occurrence = occurrence(slots);
            if (proposed != null && tree.matches(proposed, t, occurrence)) fillFrom(occurrence, proposed);
            if (!tree.definedInputs(t, occurrence)) {
                say(new Reply.Warning("All input values must be defined--ignored."));
                return new Turn(Turn.Kind.IGNORED, null, replies);
            }
            Node match = tree.explainBest(t, occurrence);
            Turn.Kind kind;
            if (match != null) {
                tree.copyInto(match, occurrence);
                String failure = engine.occur(match, true, runScript || tree.simulated(match));
                if (failure != null) say(new Reply.Warning("The script of " + t.id() + " failed: " + failure));
                tree.checkAchieved(match);
                afterOccurrence(match, failure);
                if (!completed()) say(new Reply.Ok(word("ok@word")));
                setFocus(match);
                kind = Turn.Kind.DONE;
            } else {
                say(new Reply.Unexplained(t.id(), word("unknown@word")));
                kind = Turn.Kind.UNEXPLAINED;
            }
            updateFocus();
            propose(null);
            return new Turn(kind, match, replies);
        });
    }

    /** CETask copies the proposed task's values into an occurrence of the same task that lacks them. */
    private void fillFrom(Object occurrence, Node from) {
        for (String name : PlanTree.slotNames(from.task())) {
            Object v = runtime.get(from.self(), name);
            if (!runtime.isUndefined(v) && runtime.isUndefined(runtime.get(occurrence, name))) runtime.put(occurrence, name, v);
        }
    }

    /**
     * Chooses the recipe of the focus by its id; "No such decomposition" if it has none such, or it is inapplicable.
     *
     * @param recipeId the recipe's id
     * @return the turn: {@code CHOSEN} or {@code IGNORED}
     */
    public Turn by(String recipeId) {
        return turn(InteractionEvents.Command.BY, recipeId, () -> {
            Node focus = tree.focus();
            if (focus != null && !tree.isDecomposed(focus)) {
                for (Recipe r : tree.recipes(focus.task())) {
                    if (recipeId.equals(r.id()) && engine.applicable(focus, r) != org.reknit.script.Truth.FALSE) {
                        tree.apply(focus, r);
                        return new Turn(Turn.Kind.CHOSEN, focus, replies);
                    }
                }
            }
            say(new Reply.Warning("No such decomposition for current focus."));
            return new Turn(Turn.Kind.IGNORED, focus, replies);
        });
    }

    /**
     * Accepts what the system proposed; it does it on its own turn.
     *
     * @return the turn: {@code ACCEPTED}, or {@code IGNORED} if nothing was proposed
     */
    public Turn yes() {
        return turn(InteractionEvents.Command.YES, null, () -> {
            if (proposed == null) return new Turn(Turn.Kind.IGNORED, null, replies);
            accepted = proposed;
            proposed = null;
            rejected = null;
            say(new Reply.Ok(word("ok@word")));
            return new Turn(Turn.Kind.ACCEPTED, accepted, replies);
        });
    }

    /**
     * Rejects what the system proposed; the focus moves up.
     *
     * @return the turn: {@code REJECTED}, or {@code IGNORED} if nothing was proposed
     */
    public Turn no() {
        return turn(InteractionEvents.Command.NO, null, () -> {
            if (proposed == null) return new Turn(Turn.Kind.IGNORED, null, replies);
            rejected = proposed;
            proposed = null;
            accepted = null;
            say(new Reply.Ok(word("ok@word")));
            setFocus(tree.newFocus(rejected));
            return new Turn(Turn.Kind.REJECTED, rejected, replies);
        });
    }

    /**
     * Forgets every goal (CETask's {@code clear}); the models and the global scope stay.
     *
     * @return the turn ({@code CHANGED})
     */
    public Turn clear() {
        taken(new InteractionEvents.TurnTaken(InteractionEvents.Command.CLEAR, null));
        tree.clear();
        proposed = accepted = rejected = null;
        return ended(InteractionEvents.Command.CLEAR, new Turn(Turn.Kind.CHANGED, null, List.of()));
    }

    /**
     * What should happen next, by CETask's preferences: the system's task, the user's, an input, a recipe.
     *
     * @return the turn ({@code ADVISED}); its {@link Turn#advice()} is the advice
     */
    public Turn next() {
        return turn(InteractionEvents.Command.NEXT, null, () -> {
            advise();
            return new Turn(Turn.Kind.ADVISED, tree.focus(), replies);
        });
    }

    private void advise() {
        completed();
        updateFocus();
        List<Node> live = live();
        live.remove(rejected);
        for (Node n : live) {
            if (isSystem(n)) {
                propose(null); // the system's turn proposes it
                return;
            }
        }
        for (Node n : live) {
            if (canUser(n)) {
                boolean optional = tree.isOptional(n);
                propose(n);
                say(new Reply.Advice.UserShouldDo(n, optional, phrasing.sentence(optional ? "optional@word" : "please@word", say(n), false)));
                return;
            }
        }
        for (Node n : live) {
            for (var input : n.task().inputs()) {
                if (runtime.isUndefined(runtime.get(n.self(), input.name()))) {
                    propose(n);
                    say(new Reply.Advice.InputMissing(n, input.name(),
                            phrasing.sentence("what@word", phrasing.describe(n.task(), input.name(), true), true)));
                    return;
                }
            }
        }
        for (Node n : live) {
            if (tree.isPrimitive(n) || tree.isDecomposed(n)) continue;
            List<Recipe> choices = tree.candidates(n);
            if (choices.isEmpty()) continue;
            propose(n);
            // CETask takes a single choice, or the first one when it is @authorized, without asking.
            if (choices.size() == 1 || Boolean.TRUE.equals(tree.authorized(choices.get(0)))) {
                tree.apply(n, choices.get(0));
                advise();
            } else {
                List<String> ids = new ArrayList<>();
                for (Recipe r : choices) ids.add(r.id());
                say(new Reply.Advice.ChooseRecipe(n, ids, phrasing.sentence("how@word", say(n), true)));
            }
            return;
        }
        Node focus = tree.focus();
        if (focus != null && tree.hasLiveDescendants(focus)) {
            say(new Reply.Advice.Continue(focus, phrasing.sentence("lets@word", say(focus), false)));
            propose(focus);
        } else {
            say(new Reply.Advice.NothingLeft(focus == null, word(focus == null ? "nofocus@word" : "nonext@word")));
            propose(null);
        }
    }

    // ------------------------------------------------------------------ the system's turn

    /** After every turn that may change the state: expand, let the system act, expand again. */
    private Turn turn(InteractionEvents.Command command, String task, java.util.function.Supplier<Turn> body) {
        replies = new ArrayList<>();
        taken(new InteractionEvents.TurnTaken(command, task));
        repairBreakdown(); // the world may have changed since the last turn (eval, another program)
        Turn t = body.get();
        tree.decomposeAll();
        systemTurn();
        tree.decomposeAll();
        return ended(command, new Turn(t.kind(), t.task(), replies));
    }

    private void taken(InteractionEvents.TurnTaken turn) {
        turnsTaken++;
        events.emit(turn);
    }

    /** A listener sees each turn's result as it ends. */
    private Turn ended(InteractionEvents.Command command, Turn t) {
        events.emit(new InteractionEvents.TurnEnded(command, t));
        return t;
    }

    private Turn ignored(InteractionEvents.Command command, String warning) {
        replies = new ArrayList<>();
        taken(new InteractionEvents.TurnTaken(command, null));
        say(new Reply.Warning(warning));
        return ended(command, new Turn(Turn.Kind.IGNORED, null, replies));
    }

    private void systemTurn() {
        if (accepted != null && isSystem(accepted)) {
            Node n = accepted;
            executeBySystem(n);
            accepted = null;
            completed();
            updateFocus();
            if (repairBreakdown() && proposed == null) proposeNext();
        } else if (proposed == null) {
            if (repairBreakdown()) tree.decomposeAll();
            proposeNext();
        }
    }

    /** The world may have changed; an occurrence that failed is a breakdown for the repair layer. */
    private void afterOccurrence(Node n, String scriptFailure) {
        if (repair == null) return;
        repair.acted();
        if (tree.isFailed(n)) repair.failed(n, scriptFailure);
    }

    /** The breakdowns the turn led to are repaired; the replies say so. True if the tree changed. */
    private boolean repairBreakdown() {
        if (repair == null) return false;
        Node repairedGoal = null;
        for (Reply r : repair.repairAll()) {
            say(r);
            if (r instanceof Reply.Repaired done) repairedGoal = tree.topOf(done.broken());
        }
        if (repairedGoal == null) return false;
        Node focus = tree.focus();
        if (focus != null && !tree.isLive(focus)) updateFocus();
        // A failure had left no focus (the goal had failed); the repair made it live again.
        if (tree.focus() == null && tree.isLive(repairedGoal)) setFocus(repairedGoal);
        return true;
    }

    /** The Guide's offer: the first live task the system can do, unless the user rejected it. */
    private void proposeNext() {
        for (Node n : live()) {
            if (n == rejected || !isSystem(n)) continue;
            if (authorized) {
                executeBySystem(n);
                updateFocus();
            } else {
                say(new Reply.Advice.ProposeExecute(n, phrasing.sentence("shall@word", say(n), true)));
                propose(n);
            }
            break;
        }
    }

    private void executeBySystem(Node n) {
        String failure = engine.occur(n, false, true);
        if (failure != null) say(new Reply.Warning("The script of " + n.taskId() + " failed: " + failure));
        tree.checkAchieved(n);
        afterOccurrence(n, failure);
        if (tree.isDone(n)) say(new Reply.Executed(n, phrasing.sentence("done@word", say(n), false)));
    }

    /** "Completed ..." or "Failed ..." for the focus or its top; true if something was said. */
    private boolean completed() {
        Node focus = tree.focus();
        if (focus == null) return false;
        if (tree.isDone(focus) && !focus.occurred()) {
            say(new Reply.Completed(focus, phrasing.sentence("completed@word", say(focus), false)));
            return true;
        }
        if (tree.isFailed(focus)) {
            say(new Reply.Failed(focus, phrasing.sentence("failed@word", say(focus), false)));
            return true;
        }
        Node top = tree.topOf(focus);
        if (tree.isDone(top)) {
            say(new Reply.Completed(top, phrasing.sentence("completed@word", say(top), false)));
            return true;
        }
        return false;
    }

    private void updateFocus() {
        Node focus = tree.focus();
        if (focus != null && !tree.isLive(focus)) setFocus(tree.newFocus(focus));
    }

    private void setFocus(Node next) {
        Node old = tree.focus();
        if (tree.setFocus(next) && !tree.isFailed(old)) {
            say(new Reply.Shift(old, phrasing.sentence("shift@word", say(old), false)));
        }
    }

    private void propose(Node n) {
        proposed = n;
        if (n != null) setFocus(n);
        accepted = null;
        rejected = null;
    }

    /** The live plans under the focus (the focus last), or else the live children of its top. */
    private List<Node> live() {
        Node focus = tree.focus();
        if (focus == null) return new ArrayList<>();
        List<Node> live = tree.liveDescendants(focus);
        if (tree.isLive(focus)) live.add(focus);
        if (live.isEmpty()) live = tree.liveChildren(tree.topOf(focus));
        return live;
    }

    /** The system may offer it: live, a primitive not the user's, with a grounding script and all inputs. */
    boolean isSystem(Node n) {
        return tree.isLive(n) && tree.isPrimitive(n) && !Boolean.TRUE.equals(external(n))
                && engine.hasGroundingScript(n.task()) && tree.undefinedInputs(n).isEmpty();
    }

    private boolean canUser(Node n) {
        return tree.isPrimitive(n) && !Boolean.FALSE.equals(external(n));
    }

    private Boolean external(Node n) {
        Object v = runtime.get(n.self(), "external");
        return runtime.isUndefined(v) ? null : runtime.toJava(v) instanceof Boolean b ? b : null;
    }

    /** {@return the plan the system proposed (or asked about), waiting for an answer; null if none} */
    public Node proposed() { return proposed; }

    PlanTree tree() { return tree; }

    Phrasing phrasing() { return phrasing; }

    void say(Reply r) {
        replies.add(r);
        events.emit(new InteractionEvents.ReplyGiven(r));
    }

    private String word(String key) { return phrasing.word(key); }

    /** {@return how the interaction runs scripts} */
    public InteractionOptions options() { return options; }

    @Override
    public void close() {
        runtime.close();
    }
}
