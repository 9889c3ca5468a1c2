package org.reknit.experiment;

import java.util.List;

/** Every trial's record (by shape, level, trial index), the per-point aggregates, and the total wall time. */
public record ExperimentResults(ExperimentConfig config, List<TrialRecord> records, List<Aggregate> aggregates,
                                double wallSeconds) {
    public ExperimentResults {
        records = List.copyOf(records);
        aggregates = List.copyOf(aggregates);
    }
}
