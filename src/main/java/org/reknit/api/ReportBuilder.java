package org.reknit.api;

import java.util.ArrayList;
import java.util.List;

import org.reknit.engine.EngineEvents;
import org.reknit.engine.Node;
import org.reknit.model.Condition;
import org.reknit.repair.RepairEvents;
import org.reknit.script.Truth;
import org.reknit.trace.EventListener;
import org.reknit.trace.TraceEvent;

/** Listens to a run's event stream and assembles the parts of the {@link RunReport} that the events carry. */
final class ReportBuilder implements EventListener {
    final List<String> executed = new ArrayList<>();
    final List<RunReport.BreakdownReport> breakdowns = new ArrayList<>();
    final List<String> scriptErrors = new ArrayList<>();
    private Open open;

    /** The breakdown being repaired, filled in as its repair events arrive. */
    private static final class Open {
        EngineEvents.BreakdownDetected breakdown;
        List<String> state = List.of();
        int candidates;
        final List<RunReport.Call> calls = new ArrayList<>();
    }

    @Override
    public void on(TraceEvent event) {
        if (event instanceof EngineEvents.Executed e) {
            executed.add(e.task());
        } else if (event instanceof EngineEvents.ScriptError e) {
            scriptErrors.add(e.where() + ": " + e.message());
        } else if (event instanceof EngineEvents.BreakdownDetected e) {
            open = new Open();
            open.breakdown = e;
        } else if (open != null && event instanceof RepairEvents.StateRead e) {
            open.state = e.atoms();
        } else if (open != null && event instanceof RepairEvents.CandidatesListed e) {
            open.candidates = e.candidates().size();
        } else if (open != null && event instanceof RepairEvents.PlannerCalled e) {
            open.calls.add(new RunReport.Call(e.kind(), e.task(), e.goal(), e.distance(), e.status(), e.bound(), e.plan(),
                    e.states(), e.micros()));
        } else if (open != null && event instanceof RepairEvents.Spliced e) {
            RunReport.Call used = usedCall(e);
            RunReport.Goal goal = new RunReport.Goal(e.kind(), e.task(), e.node(), used == null ? null : used.goal(),
                    used == null ? 0 : used.distance());
            close(true, new RunReport.Repair(goal, e.plan(), e.placement(), e.superseded()), null);
        } else if (open != null && event instanceof RepairEvents.RepairFailed e) {
            close(false, null, e.reason());
        }
    }

    private RunReport.Call usedCall(RepairEvents.Spliced e) {
        for (int i = open.calls.size() - 1; i >= 0; i--) {
            RunReport.Call c = open.calls.get(i);
            if (c.plan().equals(e.plan()) && c.task().equals(e.task()) && c.kind().equals(e.kind())) return c;
        }
        return null;
    }

    private void close(boolean repaired, RunReport.Repair repair, String reason) {
        int states = 0;
        long micros = 0;
        for (RunReport.Call c : open.calls) {
            states += c.states();
            micros += c.micros();
        }
        EngineEvents.BreakdownDetected b = open.breakdown;
        breakdowns.add(new RunReport.BreakdownReport(b.kind(), b.task(), b.node(), repaired, repair,
                reason != null ? reason : null, open.state, open.candidates,
                new RunReport.Planner(open.calls.size(), states, micros, List.copyOf(open.calls))));
        open = null;
    }

    static RunReport.TreeNode tree(Node n) {
        List<RunReport.TreeNode> kids = new ArrayList<>();
        for (var d : n.history()) for (Node c : d.children()) kids.add(tree(c));
        for (Node c : n.children()) kids.add(tree(c));
        return new RunReport.TreeNode(n.taskId(), n.isRepairStep() ? null : n.stepName(), n.status().label(),
                n.isRepairStep(), n.isRepairStep() ? n.repairNumber() : null,
                mark(n, n.task().precondition(), Condition.Kind.PRECONDITION),
                mark(n, n.task().postcondition(), Condition.Kind.POSTCONDITION),
                n.decomposition() == null || n.decomposition().recipe() == null ? null : n.decomposition().recipe().id(),
                kids);
    }

    private static String mark(Node n, Condition c, Condition.Kind kind) {
        if (c == null) return null;
        Truth t = n.evaluated(kind);
        return t == null ? "-" : String.valueOf(t.letter());
    }
}
