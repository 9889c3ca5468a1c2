package org.reknit.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import java.util.function.Supplier;
import org.reknit.scenario.RepairSettings;
import org.reknit.experiment.Aggregate;
import org.reknit.experiment.Experiment;
import org.reknit.experiment.ExperimentBounds;
import org.reknit.experiment.ExperimentConfig;
import org.reknit.experiment.ExperimentResults;
import org.reknit.experiment.TrialProgress;
import org.reknit.experiment.ProgressBar;
import org.reknit.experiment.ResultFiles;
import org.reknit.experiment.Shape;
import org.reknit.experiment.Shard;
import org.reknit.experiment.TrialRunner;
import org.reknit.experiment.TrialRunners;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Spec;

/**
 * {@code reknit experiment}: the paper's evaluation on synthetic models (docs/EVALUATION.md). Exit codes:
 * 0 done, 2 bad options, 3 the experiment could not run (no runner, or results could not be written).
 * Trials that fail one by one do not change the exit code; they are counted as errors in the results.
 */
@Command(name = "experiment", mixinStandardHelpOptions = true,
        description = "Run the synthetic-model repair experiment (shapes x symbolic levels x trials) and write "
                + "CSV, JSON and SVG figures.")
public final class ExperimentCommand implements Callable<Integer> {
    static final int EXIT_CANNOT_RUN = ExitCodes.INTERNAL_ERROR;

    @Spec
    CommandSpec spec;

    @Option(names = "--shapes", split = ",", paramLabel = "RxSxD",
            description = "Model shapes: recipes x steps x depth (default: ${DEFAULT-VALUE}).", defaultValue = "3x3x3,1x5x4")
    List<String> shapes;

    @Option(names = "--levels", split = ",", paramLabel = "P",
            description = "Symbolic knowledge levels in [0,1] (default: ${DEFAULT-VALUE}).",
            defaultValue = "0,0.25,0.5,0.75,1")
    List<Double> levels;

    @Option(names = "--trials", description = "Trials per shape and level (default: ${DEFAULT-VALUE}).",
            defaultValue = "1000")
    int trials;

    @Option(names = "--seed", description = "Master seed (default: ${DEFAULT-VALUE}).", defaultValue = "1")
    long seed;

    @Option(names = "--out", required = true, paramLabel = "DIR", description = "Directory for the results.")
    Path out;

    @Mixin
    RepairBoundsOptions bounds = new RepairBoundsOptions();

    @Option(names = "--write-models", description = "Also write each trial's model and scenario under DIR/models.")
    boolean writeModels;

    @Option(names = "--threads", defaultValue = "2", description = "Worker threads, one runner each (default: ${DEFAULT-VALUE}).")
    int threads;

    @Option(names = "--shard", paramLabel = "K/N", defaultValue = "1/1",
            description = "Run only shard K of N: the trials whose index is K-1 modulo N, at every point; "
                    + "join the N result folders with `reknit merge` (default: ${DEFAULT-VALUE}, the whole run).")
    String shard;

    /** Trials as they end, one CSV row each; removed once the full results are written. */
    static final String PARTIAL_TRIALS = "trials.partial.csv";

    private final Supplier<Supplier<TrialRunner>> runnerFactory;
    private final Supplier<TrialProgress> progressFactory;

    public ExperimentCommand() {
        this(TrialRunners::pipeline, ProgressBar::onStderr);
    }

    /** With other runners and progress output (tests, other front ends). */
    public ExperimentCommand(Supplier<Supplier<TrialRunner>> runnerFactory, Supplier<TrialProgress> progressFactory) {
        this.runnerFactory = runnerFactory;
        this.progressFactory = progressFactory;
    }

