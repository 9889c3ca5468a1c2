package org.reknit.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;
import org.reknit.symbolic.GroundAction;
import org.reknit.symbolic.PlanResult;
import org.reknit.symbolic.PlannerBounds;
import org.reknit.symbolic.PlanningProblem;
import org.reknit.symbolic.Problems;

class SurveyPlannerTest {
    private final AtomicInteger calls = new AtomicInteger();
    private PlannerBounds lastBounds;

    /** Answers FOUND with one step while {@code found}, else stops on the clock. */
    private SurveyPlanner planner(boolean[] found) {
        return new SurveyPlanner((problem, bounds) -> {
            calls.incrementAndGet();
            lastBounds = bounds;
            return found[0]
                    ? new PlanResult(PlanResult.Status.FOUND, List.of(new GroundAction("open", List.of("door1"))), 2, 10, "")
                    : new PlanResult(PlanResult.Status.LIMIT_TIME, List.of(), 7, 10, "timed out");
        }, new PlannerBounds(8, 2_000, 2_000));
    }

    @Test
    void answersAreRememberedExceptThoseTheClockEnded() {
        boolean[] found = {false};
        SurveyPlanner survey = planner(found);
        PlanningProblem door = Problems.door();
        survey.plan(door, PlannerBounds.DEFAULT);
        survey.plan(door, PlannerBounds.DEFAULT);
        assertEquals(2, calls.get(), "a clock-ended answer is asked again");
        assertEquals(2, survey.clockStops());
        found[0] = true;
        survey.plan(door, PlannerBounds.DEFAULT);
        survey.plan(door, new PlannerBounds(8, 2_000, 2_000)); // surveying now: the survey bounds, a new key
        survey.plan(door, new PlannerBounds(8, 2_000, 2_000));
        assertEquals(4, calls.get(), "a found answer is remembered");
        assertEquals(2, survey.clockStops());
        survey.reset();
        assertEquals(0, survey.clockStops());
    }

    @Test
    void afterAPlanIsFoundTheSurveyBoundsApply() {
        boolean[] found = {true};
        SurveyPlanner survey = planner(found);
        survey.plan(Problems.door(), PlannerBounds.DEFAULT);
        assertEquals(PlannerBounds.DEFAULT, lastBounds);
        survey.plan(Problems.doors(2), PlannerBounds.DEFAULT);
        assertEquals(new PlannerBounds(8, 2_000, 2_000), lastBounds);
        survey.repairStarted();
        survey.plan(Problems.doors(3), PlannerBounds.DEFAULT);
        assertEquals(PlannerBounds.DEFAULT, lastBounds, "a new repair decides with its own bounds");
    }
}
