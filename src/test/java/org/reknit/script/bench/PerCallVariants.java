package org.reknit.script.bench;

import java.lang.reflect.Method;
import java.time.Duration;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.graalvm.polyglot.Context;
import org.graalvm.polyglot.Engine;
import org.graalvm.polyglot.Value;
import org.reknit.script.CompiledFunctions;
import org.reknit.script.CompiledScript;
import org.reknit.script.GraalScriptRuntime;
import org.reknit.script.ScriptMode;
import org.reknit.script.ScriptPolicy;
import org.reknit.script.Truth;

/**
 * The calls {@link PairedBench} times, built against one build of Reknit (scripts/bench-percall compiles this
 * class against each build, so it uses only API that {@code bce07a5} had too). Each variant makes
 * {@code calls} calls. "fn" variants call the runtime's own compiled function directly: the runtime's
 * cost per call is a variant less its "fn" twin, in the same context.
 */
public final class PerCallVariants {
    private static final String CONDITION = "world.door1.open && !world.door1.locked && $this.ready";
    private static final String INIT = "var world = { door1: { open: true, locked: false } };";

    private PerCallVariants() {
    }

    public static Map<String, Runnable> variants(int calls) {
        GraalScriptRuntime on = new GraalScriptRuntime(ScriptPolicy.sandboxed());
        GraalScriptRuntime off = new GraalScriptRuntime(new ScriptPolicy(false, Duration.ZERO));
        Engine engine = Engine.newBuilder("js").option("engine.WarnInterpreterOnly", "false").build();
        Context raw = Context.newBuilder("js").engine(engine).build();
        raw.eval("js", INIT);
        Value self = raw.eval("js", "({ready: true})");
        Map<String, Runnable> variants = new LinkedHashMap<>();
        variants.put("cond_on", condition(on, CONDITION, calls));
        variants.put("fn_cond_on", direct(on, CONDITION, calls));
        variants.put("inside_cond_on", inside(on, condition(on, CONDITION, calls)));
        variants.put("true_on", condition(on, "true", calls));
        variants.put("true_off", condition(off, "true", calls));
        variants.put("fn_true_off", direct(off, "true", calls));
        variants.put("inside_true_off", inside(off, condition(off, "true", calls)));
        variants.put("raw_cond", raw(raw.eval("js", "(function($this){ return (" + CONDITION + "\n); })"), self, calls));
        variants.put("get_on", get(on, calls));
        variants.put("put_on", put(on, calls));
        return variants;
    }

    /** {@code calls} evaluations of {@code condition} (true with the bench's world), after the world's init. */
    static Runnable condition(GraalScriptRuntime js, String condition, int calls) {
        js.runGlobal(INIT, "bench init");
        CompiledScript c = js.compile(condition, ScriptMode.EXPRESSION, List.of("$this"), "bench");
        Object self = js.newObject();
        js.put(self, "ready", true);
        return () -> {
            int trues = 0;
            for (int i = 0; i < calls; i++) if (js.condition(c, self) == Truth.TRUE) trues++;
            if (trues != calls) throw new IllegalStateException("condition was not true");
        };
    }

    private static Runnable direct(GraalScriptRuntime js, String condition, int calls) {
        js.runGlobal(INIT, "bench init");
        Value f = CompiledFunctions.function(js.compile(condition, ScriptMode.EXPRESSION, List.of("$this"), "bench"));
        Value self = (Value) js.newObject();
        js.put(self, "ready", true);
        return raw(f, self, calls);
    }

    private static Runnable raw(Value function, Value self, int calls) {
        return () -> {
            int trues = 0;
            for (int i = 0; i < calls; i++) if (function.execute(self).asBoolean()) trues++;
            if (trues != calls) throw new IllegalStateException("condition was not true");
        };
    }

    /**
     * The calls made from a thread already inside the runtime's confinement, as in a session's run. Through
     * reflection, because builds before the confinement have none: there the calls run as they are.
     */
    private static Runnable inside(GraalScriptRuntime js, Runnable calls) {
        Method confinement;
        try {
            confinement = js.getClass().getMethod("confinement");
        } catch (NoSuchMethodException e) {
            return calls;
        }
        return () -> {
            try {
                Object c = confinement.invoke(js);
                boolean entered = (Boolean) c.getClass().getMethod("enter").invoke(c);
                try {
                    calls.run();
                } finally {
                    c.getClass().getMethod("leave", boolean.class).invoke(c, entered);
                }
            } catch (ReflectiveOperationException e) {
                throw new IllegalStateException(e);
            }
        };
    }

    private static Runnable get(GraalScriptRuntime js, int calls) {
        Object self = js.newObject();
        js.put(self, "ready", true);
        return () -> {
            for (int i = 0; i < calls; i++) if (js.get(self, "ready") == null) throw new IllegalStateException();
        };
    }

    private static Runnable put(GraalScriptRuntime js, int calls) {
        Object self = js.newObject();
        Object one = js.fromJava(1.0);
        return () -> {
            for (int i = 0; i < calls; i++) js.put(self, "x", one);
        };
    }
}
