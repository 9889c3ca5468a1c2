package org.reknit.api;

/** A run could not start: the goal is unknown, an input or init script failed. The message names file and line. */
public class RunSetupException extends RuntimeException {
    public RunSetupException(String message) {
        super(message);
    }
}
