package org.reknit.api;

/**
 * A snapshot could not be taken or restored: the world holds a value a snapshot cannot keep (the message names
 * the path to it), the file is missing or is not a snapshot, or it belongs to other models than those loaded.
 * Bad input like any {@link RunSetupException}: {@code reknit} exits 2 with the message.
 */
public final class SnapshotException extends RunSetupException {
    /**
     * A snapshot that cannot be used, and why.
     *
     * @param message what is wrong, naming the file or the path to the value
     */
    public SnapshotException(String message) {
        super(message);
    }
}
