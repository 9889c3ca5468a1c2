package org.reknit.view;

import java.util.List;
import java.util.Locale;

import org.reknit.api.RunReport;

/**
 * One self-contained HTML page of a run, to open offline: the outcome, the final tree, the timeline, and each
 * breakdown expandable (a {@code <details>}) to its tree when it broke, state, candidates, planner calls, splice
 * and tree after. No script, no external file: styles and pictures are inline.
 */
public final class HtmlRunPage {
    private HtmlRunPage() { }

    private static final String STYLE = """
            body { font-family: Helvetica, Arial, sans-serif; margin: 1.5em; color: #212121; }
            h1 { font-size: 1.4em; } h2 { font-size: 1.15em; margin-top: 1.5em; }
            .outcome { display: inline-block; padding: 0.2em 0.6em; border-radius: 4px; font-weight: bold; }
            .outcome.succeeded { background: #c8e6c9; } .outcome.failed, .outcome.unrepaired { background: #ffcdd2; }
            .outcome.waiting { background: #fff9c4; }
            .tree { overflow: auto; border: 1px solid #e0e0e0; padding: 0.3em; max-height: 40em; }
            ol.timeline { font-family: monospace; font-size: 0.9em; }
            ol.timeline li.breakdown { color: #c62828; font-weight: bold; } ol.timeline li.splice { color: #2e7d32; }
            ol.timeline li.world { color: #6a1b9a; } ol.timeline li.failed, ol.timeline li.error { color: #c62828; }
            ol.timeline .ms { color: #9e9e9e; display: inline-block; min-width: 6em; }
            details { border: 1px solid #e0e0e0; border-radius: 4px; margin: 0.6em 0; padding: 0.4em 0.8em; }
            summary { cursor: pointer; font-weight: bold; }
            ul.facts { font-family: monospace; font-size: 0.9em; }
            .legend span { display: inline-block; padding: 0.1em 0.5em; margin: 0.1em; border: 1px solid #9e9e9e; border-radius: 3px; font-size: 0.85em; }
            """;

    public static String render(RunRecorder run, RunReport report, TreeShot finalTree) {
        StringBuilder out = new StringBuilder("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
        out.append("<title>reknit run: ").append(Markup.xml(report.goal())).append("</title>\n");
        out.append("<style>\n").append(STYLE).append("</style>\n</head>\n<body>\n");
        out.append("<h1>").append(Markup.xml(report.goal())).append(" <span class=\"outcome ")
                .append(Markup.xml(report.outcome().toString())).append("\" id=\"outcome\">")
                .append(Markup.xml(report.outcome().toString())).append("</span></h1>\n");
        out.append("<p>Model ").append(Markup.xml(report.model()))
                .append(report.scenario() == null ? "" : ", scenario " + Markup.xml(report.scenario()))
                .append(". ").append(report.executed().size()).append(" primitives executed, ")
                .append(report.breakdowns().size()).append(" breakdowns, ").append(run.conditionsEvaluated())
                .append(" conditions evaluated.").append(report.reason() == null ? "" : " " + Markup.xml(report.reason()))
                .append("</p>\n");
        legend(out);
        out.append("<h2>Final tree</h2>\n<div class=\"tree\" id=\"final-tree\">\n");
        out.append(SvgTree.element(finalTree, "final tree")).append("</div>\n");

        out.append("<h2>Breakdowns</h2>\n");
        if (run.breakdowns().isEmpty()) out.append("<p>None.</p>\n");
        int n = 0;
        for (RunRecorder.RecordedBreakdown b : run.breakdowns()) {
            n++;
            out.append("<details class=\"breakdown\" id=\"breakdown-").append(n).append("\"").append(n == 1 ? " open" : "")
                    .append(">\n<summary>").append(n).append(". ").append(Markup.xml(b.title()))
                    .append(b.splice() != null ? " \u2014 repaired" : b.failure() != null ? " \u2014 not repaired" : "")
                    .append("</summary>\n");
            if (b.before() != null) {
                out.append("<h3>Tree when it broke</h3>\n<div class=\"tree\">\n").append(SvgTree.element(b.before(), "before the repair")).append("</div>\n");
            }
            facts(out, "Symbolic state", b.state());
            facts(out, "Candidate goals", b.candidates());
            facts(out, "Planner calls", b.calls());
            if (b.splice() != null) out.append("<p class=\"splice\">").append(Markup.xml(b.splice())).append("</p>\n");
            if (b.failure() != null) out.append("<p class=\"failure\">Not repaired: ").append(Markup.xml(b.failure())).append("</p>\n");
            if (b.after() != null) {
                out.append("<h3>Tree after the splice</h3>\n<div class=\"tree\">\n").append(SvgTree.element(b.after(), "after the splice")).append("</div>\n");
            }
            out.append("</details>\n");
        }
        if (run.breakdownsLeftOut() > 0) out.append("<p>").append(run.breakdownsLeftOut()).append(" more breakdowns not shown.</p>\n");

        out.append("<h2>Timeline</h2>\n<ol class=\"timeline\" id=\"timeline\">\n");
        for (RunRecorder.Entry e : run.timeline()) {
            out.append("<li class=\"").append(e.kind()).append("\"><span class=\"ms\">")
                    .append(String.format(Locale.ROOT, "%.1f ms", e.millis())).append("</span> ")
                    .append(Markup.xml(e.text())).append("</li>\n");
        }
        out.append("</ol>\n");
        if (run.entriesLeftOut() > 0) out.append("<p>").append(run.entriesLeftOut()).append(" more events not shown.</p>\n");
        return out.append("</body>\n</html>\n").toString();
    }

    /** A page of one tree alone (a dialogue's status has no run report to show): the legend and the picture. */
    public static String renderTree(String title, TreeShot tree) {
        StringBuilder out = new StringBuilder("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
        out.append("<title>").append(Markup.xml(title)).append("</title>\n");
        out.append("<style>\n").append(STYLE).append("</style>\n</head>\n<body>\n");
        out.append("<h1>").append(Markup.xml(title)).append("</h1>\n");
        legend(out);
        out.append("<div class=\"tree\" id=\"final-tree\">\n").append(SvgTree.element(tree, title)).append("</div>\n");
        return out.append("</body>\n</html>\n").toString();
    }

    private static void legend(StringBuilder out) {
        out.append("<p class=\"legend\">");
        for (org.reknit.engine.NodeStatus s : org.reknit.engine.NodeStatus.values()) {
            out.append("<span style=\"background:").append(StatusColours.fill(s)).append(";border-color:")
                    .append(StatusColours.stroke(s)).append("\">").append(s.label()).append("</span>");
        }
        out.append(" <span style=\"border-style:dashed\">repair step</span></p>\n");
    }

    private static void facts(StringBuilder out, String title, List<String> lines) {
        if (lines.isEmpty()) return;
        out.append("<h3>").append(title).append("</h3>\n<ul class=\"facts\">\n");
        for (String l : lines) out.append("<li>").append(Markup.xml(l)).append("</li>\n");
        out.append("</ul>\n");
    }
}
