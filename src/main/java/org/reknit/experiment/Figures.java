package org.reknit.experiment;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.ToDoubleFunction;

/** The two figures of the paper's Figure 7, drawn from the aggregates: one line per shape. */
public final class Figures {
    public static final String REPAIR_RATE_FILE = "figure-7a-repair-rate.svg";
    public static final String CANDIDATE_SOLVE_FILE = "figure-7b-candidate-solve-rate.svg";

    private Figures() { }

    public static String repairRate(List<Aggregate> aggregates) {
        return LineChartSvg.render("(a) Breakdowns repaired", "symbolic knowledge level p", "breakdowns repaired",
                series(aggregates, Aggregate::repairShare));
    }

    public static String candidateSolveRate(List<Aggregate> aggregates) {
        return LineChartSvg.render("(b) Candidate goals solved", "symbolic knowledge level p",
                "candidate goals solved by the planner", series(aggregates, Aggregate::candidateSolveShare));
    }

    static List<LineChartSvg.Series> series(List<Aggregate> aggregates, ToDoubleFunction<Aggregate> value) {
        Map<String, List<LineChartSvg.Point>> byShape = new LinkedHashMap<>();
        for (Aggregate a : aggregates) {
            byShape.computeIfAbsent(a.shape().toString(), k -> new ArrayList<>())
                    .add(new LineChartSvg.Point(a.level(), value.applyAsDouble(a)));
        }
        List<LineChartSvg.Series> out = new ArrayList<>();
        byShape.forEach((shape, points) -> {
            List<LineChartSvg.Point> sorted = new ArrayList<>(points);
            sorted.sort((p, q) -> Double.compare(p.x(), q.x()));
            out.add(new LineChartSvg.Series(shape, sorted));
        });
        return out;
    }
}
