package org.reknit.experiment;

import java.util.Locale;

/** The first breakdown of a trial, as intended by the generator or as observed by a runner. */
public enum TrialBreakdown {
    PRECONDITION, APPLICABILITY, POSTCONDITION, NONE;

    public String label() {
        return name().toLowerCase(Locale.ROOT);
    }

    /** Accepts the contract's labels ({@code "precondition"}, ...) and {@code "none"}. */
    public static TrialBreakdown fromLabel(String label) {
        return valueOf(label.trim().toUpperCase(Locale.ROOT));
    }
}
