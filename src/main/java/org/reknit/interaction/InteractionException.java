package org.reknit.interaction;

/** Bad input to an interaction (models with errors, an unknown task, a failing init script): a located message. */
public final class InteractionException extends RuntimeException {
    /**
     * Bad input, and what is wrong with it.
     *
     * @param message what is wrong, with where
     */
    public InteractionException(String message) {
        super(message);
    }
}
