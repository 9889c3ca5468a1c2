package org.reknit.model.load;

import java.util.Comparator;
import java.util.LinkedHashSet;
import java.util.List;
import org.reknit.model.Diagnostic;

/** Diagnostics in load order of their files, then by line and column; exact repeats dropped. */
final class DiagnosticOrder {
    private DiagnosticOrder() {
    }

    static List<Diagnostic> sort(List<Diagnostic> all, List<String> fileOrder) {
        Comparator<Diagnostic> byFile = Comparator.comparingInt(d -> {
            int i = fileOrder.indexOf(d.location().file());
            return i < 0 ? Integer.MAX_VALUE : i;
        });
        return new LinkedHashSet<>(all).stream()
                .sorted(byFile.thenComparingInt((Diagnostic d) -> d.location().line())
                        .thenComparingInt(d -> d.location().column()))
                .toList();
    }
}
