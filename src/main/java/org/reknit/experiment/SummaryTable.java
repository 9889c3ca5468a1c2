package org.reknit.experiment;

import java.util.List;

/** The aggregates as a Markdown table, ready to paste into docs/EVALUATION.md. */
public final class SummaryTable {
    private SummaryTable() { }

    public static String markdown(List<Aggregate> aggregates) {
        StringBuilder out = new StringBuilder();
        out.append("| shape | p | trials | errors | breakdowns | repaired | candidates solved | mean candidates "
                + "| mean distance | mean plan length | mean superseded | repair ms median | repair ms p95 "
                + "| kinds pre/app/post/none | as intended | ms per trial | clock stops |\n");
        out.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        for (Aggregate a : aggregates) {
            out.append("| ").append(a.shape())
                    .append(" | ").append(SyntheticModelGenerator.levelText(a.level()))
                    .append(" | ").append(a.trials())
                    .append(" | ").append(a.errors())
                    .append(" | ").append(a.breakdowns())
                    .append(" | ").append(percent(a.repairShare()))
                    .append(" | ").append(percent(a.candidateSolveShare()))
                    .append(" | ").append(dash(Numbers.fixed(a.meanCandidates(), 1)))
                    .append(" | ").append(dash(Numbers.fixed(a.meanDistance(), 2)))
                    .append(" | ").append(dash(Numbers.fixed(a.meanPlanLength(), 2)))
                    .append(" | ").append(dash(Numbers.fixed(a.meanSuperseded(), 2)))
                    .append(" | ").append(dash(Numbers.fixed(a.repairMillisMedian(), 1)))
                    .append(" | ").append(dash(Numbers.fixed(a.repairMillisP95(), 1)))
                    .append(" | ").append(a.observed(TrialBreakdown.PRECONDITION)).append('/')
                    .append(a.observed(TrialBreakdown.APPLICABILITY)).append('/')
                    .append(a.observed(TrialBreakdown.POSTCONDITION)).append('/')
                    .append(a.observed(TrialBreakdown.NONE))
                    .append(" | ").append(a.asIntended())
                    .append(" | ").append(dash(Numbers.fixed(a.meanWallMillis(), 1)))
                    .append(" | ").append(a.clockStops())
                    .append(" |\n");
        }
        return out.toString();
    }

    private static String percent(double share) {
        return Double.isNaN(share) ? "-" : Numbers.fixed(share * 100, 1) + " %";
    }

    private static String dash(String s) {
        return s.isEmpty() ? "-" : s;
    }
}
