package org.reknit.repair;

import org.reknit.symbolic.PlannerBounds;

/**
 * How hard repair tries. {@code maxRepairs} bounds the repairs of one run and {@code maxNesting} how deep a
 * repair of a repair step may go, so a world that keeps undoing repairs ends "unrepaired"; {@code
 * expansionDepth} is how far candidates are looked for inside tasks not yet expanded. With {@code
 * solveEveryCandidate} the planner is also run on the candidates after the one spliced (for experiments).
 */
public record RepairOptions(boolean enabled, int maxRepairs, int maxNesting, int expansionDepth,
                            PlannerBounds bounds, boolean solveEveryCandidate) {
    public static RepairOptions defaults() {
        return new RepairOptions(true, 10, 3, 2, PlannerBounds.DEFAULT, false);
    }

    public RepairOptions withEnabled(boolean on) {
        return new RepairOptions(on, maxRepairs, maxNesting, expansionDepth, bounds, solveEveryCandidate);
    }

    public RepairOptions withSolveEveryCandidate(boolean on) {
        return new RepairOptions(enabled, maxRepairs, maxNesting, expansionDepth, bounds, on);
    }
}
