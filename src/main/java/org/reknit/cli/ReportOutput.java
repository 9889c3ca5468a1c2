package org.reknit.cli;

import java.io.PrintWriter;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;

import org.reknit.api.RunReport;
import org.reknit.api.Session;

/** How {@code reknit run} and {@code reknit resume} end: the JSON report, or the final tree and a summary; the exit code. */
final class ReportOutput {
    private static final ObjectMapper JSON = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);

    private ReportOutput() { }

    static int print(RunReport report, Session session, boolean json, PrintWriter out) {
        if (json) {
            out.println(toJson(report));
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

    static String toJson(RunReport report) {
        try {
            return JSON.writeValueAsString(report);
        } catch (com.fasterxml.jackson.core.JsonProcessingException e) {
            throw new IllegalStateException("the report could not be written as JSON", e);
        }
    }
}
