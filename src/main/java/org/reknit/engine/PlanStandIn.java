package org.reknit.engine;

import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;

import org.reknit.script.CompiledScript;
import org.reknit.script.ScriptMode;
import org.reknit.script.ScriptRuntime;

/**
 * CETask binds {@code $plan} to the plan of the task whose condition or grounding script runs (Test.xml's
 * IteratedTask: {@code $plan.getRepeatStep() < cities.length}, {@code cities[$plan.getParent().getRepeatStep()]}).
 * Reknit has no Java plan to hand to a sandboxed script, so a script that mentions {@code $plan} gets a JS
 * object per node with the read-only part of CETask's {@code Plan} that models use: {@code getGoal()}
 * ({@code $this}), {@code getRepeatStep()} (0 for the first copy of a repeated step, n for {@code name$n}),
 * {@code isRepeatStep()} and {@code getParent()} (null at the top).
 */
final class PlanStandIn {
    static final String NAME = "$plan";

    private static final String PLAN = "({ getGoal: function () { return goal; },"
            + " getRepeatStep: function () { return repeat; },"
            + " isRepeatStep: function () { return repeat > 0; },"
            + " getParent: function () { return parent; } })";

    private final ScriptRuntime runtime;
    private final Map<Node, Object> plans = new IdentityHashMap<>();
    private CompiledScript factory;

    PlanStandIn(ScriptRuntime runtime) {
        this.runtime = runtime;
    }

    private static final List<String> THIS_ONLY = List.of("$this");
    private static final List<String> THIS_AND_PLAN = List.of("$this", NAME);

    /** Whether a script mentions {@code $plan}; only those get the stand-in (it costs a JS object per node). */
    static boolean mentioned(String source) {
        return source != null && source.contains(NAME);
    }

    /** The parameters a condition or grounding script is compiled with: {@code $this}, and {@code $plan} if it says so. */
    static List<String> parameters(String source) {
        return mentioned(source) ? THIS_AND_PLAN : THIS_ONLY;
    }

    /** The arguments for a script compiled with {@link #parameters(String)}. */
    Object[] arguments(String source, Node n, Object self) {
        return mentioned(source) ? new Object[] {self, of(n)} : new Object[] {self};
    }

    /** The stand-in for n's plan, made once; ancestors first, without recursion, since trees may be deep. */
    Object of(Node n) {
        Object known = plans.get(n);
        if (known != null) return known;
        List<Node> missing = new ArrayList<>();
        // The agenda (the node without a parent) is no plan: a goal's getParent() is null, as a top plan's is.
        for (Node a = n; a.parent() != null && !plans.containsKey(a); a = a.parent()) missing.add(a);
        if (factory == null) {
            factory = runtime.compile(PLAN, ScriptMode.EXPRESSION, List.of("goal", "repeat", "parent"), "Reknit's $plan stand-in");
        }
        for (int i = missing.size() - 1; i >= 0; i--) {
            Node a = missing.get(i);
            Object parent = a.parent().parent() == null ? runtime.fromJava(null) : plans.get(a.parent());
            plans.put(a, runtime.call(factory, a.self(), runtime.fromJava((double) a.repeatIndex()), parent));
        }
        return plans.get(n);
    }
}
