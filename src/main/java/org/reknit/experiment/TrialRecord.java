package org.reknit.experiment;

/** One row of the results: which trial it was, what was intended, what the runner saw, and the wall time. */
public record TrialRecord(Shape shape, double level, int trialIndex, long seed, TrialBreakdown intendedKind,
                          String intendedTask, String eventAnchor, int taskCount, int operatorCount,
                          TrialOutcome outcome, double wallMillis) {

    public static TrialRecord of(GeneratedTrial trial, TrialOutcome outcome, double wallMillis) {
        return new TrialRecord(trial.shape(), trial.level(), trial.trialIndex(), trial.seed(), trial.intendedKind(),
                trial.brokenTaskId(), trial.disturbance().anchor(), trial.taskCount(), trial.operatorCount(),
                outcome, wallMillis);
    }

    /** A trial that could not even be generated. */
    static TrialRecord ungenerated(Shape shape, double level, int trialIndex, long seed, String error) {
        return new TrialRecord(shape, level, trialIndex, seed, TrialBreakdown.NONE, null, null, 0, 0,
                TrialOutcome.failed(error), 0);
    }
}
