package org.reknit.experiment;

import java.util.List;
import java.util.stream.Collectors;

/**
 * The one exogenous event of a trial: it fires {@code before} a task, or {@code atStep} N (1-based,
 * before the Nth primitive executes), and makes the listed facts false.
 */
public record Disturbance(TrialBreakdown intendedKind, String brokenTaskId, String beforeTaskId, Integer atStep,
                          List<String> falsifiedFacts) {
    public Disturbance {
        falsifiedFacts = List.copyOf(falsifiedFacts);
        if ((beforeTaskId == null) == (atStep == null)) {
            throw new IllegalArgumentException("a disturbance fires either before a task or at a step");
        }
    }

    public String script() {
        return falsifiedFacts.stream().map(f -> "world." + f + " = false;").collect(Collectors.joining(" "));
    }

    /** How the event is anchored, for reports: {@code before T7} or {@code atStep 12}. */
    public String anchor() {
        return beforeTaskId != null ? "before " + beforeTaskId : "atStep " + atStep;
    }
}
