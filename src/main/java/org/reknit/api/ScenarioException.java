package org.reknit.api;

import org.reknit.model.Diagnostic;
import org.reknit.model.SourceLocation;

/** A scenario file that cannot be used; the message is "file:line:col: problem". */
public class ScenarioException extends RuntimeException {
    private final SourceLocation location;
    private final String problem;

    public ScenarioException(SourceLocation location, String problem) {
        super(location + ": " + problem);
        this.location = location;
        this.problem = problem;
    }

    public SourceLocation location() {
        return location;
    }

    /** The message without its location. */
    public String problem() {
        return problem;
    }

    public Diagnostic toDiagnostic() {
        return Diagnostic.error(location, problem);
    }
}
