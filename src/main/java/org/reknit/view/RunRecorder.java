package org.reknit.view;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Supplier;

import org.reknit.api.WorldEventFired;
import org.reknit.engine.EngineEvents;
import org.reknit.engine.Node;
import org.reknit.engine.NodeStatus;
import org.reknit.repair.RepairEvents;
import org.reknit.trace.EventListener;
import org.reknit.trace.TraceEvent;

/**
 * Keeps what a picture of a whole run needs, read off the event stream like every other view: a timeline of
 * what happened, and for each breakdown the tree when it broke, the symbolic state, the candidates, each
 * planner call, the splice and the tree after it. Condition evaluations are counted, not listed (a run makes
 * thousands). Subscribe it to a session before {@code run()}.
 */
public final class RunRecorder implements EventListener {
    /** How much of a long run is kept: beyond these the page says how much was left out. */
    static final int MAX_ENTRIES = 5_000;
    static final int MAX_BREAKDOWNS = 100;

    private final Supplier<Node> root;
    private final long start = System.nanoTime();
    private final List<Entry> timeline = new ArrayList<>();
    private final List<RecordedBreakdown> breakdowns = new ArrayList<>();
    private int entriesLeftOut;
    private int breakdownsLeftOut;
    private int conditionsEvaluated;
    private RecordedBreakdown current;

    /** What happened, {@code millis} after the recorder was made; {@code kind} is a CSS class of the page. */
    public record Entry(double millis, String kind, String text) { }

    /** One breakdown and its repair, as the page expands it. */
    public static final class RecordedBreakdown {
        final String title;
        final TreeShot before;
        final List<String> state = new ArrayList<>();
        final List<String> candidates = new ArrayList<>();
        final List<String> calls = new ArrayList<>();
        String splice;
        TreeShot after;
        String failure;

        RecordedBreakdown(String title, TreeShot before) {
            this.title = title;
            this.before = before;
        }

        public String title() { return title; }

        public TreeShot before() { return before; }

        public TreeShot after() { return after; }

        public List<String> state() { return List.copyOf(state); }

        public List<String> candidates() { return List.copyOf(candidates); }

        public List<String> calls() { return List.copyOf(calls); }

        public String splice() { return splice; }

        public String failure() { return failure; }
    }

    /** @param root the node to draw (the goal); asked at each breakdown and splice */
    public RunRecorder(Supplier<Node> root) {
        this.root = root;
    }

    public List<Entry> timeline() { return List.copyOf(timeline); }

    public List<RecordedBreakdown> breakdowns() { return List.copyOf(breakdowns); }

    public int entriesLeftOut() { return entriesLeftOut; }

    public int breakdownsLeftOut() { return breakdownsLeftOut; }

    public int conditionsEvaluated() { return conditionsEvaluated; }

    @Override
    public void on(TraceEvent event) {
        if (event instanceof EngineEvents.ConditionEvaluated) {
            conditionsEvaluated++;
        } else if (event instanceof EngineEvents.Executed e) {
            add("executed", "execute " + e.node().task() + (e.repairStep() ? " [repair step]" : "") + " (" + e.node().path() + ")");
        } else if (event instanceof EngineEvents.Retried e) {
            add("retried", "retry " + e.node().path() + ": recipe " + e.failedRecipe() + " failed, trying another");
        } else if (event instanceof EngineEvents.Finished e && e.status() == NodeStatus.FAILED) {
            add("failed", e.node().path() + " failed" + (e.reason() == null ? "" : ": " + e.reason()));
        } else if (event instanceof EngineEvents.ScriptError e) {
            add("error", "script error in " + e.where() + ": " + e.message());
        } else if (event instanceof EngineEvents.Waiting e) {
            add("waiting", "waiting: " + e.reason());
        } else if (event instanceof WorldEventFired e) {
            add("world", "world event \"" + e.label() + "\" " + e.trigger().label() + " " + e.node().path()
                    + (e.error() == null ? "" : ": its script failed: " + e.error()));
        } else if (event instanceof EngineEvents.BreakdownDetected e) {
            String title = e.kind().label() + " breakdown at " + e.node().path() + ": " + e.detail();
            add("breakdown", "BREAKDOWN " + title);
            if (breakdowns.size() < MAX_BREAKDOWNS) {
                current = new RecordedBreakdown(title, shot());
                breakdowns.add(current);
            } else {
                current = null;
                breakdownsLeftOut++;
            }
        } else if (event instanceof RepairEvents.RepairStarted e) {
            add("repair", "repair " + e.repair() + " (nesting " + e.nesting() + ")");
        } else if (current != null && event instanceof RepairEvents.StateRead e) {
            for (var atom : e.atoms()) current.state.add(atom.toString());
            for (String p : e.problems()) current.state.add("problem: " + p);
        } else if (current != null && event instanceof RepairEvents.CandidatesListed e) {
            for (RepairEvents.CandidateInfo c : e.candidates()) {
                current.candidates.add("d=" + c.distance() + " " + c.kind().label() + " of " + c.where() + ": " + c.goal()
                        + (c.broken() ? "  (the condition that broke)" : ""));
            }
        } else if (current != null && event instanceof RepairEvents.PlannerCalled e) {
            current.calls.add(e.kind().label() + " of " + e.task() + ", goal " + e.goal() + " -> " + e.statusLabel()
                    + (e.plan().isEmpty() ? "" : ": " + String.join(", ", e.plan()))
                    + (e.bound() == null ? "" : " (bound hit: " + e.bound() + ")")
                    + " [" + e.states() + " states, " + e.micros() + " us]");
        } else if (event instanceof RepairEvents.Spliced e) {
            String text = "splice " + e.placement().label() + " " + e.target().path() + ": " + String.join(", ", e.plan());
            add("splice", text);
            if (current != null) {
                current.splice = text;
                current.after = shot();
            }
        } else if (event instanceof RepairEvents.RepairFailed e) {
            add("failed", "not repaired: " + e.reason());
            if (current != null) current.failure = e.reason();
        }
    }

    private TreeShot shot() {
        Node n = root.get();
        return n == null ? null : TreeShot.of(n);
    }

    private void add(String kind, String text) {
        if (timeline.size() >= MAX_ENTRIES) {
            entriesLeftOut++;
            return;
        }
        timeline.add(new Entry((System.nanoTime() - start) / 1e6, kind, text));
    }
}