    @Override
    public Integer call() {
        ExperimentConfig config = config();
        PrintWriter err = spec.commandLine().getErr();
        PrintWriter stdout = spec.commandLine().getOut();
        ExperimentResults results;
        Path partial = out.resolve(PARTIAL_TRIALS);
        try (PartialTrials sink = PartialTrials.open(partial)) {
            results = new Experiment(config, runnerFactory.get(), progressFactory.get(), sink::append).run();
        } catch (UnsupportedOperationException e) {
            err.println("reknit experiment: cannot run trials: " + e.getMessage());
            err.flush();
            return EXIT_CANNOT_RUN;
        } catch (IOException | java.io.UncheckedIOException e) {
            err.println("reknit experiment: cannot write results to " + out + ": " + e.getMessage());
            err.flush();
            return EXIT_CANNOT_RUN;
        } catch (OutOfMemoryError e) {
            // The launcher bounds the heap to what the paper's shapes need (docs/EVALUATION.md): bigger shapes
            // or more threads need more, which is the user's call, not a defect.
            err.println(String.format(Locale.ROOT, "reknit experiment: out of memory with a heap of at most %d MB "
                    + "(%d threads); give it more, e.g. REKNIT_HEAP=4g scripts/reknit experiment ..., or java -Xmx4g "
                    + "-jar ..., or use fewer --threads; the trials done so far are in %s",
                    Runtime.getRuntime().maxMemory() >> 20, threads, partial));
            err.flush();
            return EXIT_CANNOT_RUN;
        }
        try {
            List<Path> written = ResultFiles.write(out, results);
            java.nio.file.Files.deleteIfExists(partial);
            for (Aggregate a : results.aggregates()) stdout.println(summary(a));
            stdout.println("wrote " + written.size() + " files to " + out + String.format(Locale.ROOT,
                    " (%d trials in %.1f s)", results.records().size(), results.wallSeconds()));
            stdout.flush();
        } catch (IOException e) {
            err.println("reknit experiment: cannot write results to " + out + ": " + e.getMessage());
            err.flush();
            return EXIT_CANNOT_RUN;
        }
        return 0;
    }

    private ExperimentConfig config() {
        List<Shape> parsed = new ArrayList<>();
        for (String s : shapes) {
            try {
                parsed.add(Shape.parse(s));
            } catch (IllegalArgumentException e) {
                throw bad("--shapes: " + e.getMessage());
            }
        }
        for (double level : levels) {
            if (!(level >= 0 && level <= 1)) throw bad("--levels: each level must be in [0, 1], got " + level);
        }
        if (trials < 1) throw bad("--trials must be at least 1, got " + trials);
        if (threads < 1) throw bad("--threads must be at least 1, got " + threads);
        RepairSettings settings;
        try {
            settings = bounds.over(RepairSettings.DEFAULT, true, null);
        } catch (IllegalArgumentException e) {
            throw bad(e.getMessage());
        }
        Shard share;
        try {
            share = Shard.parse(shard);
        } catch (IllegalArgumentException e) {
            throw bad("--shard: " + e.getMessage());
        }
        ExperimentBounds limits = new ExperimentBounds(settings.maxPlanLength(), settings.maxStates(),
                settings.plannerTimeoutMillis(), settings.maxRepairs());
        return new ExperimentConfig(parsed, levels, trials, seed, limits, threads,
                writeModels ? out.resolve("models") : null, share);
    }

    private ParameterException bad(String message) {
        return new ParameterException(spec.commandLine(), message);
    }

    private static String summary(Aggregate a) {
        return String.format(Locale.ROOT, "%-7s p=%-5s repaired %s of %d breakdowns, candidates solved %s, errors %d",
                a.shape(), trim(a.level()), percent(a.repairShare()), a.breakdowns(),
                percent(a.candidateSolveShare()), a.errors());
    }

    private static String trim(double level) {
        return String.format(Locale.ROOT, "%s", level).replaceAll("\\.0$", "");
    }

    private static String percent(double share) {
        return Double.isNaN(share) ? "-" : String.format(Locale.ROOT, "%.1f%%", share * 100);
    }
}
