package org.reknit.repair;

import java.util.List;

import org.reknit.trace.TraceEvent;

/** The decisions of a repair, each an event on the run's stream. */
public final class RepairEvents {
    private RepairEvents() { }

    public record RepairStarted(int repair, String kind, String node, String task, int nesting) implements TraceEvent {
        public String type() { return "repair-started"; }
    }

    public record StateRead(int repair, List<String> atoms, long micros, List<String> problems) implements TraceEvent {
        public String type() { return "state"; }
    }

    public record CandidateInfo(String kind, String task, String node, String goal, int distance, boolean broken) { }

    public record CandidatesListed(int repair, List<CandidateInfo> candidates) implements TraceEvent {
        public String type() { return "candidates"; }
    }

    public record PlannerCalled(int repair, String kind, String task, String node, String goal, int distance,
                                String status, List<String> plan, int states, long micros, String bound,
                                String detail) implements TraceEvent {
        public String type() { return "planner"; }
    }

    public record Spliced(int repair, String kind, String task, String node, List<String> plan, String placement,
                          List<String> superseded) implements TraceEvent {
        public String type() { return "splice"; }
    }

    public record RepairFailed(int repair, String reason) implements TraceEvent {
        public String type() { return "repair-failed"; }
    }
}
