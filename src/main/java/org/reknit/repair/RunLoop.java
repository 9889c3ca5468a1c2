package org.reknit.repair;

import org.reknit.engine.Breakdown;
import org.reknit.engine.Engine;
import org.reknit.engine.StepResult;

/**
 * The one run loop (the contract, section 6): step the engine; at a breakdown, repair and go on, or give up
 * when repair cannot mend it; stop when the goal finishes, nothing more can be done, or the step bound is hit.
 * {@code Session}, the experiment and the tests all run a goal through it.
 */
public final class RunLoop {
    private final Engine engine;
    private final Repairer repairer;

    /** The engine steps the last {@link #run(int)} took. */
    private int lastSteps;

    /** @return how many engine steps the last run took (a host's step bound counts the same steps) */
    public int lastSteps() {
        return lastSteps;
    }

    public RunLoop(Engine engine, Repairer repairer) {
        this.engine = engine;
        this.repairer = repairer;
    }

    /** How the run ended; {@code reason} says in a sentence why when it did not succeed, else it is null. */
    public record End(RunOutcome outcome, String reason, org.reknit.engine.Node awaiting) {
        public End(RunOutcome outcome, String reason) {
            this(outcome, reason, null);
        }
    }

    /** Runs the started goal to its end. */
    public End run() {
        return run(Integer.MAX_VALUE);
    }

    /**
     * Runs the started goal to its end, or until {@code maxSteps} engine steps were taken: then the run ends
     * {@link RunOutcome#PAUSED}, after the repair of a breakdown the last step found, and {@code run} again goes on
     * exactly as if it had not stopped. A snapshot is taken at such a point.
     *
     * @param maxSteps how many engine steps ({@link Engine#step()} calls) this call may take
     * @return how the run ended, or that it paused
     */
    public End run(int maxSteps) {
        int taken = 0;
        lastSteps = 0; // a call that pauses at once took no step, whatever the call before took
        while (true) {
            if (taken >= maxSteps) return new End(RunOutcome.PAUSED, "paused after " + taken + " engine steps");
            StepResult r = engine.step();
            taken++;
            lastSteps = taken;
            if (r instanceof StepResult.Executed || r instanceof StepResult.Progressed) continue;
            if (r instanceof StepResult.Finished f) {
                return f.achieved() ? new End(RunOutcome.SUCCEEDED, null)
                        : new End(RunOutcome.FAILED, "the goal " + engine.goal().taskId() + " failed");
            }
            if (r instanceof StepResult.BrokeDown down) {
                Breakdown b = down.breakdown();
                if (!(repairer.repair(b) instanceof RepairAttempt.NotRepaired no)) continue;
                engine.giveUp(b);
                return new End(RunOutcome.UNREPAIRED, b.detail() + " (" + b.kind().label() + " breakdown at "
                        + b.node().path() + "); not repaired: " + no.reason());
            }
            if (r instanceof StepResult.Waiting w) {
                return new End(RunOutcome.WAITING, "waiting: " + w.reason(), w.node());
            }
            StepResult.StepLimit limit = (StepResult.StepLimit) r;
            return new End(RunOutcome.FAILED, "stopped after " + limit.steps() + " engine steps (a loop?)");
        }
    }
}
