package org.reknit.script;

/** The value of a three-valued CEA-2018 condition. */
public enum Truth {
    TRUE, FALSE, UNKNOWN;

    public static Truth of(boolean b) {
        return b ? TRUE : FALSE;
    }

    /** The letter printed beside a condition in the live tree (the paper's Figure 1). */
    public char letter() {
        return switch (this) {
            case TRUE -> 'T';
            case FALSE -> 'F';
            case UNKNOWN -> '?';
        };
    }
}
