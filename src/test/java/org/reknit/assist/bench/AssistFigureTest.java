package org.reknit.assist.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.reknit.experiment.LineChartSvg;

class AssistFigureTest {
    private static final String HEADER = "shape,trial,kind,assistant_repaired,authored_repaired,assistant_candidates,authored_candidates,"
            + "assistant_goal,authored_goal,assistant_literals,authored_literals,common_literals,error";

    @Test
    void countsOnlyTrialsThatBrokeDownAndRanInBothArms() {
        Map<String, AssistFigure.StudyCounts> c = AssistFigure.study(List.of(HEADER,
                "3x3x3,0,APPLICABILITY,true,true,1,1,false,true,1,1,1,",
                "3x3x3,1,PRECONDITION,true,true,1,1,true,true,1,1,1,",
                "3x3x3,2,POSTCONDITION,false,true,1,1,false,true,1,1,1,",
                "3x3x3,3,NONE,false,false,0,0,true,true,1,1,1,",
                "3x3x3,4,,false,false,,,false,false,0,0,0,java.lang.IllegalStateException: no load",
                "1x5x4,0,PRECONDITION,true,true,1,1,true,true,1,1,1,"));
        assertEquals(new AssistFigure.StudyCounts(3, 2, 1), c.get("3x3x3"));
        assertEquals(new AssistFigure.StudyCounts(1, 1, 1), c.get("1x5x4"));
    }

    @Test
    void theAssistantsShareIsALevelLineBesideTheHandWrittenCurve() {
        Map<String, List<AssistFigure.Level>> eval = AssistFigure.evaluation(List.of(
                "shape,level,trials,errors,breakdowns,repaired,repair_share,goal_succeeded",
                "3x3x3,0.0,10,0,10,0,0.0,0", "3x3x3,1.0,10,0,10,9,0.9,8"));
        List<LineChartSvg.Series> s = AssistFigure.series(Map.of("3x3x3", new AssistFigure.StudyCounts(4, 3, 2)), eval, true);
        assertEquals(2, s.size());
        assertEquals(List.of(0.0, 0.9), s.get(0).points().stream().map(LineChartSvg.Point::y).toList());
        assertEquals(List.of(0.75, 0.75), s.get(1).points().stream().map(LineChartSvg.Point::y).toList());
        assertTrue(s.get(1).points().get(0).lo() < 0.75 && s.get(1).points().get(0).hi() > 0.75);
        List<LineChartSvg.Series> goals = AssistFigure.series(Map.of("3x3x3", new AssistFigure.StudyCounts(4, 3, 2)), eval, false);
        assertEquals(0.5, goals.get(1).points().get(0).y());
        assertEquals(0.8, goals.get(0).points().get(1).y());
    }
}
