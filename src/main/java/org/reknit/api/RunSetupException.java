package org.reknit.api;

/** A run could not start: the goal is unknown, an input or init script failed. The message names file and line. */
public class RunSetupException extends RuntimeException {
    /**
     * A run that could not start, and why.
     *
     * @param message what could not be set up, with file and line
     */
    public RunSetupException(String message) {
        super(message);
    }
}
