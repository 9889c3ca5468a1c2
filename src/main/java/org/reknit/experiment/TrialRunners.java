package org.reknit.experiment;

import java.util.function.Supplier;

/** Where the command line gets its runners. */
public final class TrialRunners {
    private TrialRunners() { }

    /** Runners on the real pipeline, one per thread (each keeps its own warm planner). */
    public static Supplier<TrialRunner> pipeline() {
        return PipelineTrialRunner::new;
    }
}
