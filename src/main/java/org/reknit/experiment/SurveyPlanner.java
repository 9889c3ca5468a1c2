package org.reknit.experiment;

import java.util.HashMap;
import java.util.List;
import java.util.Map;

import org.reknit.model.Literal;
import org.reknit.symbolic.PlanResult;
import org.reknit.symbolic.Planner;
import org.reknit.symbolic.PlannerBounds;
import org.reknit.symbolic.PlanningProblem;
import org.reknit.symbolic.SymbolicState;

/**
 * The planner of a trial. Until a usable plan is found it plans exactly as a run would; after that the
 * repair is decided and the remaining calls only survey the candidates (the candidate solve rate), so
 * they get the smaller {@code surveyBounds}: a candidate the survey gives up on counts as unsolved. A goal
 * asked again from the same state is answered from memory (synthetic trees reuse facts across conditions).
 */
final class SurveyPlanner implements Planner {
    private record Key(SymbolicState state, List<Literal> goal, PlannerBounds bounds) { }

    private final Planner planner;
    private final PlannerBounds surveyBounds;
    private final Map<Key, PlanResult> answers = new HashMap<>();
    private boolean surveying;
    private long decisionMicros;
    private long surveyMicros;
    private int repairs;
    private long firstRepairSurveyMicros = -1;
    private int clockStops;

    SurveyPlanner(Planner planner, PlannerBounds surveyBounds) {
        this.planner = planner;
        this.surveyBounds = surveyBounds;
    }

    @Override
    public PlanResult plan(PlanningProblem problem, PlannerBounds bounds) {
        long start = System.nanoTime();
        PlannerBounds used = surveying ? tighter(bounds, surveyBounds) : bounds;
        Key key = new Key(problem.initial(), problem.goal(), used);
        PlanResult result = answers.get(key);
        if (result == null) {
            result = planner.plan(problem, used);
            // A time-bounded answer depends on the moment; keep only answers that do not.
            if (result.status() != PlanResult.Status.LIMIT_TIME) answers.put(key, result);
            else clockStops++;
        }
        long micros = (System.nanoTime() - start) / 1000;
        if (surveying) surveyMicros += micros;
        else decisionMicros += micros;
        if (result.found() && !result.plan().isEmpty()) surveying = true;
        return result;
    }

    /** A new repair begins: its calls decide again until it finds a plan. */
    void repairStarted() {
        surveying = false;
        if (++repairs == 2) firstRepairSurveyMicros = surveyMicros;
    }

    /** Starts a new trial: nothing remembered, not surveying. */
    void reset() {
        answers.clear();
        surveying = false;
        decisionMicros = 0;
        surveyMicros = 0;
        repairs = 0;
        firstRepairSurveyMicros = -1;
        clockStops = 0;
    }

    /** Calls of this trial that the clock ended (repairs' and survey's alike). */
    int clockStops() {
        return clockStops;
    }

    /** Time the first repair of the trial spent on the survey, after its repair was decided. */
    long firstRepairSurveyMicros() {
        return firstRepairSurveyMicros >= 0 ? firstRepairSurveyMicros : surveyMicros;
    }

    private static PlannerBounds tighter(PlannerBounds a, PlannerBounds b) {
        return new PlannerBounds(Math.min(a.maxPlanLength(), b.maxPlanLength()), Math.min(a.maxStates(), b.maxStates()),
                Math.min(a.timeoutMillis(), b.timeoutMillis()));
    }
}
