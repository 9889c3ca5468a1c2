package org.reknit.engine.bench;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;

import org.reknit.engine.Engine;
import org.reknit.engine.EngineOptions;
import org.reknit.engine.StepResult;
import org.reknit.model.TaskClass;
import org.reknit.model.load.LoadResult;
import org.reknit.model.load.ModelLoader;
import org.reknit.script.CompiledScript;
import org.reknit.script.GraalScriptRuntime;
import org.reknit.script.ScriptMode;
import org.reknit.script.ScriptPolicy;
import org.reknit.trace.EventStream;

/**
 * Figures for docs/ENGINE.md: the median cost of one {@link Engine#step()} on balanced trees of growing size
 * (bare and scripted leaves), and of one condition evaluation. The machine is shared, so every figure is a
 * median over rounds and the interesting number is the ratio between sizes, not the absolute time.
 * Usage: EngineBench [ROUNDS] [BRANCHING] [DEPTHS...]   (defaults 5, 4, depths 3 4 5 6)
 */
public final class EngineBench {
    private EngineBench() { }

    public static void main(String[] args) {
        int rounds = args.length > 0 ? Integer.parseInt(args[0]) : 5;
        int branching = args.length > 1 ? Integer.parseInt(args[1]) : 4;
        int[] depths = args.length > 2 ? Arrays.stream(args, 2, args.length).mapToInt(Integer::parseInt).toArray()
                : new int[]{3, 4, 5, 6};
        System.out.printf("engine step cost, balanced trees, branching %d, %d rounds (medians)%n", branching, rounds);
        System.out.printf("%-9s %7s %7s | %12s %12s | %12s %12s %10s%n", "leaves", "nodes", "steps",
                "bare us/step", "ratio", "script us/st", "ratio", "conds/step");
        warmUp(branching);
        double bareBase = 0;
        double scriptBase = 0;
        for (int depth : depths) {
            Run bare = median(rounds, branching, depth, false);
            Run scripted = median(rounds, branching, depth, true);
            if (bareBase == 0) {
                bareBase = bare.microsPerStep;
                scriptBase = scripted.microsPerStep;
            }
            System.out.printf("%-9d %7d %7d | %12.2f %12.2f | %12.2f %12.2f %10.2f%n", (int) Math.pow(branching, depth),
                    TreeModels.nodes(branching, depth), bare.steps, bare.microsPerStep, bare.microsPerStep / bareBase,
                    scripted.microsPerStep, scripted.microsPerStep / scriptBase, scripted.conditionsPerStep);
        }
        System.out.printf("%nengine step cost, one recipe of N primitive steps (medians)%n");
        System.out.printf("%-9s %7s %7s | %12s %12s | %12s %12s %10s%n", "N", "nodes", "steps",
                "bare us/step", "ratio", "script us/st", "ratio", "conds/step");
        bareBase = 0;
        for (int width : new int[]{64, 256, 1024, 4096}) {
            Run bare = median(rounds, () -> TreeModels.wide(width, false));
            Run scripted = median(rounds, () -> TreeModels.wide(width, true));
            if (bareBase == 0) {
                bareBase = bare.microsPerStep;
                scriptBase = scripted.microsPerStep;
            }
            System.out.printf("%-9d %7d %7d | %12.2f %12.2f | %12.2f %12.2f %10.2f%n", width, width + 1, bare.steps,
                    bare.microsPerStep, bare.microsPerStep / bareBase, scripted.microsPerStep,
                    scripted.microsPerStep / scriptBase, scripted.conditionsPerStep);
        }
        System.out.printf("one condition evaluation (compiled, through ScriptRuntime.condition): %.3f us (median)%n",
                conditionMicros(rounds));
    }

    record Run(int steps, double microsPerStep, double conditionsPerStep) { }

    private static void warmUp(int branching) {
        // The JIT must have compiled the engine before the first size is timed, or that size looks slow.
        int depth = Math.max(1, (int) Math.round(Math.log(1000) / Math.log(branching)));
        for (int i = 0; i < 4; i++) {
            once(branching, depth, false);
            once(branching, depth, true);
        }
    }

    private static Run median(int rounds, int branching, int depth, boolean scripted) {
        return median(rounds, () -> TreeModels.balanced(branching, depth, scripted));
    }

    private static Run median(int rounds, java.util.function.Supplier<String> model) {
        List<Run> runs = new ArrayList<>();
        for (int i = 0; i < rounds; i++) runs.add(once(model.get()));
        runs.sort((a, b) -> Double.compare(a.microsPerStep, b.microsPerStep));
        return runs.get(runs.size() / 2);
    }

    /** Runs the whole tree; the figure is the median over its steps, so load and init time do not count. */
    private static Run once(int branching, int depth, boolean scripted) {
        return once(TreeModels.balanced(branching, depth, scripted));
    }

    private static Run once(String xml) {
        LoadResult loaded = new ModelLoader().loadString("tree.xml", xml);
        if (!loaded.ok()) throw new IllegalStateException(loaded.diagnostics().toString());
        try (GraalScriptRuntime rt = new GraalScriptRuntime(ScriptPolicy.sandboxed())) {
            EngineOptions options = new EngineOptions(null, null, Integer.MAX_VALUE, 10);
            Engine engine = new Engine(loaded.modelSet(), rt, new EventStream(), options);
            engine.runInitScripts();
            TaskClass goal = loaded.modelSet().findById("T");
            engine.start(goal, Map.of());
            List<Long> times = new ArrayList<>();
            while (true) {
                long t0 = System.nanoTime();
                StepResult r = engine.step();
                long t = System.nanoTime() - t0;
                if (!(r instanceof StepResult.Executed) && !(r instanceof StepResult.Progressed)) {
                    if (!(r instanceof StepResult.Finished f) || !f.achieved()) throw new IllegalStateException("run ended " + r);
                    break;
                }
                times.add(t);
            }
            times.sort(null);
            double median = times.get(times.size() / 2) / 1000.0;
            return new Run(times.size(), median, engine.conditionsEvaluated() / (double) times.size());
        }
    }

    private static double conditionMicros(int rounds) {
        try (GraalScriptRuntime rt = new GraalScriptRuntime(ScriptPolicy.sandboxed())) {
            rt.runGlobal("var world = { count: 1 };", "bench");
            CompiledScript cs = rt.compile("world.count >= 0 && $this.x === undefined", ScriptMode.EXPRESSION,
                    List.of("$this"), "bench condition");
            Object self = rt.newObject();
            int calls = 20_000;
            List<Double> medians = new ArrayList<>();
            for (int r = 0; r < rounds + 2; r++) {
                long[] t = new long[calls];
                for (int i = 0; i < calls; i++) {
                    long t0 = System.nanoTime();
                    rt.condition(cs, self);
                    t[i] = System.nanoTime() - t0;
                }
                Arrays.sort(t);
                if (r >= 2) medians.add(t[calls / 2] / 1000.0);
            }
            medians.sort(null);
            return medians.get(medians.size() / 2);
        }
    }
}
