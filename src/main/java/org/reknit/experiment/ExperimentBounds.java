package org.reknit.experiment;

/** The limits a runner applies to each repair: plan length, states searched, planner time, repairs per run. */
public record ExperimentBounds(int maxPlanLength, int maxStates, long plannerTimeoutMillis, int maxRepairs) {
    public static final ExperimentBounds DEFAULT = new ExperimentBounds(8, 20_000, 2_000, 10);

    public ExperimentBounds {
        if (maxPlanLength < 1 || maxStates < 1 || plannerTimeoutMillis < 1 || maxRepairs < 0) {
            throw new IllegalArgumentException("bounds must be positive (max repairs may be 0): " + maxPlanLength
                    + ", " + maxStates + ", " + plannerTimeoutMillis + " ms, " + maxRepairs);
        }
    }
}
