package org.reknit.experiment;

import java.util.Map;

/**
 * The summary of one point (shape x level). Shares and means are NaN when nothing counts toward them.
 * <ul>
 *   <li>{@code repairShare} = repaired / breakdowns (the paper's Figure 7a);</li>
 *   <li>{@code candidateSolveShare} = all candidates solved / all candidates, pooled over the
 *       breakdowns (Figure 7b);</li>
 *   <li>{@code meanCandidates} and the repair time quantiles are over the trials that broke down;
 *       {@code meanDistance}, {@code meanPlanLength}, {@code meanSuperseded} over the repaired ones;</li>
 *   <li>{@code observedKinds} counts the first breakdowns of the trials that ran, {@code NONE} included;
 *       {@code intendedKinds} what the generator meant; {@code asIntended} how many matched;</li>
 *   <li>{@code meanWallMillis}: wall time per trial, generation and running included;</li>
 *   <li>{@code clockStops}: planner calls ended by the clock, summed over the trials that ran (0 means
 *       the point does not depend on the machine's speed).</li>
 * </ul>
 */
public record Aggregate(Shape shape, double level, int trials, int errors, int breakdowns, int repaired,
                        double repairShare, int goalSucceeded, double goalSuccessShare, long candidates,
                        long candidatesSolved, double candidateSolveShare, double meanCandidates,
                        double meanDistance, double meanPlanLength, double meanSuperseded,
                        double repairMillisMedian, double repairMillisP95,
                        Map<TrialBreakdown, Integer> observedKinds, Map<TrialBreakdown, Integer> intendedKinds,
                        int asIntended, double meanWallMillis, long clockStops) {
    public Aggregate {
        observedKinds = Map.copyOf(observedKinds);
        intendedKinds = Map.copyOf(intendedKinds);
    }

    public int observed(TrialBreakdown kind) {
        return observedKinds.getOrDefault(kind, 0);
    }

    public int intended(TrialBreakdown kind) {
        return intendedKinds.getOrDefault(kind, 0);
    }
}
