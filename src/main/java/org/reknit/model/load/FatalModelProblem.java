package org.reknit.model.load;

import org.reknit.model.SourceLocation;

/** A problem after which the rest of a file cannot be read (not well-formed, DOCTYPE, too deep). */
final class FatalModelProblem extends Exception {
    private final SourceLocation location;

    FatalModelProblem(SourceLocation location, String message) {
        super(message);
        this.location = location;
    }

    SourceLocation location() {
        return location;
    }
}
