package org.reknit.experiment;

import java.util.Locale;

/** How numbers are printed in the result files: fixed decimals, dot separator, NaN as empty. */
final class Numbers {
    private Numbers() { }

    static String fixed(double value, int decimals) {
        if (Double.isNaN(value)) return "";
        return String.format(Locale.ROOT, "%." + decimals + "f", value);
    }
}
