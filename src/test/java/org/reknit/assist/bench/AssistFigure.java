package org.reknit.assist.bench;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.reknit.experiment.LineChartSvg;
import org.reknit.experiment.Wilson;

/**
 * docs/ASSIST.md's figure: for each shape, the share of breakdowns repaired (and of goals achieved) as the
 * hand-written twins grow from p = 0 to p = 1 (the evaluation's own aggregates, same seed), against the share
 * reached at p = 0 by the twins the assistant wrote without a human (the study's paired trials). The
 * assistant's share is drawn as a level line across the chart, with its 95 % Wilson interval at both ends,
 * so it can be read as "worth about the hand-written level where the lines cross".
 * Usage: AssistFigure STUDY_TRIALS_CSV OUT_DIR EVALUATION_AGGREGATES_CSV...
 */
public final class AssistFigure {
    private static final String NOTE_FORMAT = "95 %% Wilson intervals; %s";
    private static final String X = "level p of the hand-written twins";

    /** Counts of one shape in the study: breakdowns, and how many the assistant's twins repaired or saw through. */
    record StudyCounts(int breakdowns, int repaired, int goals) { }

    /** One point of the evaluation: breakdowns, repaired and goals achieved at a level. */
    record Level(double level, int breakdowns, int repaired, int goals) { }

    public static void main(String[] args) throws IOException {
        Map<String, StudyCounts> study = study(Files.readAllLines(Path.of(args[0])));
        Path out = Path.of(args[1]);
        Map<String, List<Level>> evaluation = new LinkedHashMap<>();
        for (int i = 2; i < args.length; i++) evaluation(Files.readAllLines(Path.of(args[i]))).forEach(evaluation::putIfAbsent);
        Files.createDirectories(out);
        write(out, "assist-figure-a-repaired", "(a) Breakdowns repaired", "breakdowns repaired", study, evaluation, true);
        write(out, "assist-figure-b-goal", "(b) Goals achieved after a breakdown", "goals achieved", study, evaluation, false);
    }

    private static void write(Path out, String file, String title, String yLabel, Map<String, StudyCounts> study,
                              Map<String, List<Level>> evaluation, boolean repaired) throws IOException {
        List<LineChartSvg.Series> series = series(study, evaluation, repaired);
        String note = String.format(Locale.ROOT, NOTE_FORMAT, trialsNote(study, evaluation));
        Files.writeString(out.resolve(file + ".svg"), LineChartSvg.render(title, note, X, yLabel, series));
        Files.write(out.resolve(file + ".png"), LineChartSvg.renderPng(title, note, X, yLabel, series));
    }

    static List<LineChartSvg.Series> series(Map<String, StudyCounts> study, Map<String, List<Level>> evaluation, boolean repaired) {
        List<LineChartSvg.Series> all = new ArrayList<>();
        for (Map.Entry<String, StudyCounts> e : study.entrySet()) {
            String shape = e.getKey();
            List<Level> levels = evaluation.get(shape);
            if (levels != null) {
                List<LineChartSvg.Point> points = new ArrayList<>();
                for (Level l : levels) points.add(point(l.level(), repaired ? l.repaired() : l.goals(), l.breakdowns()));
                all.add(new LineChartSvg.Series(shape + " by hand", points));
            }
            StudyCounts c = e.getValue();
            int k = repaired ? c.repaired() : c.goals();
            all.add(new LineChartSvg.Series(shape + " assistant",
                    List.of(point(0, k, c.breakdowns()), point(1, k, c.breakdowns()))));
        }
        return all;
    }

    private static LineChartSvg.Point point(double x, long k, long n) {
        double[] ci = Wilson.interval(k, n, Wilson.Z95);
        return new LineChartSvg.Point(x, n == 0 ? Double.NaN : (double) k / n, ci[0], ci[1]);
    }

    private static String trialsNote(Map<String, StudyCounts> study, Map<String, List<Level>> evaluation) {
        java.util.Set<Integer> counts = new java.util.TreeSet<>();
        List<String> parts = new ArrayList<>();
        for (Map.Entry<String, StudyCounts> e : study.entrySet()) {
            List<Level> levels = evaluation.getOrDefault(e.getKey(), List.of());
            counts.add(e.getValue().breakdowns());
            levels.forEach(l -> counts.add(l.breakdowns()));
            parts.add(String.format(Locale.ROOT, "%s %d/%s", e.getKey(), e.getValue().breakdowns(),
                    levels.isEmpty() ? "-" : String.valueOf(levels.get(0).breakdowns())));
        }
        if (counts.size() == 1) return String.format(Locale.ROOT, "n = %,d breakdowns per point", counts.iterator().next());
        return "breakdowns (assistant/by hand): " + String.join(", ", parts);
    }

    /** The study's paired trials: only those that broke down and ran without error in both arms. */
    static Map<String, StudyCounts> study(List<String> lines) {
        List<String> header = List.of(lines.get(0).split(",", -1));
        int shape = header.indexOf("shape"), kind = header.indexOf("kind"), rep = header.indexOf("assistant_repaired");
        int goal = header.indexOf("assistant_goal"), error = header.indexOf("error");
        Map<String, int[]> counts = new LinkedHashMap<>();
        for (String line : lines.subList(1, lines.size())) {
            if (line.isBlank()) continue;
            String[] f = line.split(",", -1);
            if (!f[error].isEmpty() || f[kind].isEmpty() || f[kind].equals("NONE")) continue;
            int[] c = counts.computeIfAbsent(f[shape], s -> new int[3]);
            c[0]++;
            if (Boolean.parseBoolean(f[rep])) c[1]++;
            if (Boolean.parseBoolean(f[goal])) c[2]++;
        }
        Map<String, StudyCounts> result = new LinkedHashMap<>();
        counts.forEach((s, c) -> result.put(s, new StudyCounts(c[0], c[1], c[2])));
        return result;
    }

    static Map<String, List<Level>> evaluation(List<String> lines) {
        List<String> header = List.of(lines.get(0).split(",", -1));
        int shape = header.indexOf("shape"), level = header.indexOf("level"), broke = header.indexOf("breakdowns");
        int rep = header.indexOf("repaired"), goal = header.indexOf("goal_succeeded");
        Map<String, List<Level>> result = new LinkedHashMap<>();
        for (String line : lines.subList(1, lines.size())) {
            if (line.isBlank()) continue;
            String[] f = line.split(",", -1);
            result.computeIfAbsent(f[shape], s -> new ArrayList<>()).add(new Level(Double.parseDouble(f[level]),
                    Integer.parseInt(f[broke]), Integer.parseInt(f[rep]), Integer.parseInt(f[goal])));
        }
        return result;
    }

    private AssistFigure() { }
}
