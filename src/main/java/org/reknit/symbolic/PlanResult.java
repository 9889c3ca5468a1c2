package org.reknit.symbolic;

import java.util.List;
import java.util.Objects;

/**
 * The outcome of one planner call. {@code statesGenerated} counts distinct states the search created
 * (the initial state included); {@code micros} is the wall-clock time of the call.
 */
public record PlanResult(Status status, List<GroundAction> plan, int statesGenerated, long micros, String detail) {
    public enum Status {
        /** A plan was found (shortest for breadth-first planners) and validated by simulation. */
        FOUND,
        /** Proved: the search space was exhausted with no bound cutting it, or the goal is relaxed-unreachable. */
        NO_PLAN,
        /** Gave up: every plan would be longer than the length bound (the space was not exhausted). */
        LIMIT_LENGTH,
        /** Gave up: the bound on generated states was reached. */
        LIMIT_STATES,
        /** Gave up: the wall-clock bound was reached. */
        LIMIT_TIME
    }

    public PlanResult {
        Objects.requireNonNull(status, "status");
        plan = List.copyOf(plan);
        detail = detail == null ? "" : detail;
        if (status != Status.FOUND && !plan.isEmpty()) {
            throw new IllegalArgumentException("only a FOUND result carries a plan");
        }
    }

    public boolean found() {
        return status == Status.FOUND;
    }

    /** True when the search stopped at a bound; the answer "no plan exists" is then unknown. */
    public boolean limited() {
        return status == Status.LIMIT_LENGTH || status == Status.LIMIT_STATES || status == Status.LIMIT_TIME;
    }

    @Override
    public String toString() {
        return status + (found() ? " " + plan : "") + " (" + statesGenerated + " states, " + micros + " us"
                + (detail.isEmpty() ? "" : ", " + detail) + ")";
    }
}
