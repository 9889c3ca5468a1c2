package org.reknit.script.bench;

import java.time.Duration;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.graalvm.polyglot.Context;
import org.graalvm.polyglot.Engine;
import org.graalvm.polyglot.Value;
import org.reknit.script.GraalScriptRuntime;
import org.reknit.script.ScriptPolicy;

/**
 * Rerunnable figures for docs/SCRIPTS.md: runtime creation (first and later), one condition
 * evaluation through the runtime with and without the watchdog (also from a thread already inside the
 * runtime's confinement, as a session's run is), and raw {@code Value.execute} as the floor. Run with
 * scripts/bench-scripts; it prints one line per figure, medians over rounds.
 */
public final class ScriptBench {
    private static final String CONDITION = "world.door1.open && !world.door1.locked && $this.ready";
    private static final String INIT = "var world = { door1: { open: true, locked: false } };";

    public static void main(String[] args) {
        int rounds = args.length > 0 ? Integer.parseInt(args[0]) : 15;
        int callsPerRound = args.length > 1 ? Integer.parseInt(args[1]) : 200_000;

        long t0 = System.nanoTime();
        GraalScriptRuntime first = new GraalScriptRuntime(ScriptPolicy.sandboxed());
        double firstMs = (System.nanoTime() - t0) / 1e6;
        first.close();
        report("first sandboxed runtime (engine + context)", firstMs, "ms");

        List<Double> later = new ArrayList<>();
        for (int i = 0; i < 50; i++) {
            long s = System.nanoTime();
            new GraalScriptRuntime(ScriptPolicy.sandboxed()).close();
            if (i >= 20) {
                later.add((System.nanoTime() - s) / 1e6);
            }
        }
        report("later sandboxed runtime (median of 30 after 20 warm-up, incl. close)", median(later), "ms");

        long tt = System.nanoTime();
        new GraalScriptRuntime(ScriptPolicy.trusting()).close();
        report("first trusted runtime (second engine)", (System.nanoTime() - tt) / 1e6, "ms");

        // The variants run interleaved, round by round, so that load on a shared machine hits them alike.
        try (GraalScriptRuntime on = new GraalScriptRuntime(ScriptPolicy.sandboxed());
             GraalScriptRuntime off = new GraalScriptRuntime(new ScriptPolicy(false, Duration.ZERO));
             GraalScriptRuntime trusted = new GraalScriptRuntime(ScriptPolicy.trusting());
             Engine engine = Engine.newBuilder("js").option("engine.WarnInterpreterOnly", "false").build();
             Context raw = Context.newBuilder("js").engine(engine).build()) {
            List<Runnable> variants = List.of(condition(on, CONDITION, callsPerRound),
                    condition(off, CONDITION, callsPerRound), condition(trusted, CONDITION, callsPerRound),
                    rawExecute(raw, callsPerRound), condition(on, "true", callsPerRound),
                    condition(off, "true", callsPerRound), inside(on, condition(on, CONDITION, callsPerRound)),
                    inside(off, condition(off, "true", callsPerRound)));
            List<List<Double>> perCall = new ArrayList<>();
            variants.forEach(v -> perCall.add(new ArrayList<>()));
            for (int r = 0; r < rounds + 5; r++) {
                for (int v = 0; v < variants.size(); v++) {
                    long s = System.nanoTime();
                    variants.get(v).run();
                    if (r >= 5) {
                        perCall.get(v).add((System.nanoTime() - s) / (double) callsPerRound);
                    }
                }
            }
            double withWatchdog = median(perCall.get(0));
            double withoutWatchdog = median(perCall.get(1));
            double rawNs = median(perCall.get(3));
            report("condition via runtime, sandboxed, watchdog on", withWatchdog, "ns");
            report("condition via runtime, sandboxed, no watchdog", withoutWatchdog, "ns");
            report("condition via runtime, trusted, watchdog on", median(perCall.get(2)), "ns");
            report("raw Value.execute + asBoolean of the same function (floor)", rawNs, "ns");
            report("watchdog overhead per call (on - off)", withWatchdog - withoutWatchdog, "ns");
            report("runtime overhead per call over raw (on - raw)", withWatchdog - rawNs, "ns");
            double trivialOn = median(perCall.get(4));
            double trivialOff = median(perCall.get(5));
            report("condition `true`, watchdog on", trivialOn, "ns");
            report("condition `true`, no watchdog", trivialOff, "ns");
            report("watchdog overhead per call, trivial condition (on - off)", trivialOn - trivialOff, "ns");
            // A session's run enters the runtime's confinement once, so its calls skip the compare-and-set.
            report("condition via runtime, sandboxed, watchdog on, thread inside (a session's run)", median(perCall.get(6)), "ns");
            report("runtime overhead per call over raw, thread inside (on inside - raw)", median(perCall.get(6)) - rawNs, "ns");
            report("condition `true`, no watchdog, thread inside (a session's run)", median(perCall.get(7)), "ns");
        }

        // Last: the snapshot runtimes run JavaScript the others never run, which would change how the JIT
        // compiles GraalJS's interpreter for the per-call figures above.
        List<Double> laterWithSnapshots = new ArrayList<>();
        for (int i = 0; i < 50; i++) {
            long s = System.nanoTime();
            new GraalScriptRuntime(ScriptPolicy.sandboxed().withSnapshots(true)).close();
            if (i >= 20) {
                laterWithSnapshots.add((System.nanoTime() - s) / 1e6);
            }
        }
        report("later sandboxed runtime with snapshots (median of 30 after 20, incl. close)", median(laterWithSnapshots), "ms");
    }

    private static Runnable condition(GraalScriptRuntime js, String condition, int calls) {
        return PerCallVariants.condition(js, condition, calls);
    }

    /** The calls made by a thread already inside the runtime's confinement, as a session's run is. */
    private static Runnable inside(GraalScriptRuntime js, Runnable calls) {
        return () -> {
            boolean entered = js.confinement().enter();
            try {
                calls.run();
            } finally {
                js.confinement().leave(entered);
            }
        };
    }

    private static Runnable rawExecute(Context context, int calls) {
        context.eval("js", INIT);
        Value f = context.eval("js", "(function($this){ return (" + CONDITION + "\n); })");
        Value self = context.eval("js", "({ready: true})");
        return () -> {
            int trues = 0;
            for (int i = 0; i < calls; i++) {
                if (f.execute(self).asBoolean()) {
                    trues++;
                }
            }
            if (trues != calls) {
                throw new IllegalStateException("condition was not true");
            }
        };
    }

    private static double median(List<Double> values) {
        List<Double> sorted = new ArrayList<>(values);
        Collections.sort(sorted);
        int n = sorted.size();
        return n % 2 == 1 ? sorted.get(n / 2) : (sorted.get(n / 2 - 1) + sorted.get(n / 2)) / 2;
    }

    private static void report(String what, double value, String unit) {
        System.out.printf("%-75s %10.1f %s%n", what, value, unit);
    }
}
