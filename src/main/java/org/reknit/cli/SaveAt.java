package org.reknit.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;

import org.reknit.api.RunReport;
import org.reknit.api.Session;

/**
 * {@code --save-at N FILE} of {@code reknit run} and {@code reknit resume}: run at most N more engine steps; if the
 * run has not ended by then, write the session's snapshot to FILE (whole or not at all) and say how to go on.
 */
final class SaveAt {
    final int steps;
    final Path file;

    private SaveAt(int steps, Path file) {
        this.steps = steps;
        this.file = file;
    }

    /** The option's two values, or null without the option; refuses what is not "N FILE" with N at least 0. */
    static SaveAt of(List<String> values) {
        if (values == null || values.isEmpty()) return null;
        int n;
        try {
            n = Integer.parseInt(values.get(0));
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("--save-at N FILE: N must be a number of engine steps, not \"" + values.get(0) + "\"");
        }
        if (n < 0) throw new IllegalArgumentException("--save-at N FILE: N must be 0 or more");
        return new SaveAt(n, Path.of(values.get(1)));
    }

    /**
     * Runs the session to its end or to the bound; at the bound, writes the snapshot.
     *
     * @return the report when the run ended first, or null when the snapshot was written
     * @throws org.reknit.api.SnapshotException when the world holds a value a snapshot cannot keep, or the file cannot be written
     */
    RunReport run(Session session, PrintWriter err) {
        long before = session.stepsTaken();
        var report = session.runSteps(steps);
        if (report.isPresent()) {
            err.println("reknit: the run ended after " + (session.stepsTaken() - before) + " engine steps, before step "
                    + steps + ": no snapshot was written");
            return report.get();
        }
        session.snapshot().write(file);
        return null;
    }

    /** What a run that stopped at the bound prints: where the snapshot is and how to go on. */
    void saved(Session session, boolean json, PrintWriter out) {
        if (json) {
            out.println("{\"saved\": " + com.fasterxml.jackson.databind.node.TextNode.valueOf(file.toString())
                    + ", \"steps\": " + steps + ", \"stepsTaken\": " + session.stepsTaken() + "}");
            return;
        }
        out.println();
        out.print(session.tree());
        out.println();
        out.println("saved: the session after " + session.stepsTaken() + " engine steps is in " + file
                + "; go on with: reknit resume " + file);
    }
}
