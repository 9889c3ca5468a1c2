package org.reknit.api;

import java.util.ArrayDeque;
import org.reknit.scenario.UserTurn;
import java.util.Deque;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.reknit.engine.Engine;
import org.reknit.engine.Node;
import org.reknit.model.Recipe;
import org.reknit.script.ScriptFailure;
import org.reknit.script.ScriptRuntime;
import org.reknit.trace.EventStream;
import org.reknit.trace.TraceEvent;

/**
 * Plays a scenario's user turns into an autonomous run: when the run waits, the next turn is taken (a
 * {@code done}, an answer, a recipe choice), and the run goes on. {@code yes}/{@code no} turns answer the
 * agent's question about an optional step: a yes is applied as soon as that step is in the tree.
 */
final class UserTurns {
    /** A user turn taken from the scenario, on the one event stream. */
    record Taken(String turn, String task) implements TraceEvent { }

    private final Engine engine;
    private final ScriptRuntime runtime;
    private final EventStream events;
    private final Deque<UserTurn> left;

    UserTurns(Engine engine, List<UserTurn> turns) {
        this.engine = engine;
        this.runtime = engine.runtime();
        this.events = engine.events();
        this.left = new ArrayDeque<>(turns);
        this.total = turns.size();
    }

    private final int total;

    boolean hasMore() { return !left.isEmpty(); }

    /** How many of the scenario's turns were taken (for a snapshot). */
    int taken() { return total - left.size(); }

    /** Goes on from a snapshot: the first {@code n} turns were taken before it. */
    void skip(int n) {
        if (n < 0 || n > left.size()) throw new IllegalArgumentException("the snapshot took " + n + " user turns; the scenario has " + total);
        for (int i = 0; i < n; i++) left.pop();
    }

    /** Takes the turns that can be taken now, given what the run waits on; false if none applied. */
    boolean take(Node awaiting) {
        boolean any = false;
        while (!left.isEmpty()) {
            UserTurn t = left.peek();
            if (t.kind() == UserTurn.Kind.YES || t.kind() == UserTurn.Kind.NO) {
                left.pop();
                if (t.kind() == UserTurn.Kind.YES) acceptOptional(t.task());
                events.emit(new Taken(t.describe(), t.task()));
                any = true;
                continue;
            }
            if (any) return true;
            left.pop();
            events.emit(new Taken(t.describe(), t.task() != null ? t.task() : awaiting == null ? null : awaiting.taskId()));
            apply(t, awaiting);
            return true;
        }
        return any;
    }

    private void apply(UserTurn t, Node awaiting) {
        switch (t.kind()) {
            case DONE -> {
                Map<String, Object> slots = new LinkedHashMap<>();
                for (Map.Entry<String, String> e : t.slots().entrySet()) slots.put(e.getKey(), eval(e.getValue(), t));
                if (t.success() != null) slots.put("success", runtime.fromJava(t.success()));
                if (engine.done(t.task(), slots) == null) {
                    throw new RunSetupException(t.location() + ": the scenario's turn \"" + t.describe()
                            + "\" names no task that is waiting to be done");
                }
            }
            case ANSWER -> {
                if (awaiting == null) throw new RunSetupException(t.location() + ": nothing waits for \"" + t.slot() + "\"");
                runtime.put(awaiting.self(), t.slot(), eval(t.value(), t));
                if (awaiting.parent() != null) engine.propagateBindings(awaiting.parent());
            }
            case BY -> {
                Recipe chosen = null;
                if (awaiting != null) {
                    for (Recipe r : engine.models().recipesFor(awaiting.task().ref())) if (t.task().equals(r.id())) chosen = r;
                }
                if (chosen == null) {
                    throw new RunSetupException(t.location() + ": \"by " + t.task() + "\": the task the run waits on"
                            + (awaiting == null ? "" : " (" + awaiting.taskId() + ")") + " has no such recipe");
                }
                engine.decompose(awaiting, chosen);
            }
            default -> throw new IllegalStateException(t.kind().name());
        }
    }

    private void acceptOptional(String task) {
        Node n = openOptional(engine.goal(), task);
        if (n != null) engine.accept(n);
    }

    private static Node openOptional(Node n, String task) {
        if (n.taskId().equals(task) && n.isOptionalStep() && !n.isAccepted() && !n.isStarted()) return n;
        for (Node c : n.children()) {
            Node found = openOptional(c, task);
            if (found != null) return found;
        }
        return null;
    }

    private Object eval(String expression, UserTurn t) {
        try {
            return runtime.evalGlobal(expression, t.location() + ": " + t.describe());
        } catch (ScriptFailure f) {
            throw new RunSetupException(t.location() + ": the turn \"" + t.describe() + "\" could not be evaluated: " + f.getMessage());
        }
    }
}
