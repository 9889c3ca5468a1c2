package org.reknit.repair.bench;

import java.io.File;
import java.lang.management.ManagementFactory;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;

import org.reknit.api.RunOptions;
import org.reknit.scenario.Scenario;
import org.reknit.scenario.ScenarioParser;
import org.reknit.api.Session;
import org.reknit.engine.Breakdown;
import org.reknit.engine.StepResult;
import org.reknit.model.load.LoadResult;
import org.reknit.model.load.ModelLoader;
import org.reknit.repair.PlannerCall;
import org.reknit.repair.RepairAttempt;
import org.reknit.repair.RepairEvents;
import org.reknit.script.GraalScriptRuntime;
import org.reknit.script.ScriptPolicy;
import org.reknit.symbolic.PrologStripsPlanner;
import org.reknit.trace.EventStream;

/**
 * Figures for docs/REPAIR.md (run by scripts/bench-repair). Modes:
 * <ul>
 *   <li>{@code warm N}: the door repair, from the breakdown to the spliced plan, N times in one warm JVM;
 *   each time a fresh session is run up to the breakdown (not timed), then only {@code Repairer.repair()} is timed;</li>
 *   <li>{@code cold [snapshots]}: one fresh JVM: the phases up to and including the first repair, each timed once;
 *   with {@code snapshots}, the runtimes are made able to be snapshot (what that costs an open);</li>
 *   <li>{@code process N JAR}: {@code java -jar JAR run} of the door as a child process, N times, and
 *   {@code java -jar JAR --version} for the JVM and command-line start alone.</li>
 * </ul>
 * The machine is shared: report medians, and compare ratios rather than absolutes.
 */
public final class RepairBench {
    private static final Path MODEL = Path.of("models", "door.xml");
    private static final Path SCENARIO = Path.of("models", "door.scenario.json");

    public static void main(String[] args) throws Exception {
        String mode = args.length > 0 ? args[0] : "warm";
        switch (mode) {
            case "warm" -> warm(args.length > 1 ? Integer.parseInt(args[1]) : 200);
            case "cold" -> cold(args.length > 1 && args[1].equals("snapshots"));
            case "process" -> process(args.length > 1 ? Integer.parseInt(args[1]) : 10,
                    args.length > 2 ? args[2] : "target/reknit-0.1.0-SNAPSHOT.jar");
            default -> throw new IllegalArgumentException("mode: warm [N] | cold [snapshots] | process [N] [JAR]");
        }
    }

    // ------------------------------------------------------------------ warm

