package org.reknit.engine;

/** The three breakdowns of the contract, section 5. */
public enum BreakdownKind {
    PRECONDITION, APPLICABILITY, POSTCONDITION;

    public String label() {
        return name().toLowerCase();
    }
}
