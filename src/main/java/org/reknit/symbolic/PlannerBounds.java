package org.reknit.symbolic;

/** Limits on one planner call; hitting any of them is reported as such, never as "no plan". */
public record PlannerBounds(int maxPlanLength, int maxStates, long timeoutMillis) {
    public static final PlannerBounds DEFAULT = new PlannerBounds(8, 20_000, 2_000);

    public PlannerBounds {
        if (maxPlanLength < 0) throw new IllegalArgumentException("maxPlanLength must be >= 0: " + maxPlanLength);
        if (maxStates < 1) throw new IllegalArgumentException("maxStates must be >= 1: " + maxStates);
        if (timeoutMillis < 1) throw new IllegalArgumentException("timeoutMillis must be >= 1: " + timeoutMillis);
    }

    public static PlannerBounds defaults() {
        return DEFAULT;
    }
}
