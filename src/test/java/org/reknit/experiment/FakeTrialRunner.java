package org.reknit.experiment;

import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * A stand-in for the real pipeline: it reports the intended breakdown, and repairs a trial exactly when
 * a number derived from the seed is below the level, so repair shares rise with the level. It fails on
 * request for one trial index, to exercise error handling.
 */
final class FakeTrialRunner implements TrialRunner {
    static final AtomicInteger CREATED = new AtomicInteger();
    static final AtomicInteger CLOSED = new AtomicInteger();
    static final Set<String> THREADS = ConcurrentHashMap.newKeySet();

    private final int failingTrial;
    private Thread owner;

    FakeTrialRunner(int failingTrial) {
        this.failingTrial = failingTrial;
        CREATED.incrementAndGet();
    }

    static void reset() {
        CREATED.set(0);
        CLOSED.set(0);
        THREADS.clear();
    }

    static boolean repairs(GeneratedTrial trial) {
        return Math.floorMod(trial.seed(), 100) / 100.0 < trial.level();
    }

    @Override
    public TrialOutcome run(GeneratedTrial trial, ExperimentBounds bounds) {
        if (owner == null) owner = Thread.currentThread();
        if (owner != Thread.currentThread()) throw new AssertionError("a runner was shared between threads");
        THREADS.add(Thread.currentThread().getName() + "@" + System.identityHashCode(Thread.currentThread()));
        if (trial.trialIndex() == failingTrial) throw new IllegalStateException("boom in " + trial.name());
        boolean repaired = repairs(trial);
        int solved = (int) Math.round(4 * trial.level());
        return new TrialOutcome(trial.intendedKind(), repaired, repaired, 4, solved, repaired ? 1 : null,
                repaired ? 2 : 0, 0, trial.trialIndex(), 0, null);
    }

    @Override
    public void close() {
        CLOSED.incrementAndGet();
    }
}
