package org.reknit.experiment;

import java.util.List;
import java.util.StringJoiner;

/** The two CSV tables: one row per trial, one row per point. Fields are RFC 4180 quoted when needed. */
public final class ResultsCsv {
    private ResultsCsv() { }

    public static String trials(List<TrialRecord> records) {
        StringBuilder out = new StringBuilder(trialsHeader());
        for (TrialRecord r : records) out.append(trialRow(r));
        return out.toString();
    }

    /** The header line of {@link #trials}, with its line end. */
    public static String trialsHeader() {
        StringBuilder out = new StringBuilder();
        row(out, "shape", "level", "trial", "seed", "intended_kind", "intended_task", "event", "tasks", "operators",
                "observed_kind", "repaired", "goal_succeeded", "candidates", "candidates_solved", "goal_distance",
                "plan_length", "superseded", "repair_ms", "wall_ms", "clock_stops", "error");
        return out.toString();
    }

    /** One trial's line of {@link #trials}, with its line end. */
    public static String trialRow(TrialRecord r) {
        StringBuilder out = new StringBuilder();
        {
            TrialOutcome o = r.outcome();
            row(out, r.shape().toString(), SyntheticModelGenerator.levelText(r.level()), String.valueOf(r.trialIndex()),
                    String.valueOf(r.seed()), r.intendedKind().label(), nullable(r.intendedTask()),
                    nullable(r.eventAnchor()), String.valueOf(r.taskCount()), String.valueOf(r.operatorCount()),
                    o.ran() ? o.breakdown().label() : "", String.valueOf(o.repaired()), String.valueOf(o.goalSucceeded()),
                    String.valueOf(o.candidates()), String.valueOf(o.candidatesSolved()),
                    o.goalDistance() == null ? "" : o.goalDistance().toString(), String.valueOf(o.planLength()),
                    String.valueOf(o.supersededSteps()), Numbers.fixed(o.repairMillis(), 3),
                    Numbers.fixed(r.wallMillis(), 3), String.valueOf(o.clockStops()), nullable(o.error()));
        }
        return out.toString();
    }

    public static String aggregates(List<Aggregate> aggregates) {
        StringBuilder out = new StringBuilder();
        row(out, "shape", "level", "trials", "errors", "breakdowns", "repaired", "repair_share", "goal_succeeded",
                "goal_success_share", "candidates", "candidates_solved", "candidate_solve_share", "mean_candidates",
                "mean_distance", "mean_plan_length", "mean_superseded", "repair_ms_median", "repair_ms_p95",
                "observed_precondition", "observed_applicability", "observed_postcondition", "observed_none",
                "intended_precondition", "intended_applicability", "intended_postcondition", "as_intended",
                "mean_wall_ms", "clock_stops");
        for (Aggregate a : aggregates) {
            row(out, a.shape().toString(), SyntheticModelGenerator.levelText(a.level()), String.valueOf(a.trials()),
                    String.valueOf(a.errors()), String.valueOf(a.breakdowns()), String.valueOf(a.repaired()),
                    Numbers.fixed(a.repairShare(), 4), String.valueOf(a.goalSucceeded()),
                    Numbers.fixed(a.goalSuccessShare(), 4), String.valueOf(a.candidates()),
                    String.valueOf(a.candidatesSolved()), Numbers.fixed(a.candidateSolveShare(), 4),
                    Numbers.fixed(a.meanCandidates(), 3), Numbers.fixed(a.meanDistance(), 3),
                    Numbers.fixed(a.meanPlanLength(), 3), Numbers.fixed(a.meanSuperseded(), 3),
                    Numbers.fixed(a.repairMillisMedian(), 3), Numbers.fixed(a.repairMillisP95(), 3),
                    String.valueOf(a.observed(TrialBreakdown.PRECONDITION)),
                    String.valueOf(a.observed(TrialBreakdown.APPLICABILITY)),
                    String.valueOf(a.observed(TrialBreakdown.POSTCONDITION)),
                    String.valueOf(a.observed(TrialBreakdown.NONE)),
                    String.valueOf(a.intended(TrialBreakdown.PRECONDITION)),
                    String.valueOf(a.intended(TrialBreakdown.APPLICABILITY)),
                    String.valueOf(a.intended(TrialBreakdown.POSTCONDITION)),
                    String.valueOf(a.asIntended()), Numbers.fixed(a.meanWallMillis(), 3), String.valueOf(a.clockStops()));
        }
        return out.toString();
    }

    private static String nullable(String s) {
        return s == null ? "" : s;
    }

    private static void row(StringBuilder out, String... fields) {
        StringJoiner line = new StringJoiner(",");
        for (String f : fields) line.add(quote(f));
        out.append(line).append('\n');
    }

    static String quote(String field) {
        if (field.indexOf(',') < 0 && field.indexOf('"') < 0 && field.indexOf('\n') < 0 && field.indexOf('\r') < 0) {
            return field;
        }
        return '"' + field.replace("\"", "\"\"") + '"';
    }
}
