package org.reknit.engine;

/** What one call of {@link Engine#step()} did. */
public sealed interface StepResult {
    /** A primitive ran. */
    record Executed(Node node) implements StepResult { }

    /** The tree changed (a decomposition, a verdict, a retry) without a primitive running. */
    record Progressed(String what) implements StepResult { }

    /** Nothing can be executed and the goal is not finished. */
    record BrokeDown(Breakdown breakdown) implements StepResult { }

    /** Nothing the system may do: the next task is someone else's, or lacks an input. */
    record Waiting(Node node, String reason) implements StepResult { }

    /** The goal is finished; {@code achieved} is false if it failed. */
    record Finished(boolean achieved) implements StepResult { }

    /** The run hit {@link EngineOptions#maxSteps()}. */
    record StepLimit(int steps) implements StepResult { }
}
