package org.reknit.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class AggregatesTest {
    private static final Shape SHAPE = Shape.parse("3x3x3");

    private static TrialRecord record(int index, TrialBreakdown intended, TrialOutcome outcome, double wall) {
        return new TrialRecord(SHAPE, 0.5, index, index, intended, "T" + index, "before T" + index, 40, 20,
                outcome, wall);
    }

    private static TrialOutcome repaired(TrialBreakdown kind, int candidates, int solved, int distance, int plan,
                                         int superseded, double ms) {
        return new TrialOutcome(kind, true, true, candidates, solved, distance, plan, superseded, ms, 1, null);
    }

    private static TrialOutcome unrepaired(TrialBreakdown kind, int candidates, double ms) {
        return new TrialOutcome(kind, false, false, candidates, 0, null, 0, 0, ms, 2, null);
    }

    /** Six trials: three repaired, one unrepaired, one that did not break, one error. */
    private static List<TrialRecord> handChecked() {
        List<TrialRecord> r = new ArrayList<>();
        r.add(record(0, TrialBreakdown.PRECONDITION, repaired(TrialBreakdown.PRECONDITION, 4, 2, 1, 2, 0, 10), 100));
        r.add(record(1, TrialBreakdown.APPLICABILITY, repaired(TrialBreakdown.APPLICABILITY, 6, 3, 2, 1, 1, 30), 200));
        r.add(record(2, TrialBreakdown.POSTCONDITION, repaired(TrialBreakdown.PRECONDITION, 2, 2, 3, 3, 2, 20), 300));
        r.add(record(3, TrialBreakdown.PRECONDITION, unrepaired(TrialBreakdown.PRECONDITION, 8, 40), 400));
        r.add(record(4, TrialBreakdown.APPLICABILITY,
                new TrialOutcome(TrialBreakdown.NONE, false, true, 0, 0, null, 0, 0, 0, 0, null), 500));
        r.add(record(5, TrialBreakdown.PRECONDITION, TrialOutcome.failed("engine crashed"), 600));
        return r;
    }

    @Test
    void sharesMeansAndQuantilesOfAHandCheckedPoint() {
        Aggregate a = Aggregates.of(handChecked());
        assertEquals(6, a.trials());
        assertEquals(1, a.errors());
        assertEquals(4, a.breakdowns());
        assertEquals(3, a.repaired());
        assertEquals(0.75, a.repairShare(), 1e-12);
        assertEquals(4, a.goalSucceeded());
        assertEquals(0.8, a.goalSuccessShare(), 1e-12);
        assertEquals(20, a.candidates());
        assertEquals(7, a.candidatesSolved());
        assertEquals(0.35, a.candidateSolveShare(), 1e-12);
        assertEquals(5.0, a.meanCandidates(), 1e-12);
        assertEquals(2.0, a.meanDistance(), 1e-12);
        assertEquals(2.0, a.meanPlanLength(), 1e-12);
        assertEquals(1.0, a.meanSuperseded(), 1e-12);
        assertEquals(25.0, a.repairMillisMedian(), 1e-12, "mean of the middle two of 10, 20, 30, 40");
        assertEquals(40.0, a.repairMillisP95(), 1e-12);
        assertEquals(3, a.observed(TrialBreakdown.PRECONDITION));
        assertEquals(1, a.observed(TrialBreakdown.APPLICABILITY));
        assertEquals(0, a.observed(TrialBreakdown.POSTCONDITION));
        assertEquals(1, a.observed(TrialBreakdown.NONE));
        assertEquals(3, a.intended(TrialBreakdown.PRECONDITION));
        assertEquals(2, a.intended(TrialBreakdown.APPLICABILITY));
        assertEquals(1, a.intended(TrialBreakdown.POSTCONDITION));
        assertEquals(3, a.asIntended());
        assertEquals(350.0, a.meanWallMillis(), 1e-12);
        assertEquals(5, a.clockStops(), "1 per repaired trial, 2 for the unrepaired one, none for the others");
    }

    @Test
    void medianOfAnOddCountIsTheMiddleValue() {
        assertEquals(3.0, Aggregates.median(new double[] {5, 1, 3}), 0);
        assertEquals(2.5, Aggregates.median(new double[] {4, 1, 3, 2}), 0);
        assertTrue(Double.isNaN(Aggregates.median(new double[0])));
    }

    @Test
    void p95IsTheNearestRank() {
        double[] hundred = new double[100];
        for (int i = 0; i < 100; i++) hundred[i] = 100 - i;
        assertEquals(95.0, Aggregates.p95(hundred), 0);
        double[] twenty = new double[20];
        for (int i = 0; i < 20; i++) twenty[i] = i + 1;
        assertEquals(19.0, Aggregates.p95(twenty), 0);
        assertEquals(7.0, Aggregates.p95(new double[] {7}), 0);
        assertEquals(10.0, Aggregates.p95(new double[] {1, 2, 3, 4, 5, 6, 7, 8, 9, 10}), 0);
        assertTrue(Double.isNaN(Aggregates.p95(new double[0])));
    }

    @Test
    void aPointWithoutBreakdownsHasNoShares() {
        Aggregate a = Aggregates.of(List.of(record(0, TrialBreakdown.PRECONDITION,
                new TrialOutcome(TrialBreakdown.NONE, false, true, 0, 0, null, 0, 0, 0, 0, null), 5)));
        assertTrue(Double.isNaN(a.repairShare()));
        assertTrue(Double.isNaN(a.candidateSolveShare()));
        assertTrue(Double.isNaN(a.repairMillisMedian()));
        assertEquals(1.0, a.goalSuccessShare(), 0);
    }

    @Test
    void recordsArePooledPerShapeAndLevelInFirstSeenOrder() {
        List<TrialRecord> mixed = new ArrayList<>(handChecked());
        TrialOutcome ok = repaired(TrialBreakdown.PRECONDITION, 1, 1, 0, 1, 0, 1);
        mixed.add(new TrialRecord(SHAPE, 1.0, 0, 0, TrialBreakdown.PRECONDITION, "T1", "before T1", 1, 1, ok, 1));
        mixed.add(new TrialRecord(Shape.parse("1x5x4"), 0.5, 0, 0, TrialBreakdown.PRECONDITION, "T1", "before T1",
                1, 1, ok, 1));
        List<Aggregate> points = Aggregates.byPoint(mixed);
        assertEquals(3, points.size());
        assertEquals(6, points.get(0).trials());
        assertEquals(1.0, points.get(1).level(), 0);
        assertEquals("1x5x4", points.get(2).shape().toString());
        assertThrows(IllegalArgumentException.class, () -> Aggregates.of(mixed));
    }
}
