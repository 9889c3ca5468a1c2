package org.reknit.experiment;

/**
 * Runs one generated trial through the real pipeline (loader, engine, JavaScript, planner, repair).
 * One runner is used by one thread at a time; it may keep warm engines between trials. A trial that
 * cannot run should give {@link TrialOutcome#failed}; an exception is recorded the same way.
 */
public interface TrialRunner extends AutoCloseable {
    TrialOutcome run(GeneratedTrial trial, ExperimentBounds bounds);

    @Override
    default void close() {
    }
}
