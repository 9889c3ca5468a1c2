package org.reknit.repair;

import java.util.Locale;

/** How a run ended (the contract, section 8). */
public enum RunOutcome {
    /** The goal succeeded (or finished without a verdict). */
    SUCCEEDED,
    /** The goal failed, or the run hit the step bound. */
    FAILED,
    /** A breakdown that repair could not mend ended the run. */
    UNREPAIRED,
    /** The next move is someone else's (a user's task, an input, a recipe choice): the run waits for it. */
    WAITING,
    /**
     * The run stopped at a step bound its host set ({@link RunLoop#run(int)}), to be taken up later (a snapshot
     * point): not an end, so never the outcome of a report.
     */
    PAUSED;

    /** The report's word: {@code succeeded}, {@code failed}, {@code unrepaired}, {@code waiting}. */
    public String label() {
        return name().toLowerCase(Locale.ROOT);
    }

    @Override
    public String toString() {
        return label();
    }
}
