package org.reknit.model.load;

import java.util.ArrayList;
import java.util.List;
import org.reknit.model.Diagnostic;
import org.reknit.model.SourceLocation;

/** Collects diagnostics while loading; never stops at the first. */
final class Diagnostics {
    private final List<Diagnostic> all = new ArrayList<>();

    void error(SourceLocation at, String message) {
        all.add(Diagnostic.error(at, message));
    }

    void warning(SourceLocation at, String message) {
        all.add(Diagnostic.warning(at, message));
    }

    void add(Diagnostic d) {
        all.add(d);
    }

    List<Diagnostic> all() {
        return all;
    }

    boolean hasErrorsIn(String file) {
        return all.stream().anyMatch(d -> d.isError() && d.location().file().equals(file));
    }
}
