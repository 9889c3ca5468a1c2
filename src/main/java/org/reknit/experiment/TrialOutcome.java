package org.reknit.experiment;

/**
 * What a runner observed in one trial.
 * <ul>
 *   <li>{@code breakdown}: the kind of the first breakdown, {@code NONE} if the run did not break;</li>
 *   <li>{@code repaired}: that breakdown was repaired (a plan was found and spliced);</li>
 *   <li>{@code goalSucceeded}: the goal task succeeded in the end;</li>
 *   <li>{@code candidates}: candidate goals collected at the first breakdown;
 *       {@code candidatesSolved}: how many of them the planner solves when run on every one;</li>
 *   <li>{@code goalDistance}: the tree distance of the candidate used, null if none was;</li>
 *   <li>{@code planLength}, {@code supersededSteps}: of the spliced plan (0 when unrepaired);</li>
 *   <li>{@code repairMillis}: time spent in repair (candidate collection and planning);</li>
 *   <li>{@code clockStops}: planner calls of the trial (the repairs' and the survey's) that the clock
 *       ended rather than a plan, a proof or the state or length bound; such an answer can differ on a
 *       faster or less busy machine, so a point's results are reproducible only when it is 0;</li>
 *   <li>{@code error}: why the trial could not run, or null.</li>
 * </ul>
 */
public record TrialOutcome(TrialBreakdown breakdown, boolean repaired, boolean goalSucceeded, int candidates,
                           int candidatesSolved, Integer goalDistance, int planLength, int supersededSteps,
                           double repairMillis, int clockStops, String error) {
    public TrialOutcome {
        if (breakdown == null) throw new IllegalArgumentException("breakdown kind is required (NONE if none)");
    }

    public static TrialOutcome failed(String error) {
        return new TrialOutcome(TrialBreakdown.NONE, false, false, 0, 0, null, 0, 0, 0, 0, error);
    }

    public boolean ran() {
        return error == null;
    }

    public boolean brokeDown() {
        return ran() && breakdown != TrialBreakdown.NONE;
    }
}
