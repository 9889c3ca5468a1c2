package org.reknit.api;

import org.reknit.symbolic.PlannerBounds;

/**
 * How much repairing a run may do (spec section 6): whether to repair at all, how many repairs per run,
 * how deeply a repair step's own breakdown may be repaired in turn, and the planner's bounds per call.
 */
public record RepairSettings(boolean enabled, int maxRepairs, int maxDepth,
                             int maxPlanLength, int maxStates, long plannerTimeoutMillis) {
    public static final RepairSettings DEFAULT = new RepairSettings(true, 10, 3,
            PlannerBounds.DEFAULT.maxPlanLength(), PlannerBounds.DEFAULT.maxStates(), PlannerBounds.DEFAULT.timeoutMillis());

    public RepairSettings {
        requireAtLeast("maxRepairs", maxRepairs, 0);
        requireAtLeast("maxDepth", maxDepth, 1);
        requireAtLeast("maxPlanLength", maxPlanLength, 0);
        requireAtLeast("maxStates", maxStates, 1);
        requireAtLeast("plannerTimeoutMillis", plannerTimeoutMillis, 1);
    }

    /** The smallest value each numeric setting accepts; the parser reports values below it. */
    static long minimumOf(String key) {
        return switch (key) {
            case "maxRepairs", "maxPlanLength" -> 0;
            default -> 1;
        };
    }

    private static void requireAtLeast(String name, long value, long minimum) {
        if (value < minimum) {
            throw new IllegalArgumentException(name + " must be at least " + minimum + ", not " + value);
        }
    }

    public PlannerBounds plannerBounds() {
        return new PlannerBounds(maxPlanLength, maxStates, plannerTimeoutMillis);
    }

    public RepairSettings disabled() {
        return new RepairSettings(false, maxRepairs, maxDepth, maxPlanLength, maxStates, plannerTimeoutMillis);
    }
}
