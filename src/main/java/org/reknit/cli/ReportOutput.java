package org.reknit.cli;

import java.io.PrintWriter;

import org.reknit.api.RunReport;
import org.reknit.api.Session;

/** How {@code reknit run} and {@code reknit resume} end: the JSON report, or the final tree and a summary; the exit code. */
final class ReportOutput {
    private ReportOutput() { }

    static int print(RunReport report, Session session, boolean json, PrintWriter out) {
        if (json) {
            out.println(RunCommand.toJson(report));
        } else {
            out.println();
            out.print(session.tree());
            out.println();
            out.println("outcome: " + report.outcome() + (report.reason() == null ? "" : " - " + report.reason()));
            out.println("executed: " + String.join(", ", report.executed()));
            long repaired = report.breakdowns().stream().filter(RunReport.BreakdownReport::repaired).count();
            out.println("breakdowns: " + report.breakdowns().size() + ", repaired: " + repaired);
        }
        return report.achieved() ? ExitCodes.OK : ExitCodes.GOAL_NOT_ACHIEVED;
    }
}
