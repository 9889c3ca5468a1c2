package org.reknit.experiment;

/**
 * One generated trial: the model, the scenario that disturbs it once, the same scenario without the
 * event (the undisturbed run must succeed), and what the generator meant to happen.
 * {@code goalTaskId} is the root task; {@code name} is the file stem, {@code trial-<index>}.
 */
public record GeneratedTrial(Shape shape, double level, int trialIndex, long seed, String goalTaskId,
                             String modelXml, String scenarioJson, String undisturbedScenarioJson,
                             Disturbance disturbance, int taskCount, int primitiveCount, int operatorCount) {

    public String name() {
        return "trial-" + trialIndex;
    }

    public TrialBreakdown intendedKind() {
        return disturbance.intendedKind();
    }

    /** The task whose condition the event is meant to break. */
    public String brokenTaskId() {
        return disturbance.brokenTaskId();
    }
}