    private static void warm(int n) {
        LoadResult loaded = new ModelLoader().load(List.of(MODEL));
        Scenario scenario = ScenarioParser.parse(SCENARIO);
        PrologStripsPlanner shared = new PrologStripsPlanner();
        int warmup = Math.max(20, n / 4);
        for (int i = 0; i < warmup; i++) {
            once(loaded, scenario, shared);
            once(loaded, scenario, null);
        }
        List<Sample> own = new ArrayList<>();
        List<Sample> reused = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            // alternate, so that both see the same machine load
            own.add(once(loaded, scenario, null));
            reused.add(once(loaded, scenario, shared));
        }
        System.out.printf(Locale.ROOT, "warm door repair, breakdown to spliced plan (Repairer.repair), %d runs after %d warm-up:%n", n, warmup);
        print("  a session's own planner (as reknit run)", own);
        print("  one planner shared by the sessions     ", reused);
    }

    /**
     * The parts of one repair: the whole call (wall clock), the state read, the planner calls, and the CPU time
     * of the calling thread during the call (GraalJS and tuProlog run on it), which a busy machine inflates less.
     */
    private record Sample(long repair, long state, long planner, long cpu) { }

    private static final java.lang.management.ThreadMXBean THREADS = ManagementFactory.getThreadMXBean();

    private static Sample once(LoadResult loaded, Scenario scenario, PrologStripsPlanner planner) {
        RunOptions options = RunOptions.defaults();
        try (Session s = planner == null ? Session.open(loaded, scenario, options) : Session.open(loaded, scenario, options, planner)) {
            EventStream.Recorder rec = new EventStream.Recorder();
            s.subscribe(rec);
            Breakdown b = toBreakdown(s);
            long c0 = THREADS.getCurrentThreadCpuTime();
            long t0 = System.nanoTime();
            RepairAttempt a = s.repairer().repair(b);
            long t1 = System.nanoTime();
            long c1 = THREADS.getCurrentThreadCpuTime();
            if (a instanceof RepairAttempt.NotRepaired no) throw new IllegalStateException("the door was not repaired: " + no.reason());
            long state = rec.of(RepairEvents.StateRead.class).get(0).micros();
            long plan = 0;
            for (PlannerCall c : a.calls()) plan += c.result() == null ? 0 : c.result().micros();
            return new Sample((t1 - t0) / 1000, state, plan, (c1 - c0) / 1000);
        }
    }

    private static Breakdown toBreakdown(Session s) {
        StepResult r = s.engine().runUntilStopped();
        if (r instanceof StepResult.BrokeDown d) return d.breakdown();
        throw new IllegalStateException("the door did not break down: " + r);
    }

    private static void print(String label, List<Sample> samples) {
        List<Long> repair = new ArrayList<>();
        List<Long> state = new ArrayList<>();
        List<Long> planner = new ArrayList<>();
        List<Long> cpu = new ArrayList<>();
        for (Sample s : samples) {
            cpu.add(s.cpu);
            repair.add(s.repair);
            state.add(s.state);
            planner.add(s.planner);
        }
        System.out.printf(Locale.ROOT, "%s: wall median %s ms (p10 %s, p90 %s); thread CPU median %s ms (p10 %s);"
                        + " medians of the parts: state read %s ms, planner %s ms%n",
                label, ms(pct(repair, 50)), ms(pct(repair, 10)), ms(pct(repair, 90)), ms(pct(cpu, 50)), ms(pct(cpu, 10)),
                ms(pct(state, 50)), ms(pct(planner, 50)));
    }

    // ------------------------------------------------------------------ cold

    /** @param snapshots whether the runtimes can be snapshot (RunOptions.withSnapshots), which costs every open */
    private static void cold(boolean snapshots) {
        long jvmStart = ManagementFactory.getRuntimeMXBean().getStartTime();
        long sinceStart = System.currentTimeMillis() - jvmStart;
        long t = System.nanoTime();
        LoadResult loaded = new ModelLoader().load(List.of(MODEL));
        Scenario scenario = ScenarioParser.parse(SCENARIO);
        long load = lap(t);
        t = System.nanoTime();
        try (GraalScriptRuntime js = new GraalScriptRuntime(ScriptPolicy.sandboxed().withSnapshots(snapshots))) {
            js.evalGlobal("1 + 1", "warm-up");
        }
        long graal = lap(t);
        t = System.nanoTime();
        PrologStripsPlanner planner = new PrologStripsPlanner();
        long prolog = lap(t);
        t = System.nanoTime();
        Session s = Session.open(loaded, scenario, RunOptions.defaults().withSnapshots(snapshots), planner);
        long open = lap(t);
        t = System.nanoTime();
        Breakdown b = toBreakdown(s);
        long toBreakdown = lap(t);
        t = System.nanoTime();
        RepairAttempt a = s.repairer().repair(b);
        long repair = lap(t);
        long plannerMicros = 0;
        for (PlannerCall c : a.calls()) plannerMicros += c.result() == null ? 0 : c.result().micros();
        t = System.nanoTime();
        String outcome = s.run().outcome().label();
        long rest = lap(t);
        s.close();
        System.out.printf(Locale.ROOT, (snapshots ? "cold with snapshots" : "cold") + " (fresh JVM): jvm start to main %d ms; load model+scenario %s ms; first GraalJS context %s ms;"
                        + " first tuProlog engine %s ms; session open %s ms; run to the breakdown %s ms; first repair %s ms"
                        + " (planner %s ms); rest of the run %s ms; %s%n",
                sinceStart, ms(load), ms(graal), ms(prolog), ms(open), ms(toBreakdown), ms(repair), ms(plannerMicros), ms(rest), outcome);
    }

    private static long lap(long startNanos) {
        return (System.nanoTime() - startNanos) / 1000;
    }

    // ------------------------------------------------------------------ process

    private static void process(int n, String jar) throws Exception {
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        List<String> run = List.of(java, "-jar", jar, "run", MODEL.toString(), "--scenario", SCENARIO.toString());
        List<String> version = List.of(java, "-jar", jar, "--version");
        time(run, 1);
        List<Long> runs = new ArrayList<>();
        List<Long> versions = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            runs.add(time(run, 0));
            versions.add(time(version, 0));
        }
        System.out.printf(Locale.ROOT, "process, %d runs: `reknit run door` median %s ms (min %s, max %s); `reknit --version` median %s ms"
                        + " (JVM + command line only)%n",
                n, ms(pct(runs, 50)), ms(Collections.min(runs)), ms(Collections.max(runs)), ms(pct(versions, 50)));
    }

    private static long time(List<String> command, int expectExit) throws Exception {
        long t = System.nanoTime();
        Process p = new ProcessBuilder(command).redirectOutput(ProcessBuilder.Redirect.DISCARD)
                .redirectError(ProcessBuilder.Redirect.INHERIT).directory(new File(".")).start();
        int code = p.waitFor();
        long micros = lap(t);
        if (expectExit == 0 && code != 0) throw new IllegalStateException(String.join(" ", command) + " exited " + code);
        return micros;
    }

    // ------------------------------------------------------------------ numbers

    private static long pct(List<Long> values, int p) {
        List<Long> v = new ArrayList<>(values);
        Collections.sort(v);
        int i = (int) Math.round((p / 100.0) * (v.size() - 1));
        return v.get(i);
    }

    private static String ms(long micros) {
        return String.format(Locale.ROOT, "%.2f", micros / 1000.0);
    }
}
