package org.reknit.cli;

/** Process exit codes (contract section 8). */
public final class ExitCodes {
    /** Goal achieved, or models valid. */
    public static final int OK = 0;
    /** The goal was not achieved. */
    public static final int GOAL_NOT_ACHIEVED = 1;
    /** Bad input: usage, model or scenario. */
    public static final int BAD_INPUT = 2;
    /** A defect in Reknit itself. */
    public static final int INTERNAL_ERROR = 3;

    private ExitCodes() {
    }
}
