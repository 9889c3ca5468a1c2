package org.reknit.experiment;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.Consumer;
import java.util.function.Supplier;

/**
 * Runs shapes x levels x trials on a few threads, each with its own runner. Trials are generated inside
 * the workers (generation is deterministic, so the order of execution does not matter) and the records
 * come back in a fixed order: by shape, then level, then trial index.
 */
public final class Experiment {
    private final ExperimentConfig config;
    private final Supplier<TrialRunner> runners;
    private final TrialProgress progress;
    private final SyntheticModelGenerator generator;
    private final Consumer<TrialRecord> onRecord;

    public Experiment(ExperimentConfig config, Supplier<TrialRunner> runners, TrialProgress progress) {
        this(config, runners, progress, r -> { });
    }

    /** {@code onRecord} gets each trial as it ends, from the worker threads, so a stopped run keeps what it did. */
    public Experiment(ExperimentConfig config, Supplier<TrialRunner> runners, TrialProgress progress,
                      Consumer<TrialRecord> onRecord) {
        this.config = config;
        this.runners = runners;
        this.progress = progress;
        this.onRecord = onRecord;
        this.generator = new SyntheticModelGenerator(config.bounds().maxRepairs());
    }

    private record Point(Shape shape, double level, int trial) { }

    /**
     * Runs every trial. A runner that cannot be created (or a worker that dies) stops the experiment:
     * the first such exception is rethrown, unwrapped.
     */
    public ExperimentResults run() {
        List<Point> work = new ArrayList<>();
        for (Shape shape : config.shapes()) {
            for (double level : config.levels()) {
                for (int t = 0; t < config.trials(); t++) {
                    if (config.shard().includes(t)) work.add(new Point(shape, level, t));
                }
            }
        }
        TrialRecord[] records = new TrialRecord[work.size()];
        AtomicInteger next = new AtomicInteger();
        AtomicInteger done = new AtomicInteger();
        AtomicBoolean stop = new AtomicBoolean();
        long start = System.nanoTime();
        progress.started(work.size());
        ExecutorService pool = Executors.newFixedThreadPool(config.threads(), r -> {
            Thread t = new Thread(r, "reknit-experiment");
            t.setDaemon(true);
            return t;
        });
        List<Future<?>> workers = new ArrayList<>();
        try {
            for (int w = 0; w < config.threads(); w++) {
                workers.add(pool.submit(() -> {
                    try (TrialRunner runner = runners.get()) {
                        for (int i = next.getAndIncrement(); i < work.size() && !stop.get(); i = next.getAndIncrement()) {
                            records[i] = runOne(runner, work.get(i));
                            onRecord.accept(records[i]);
                            progress.advanced(done.incrementAndGet());
                        }
                    } catch (RuntimeException | Error e) {
                        stop.set(true);
                        throw e;
                    }
                    return null;
                }));
            }
            for (Future<?> worker : workers) await(worker);
        } finally {
            pool.shutdownNow();
            progress.finished();
        }
        double wallSeconds = (System.nanoTime() - start) / 1e9;
        List<TrialRecord> all = Arrays.asList(records);
        return new ExperimentResults(config, all, Aggregates.byPoint(all), wallSeconds);
    }

    private TrialRecord runOne(TrialRunner runner, Point point) {
        long start = System.nanoTime();
        GeneratedTrial trial;
        try {
            trial = generator.generate(point.shape, point.level, point.trial, config.masterSeed());
            if (config.modelsDir() != null) SyntheticModelGenerator.writeTrial(modelsDir(point), trial);
        } catch (IOException | RuntimeException e) {
            return TrialRecord.ungenerated(point.shape, point.level, point.trial,
                    TrialSeeds.seed(config.masterSeed(), point.shape, point.trial), "generation failed: " + e);
        }
        TrialOutcome outcome;
        try {
            outcome = runner.run(trial, config.bounds());
            if (outcome == null) outcome = TrialOutcome.failed("the runner returned no outcome");
        } catch (RuntimeException e) {
            outcome = TrialOutcome.failed(e.toString());
        }
        return TrialRecord.of(trial, outcome, (System.nanoTime() - start) / 1e6);
    }

    private Path modelsDir(Point point) {
        return config.modelsDir().resolve(point.shape.toString())
                .resolve("p" + SyntheticModelGenerator.levelText(point.level));
    }

    private static void await(Future<?> worker) {
        try {
            worker.get();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while waiting for the trials", e);
        } catch (ExecutionException e) {
            Throwable cause = e.getCause();
            if (cause instanceof RuntimeException r) throw r;
            if (cause instanceof Error err) throw err;
            throw new IllegalStateException(cause);
        }
    }
}
