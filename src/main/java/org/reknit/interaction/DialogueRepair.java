package org.reknit.interaction;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.EnumMap;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;

import org.reknit.engine.Breakdown;
import org.reknit.engine.BreakdownKind;
import org.reknit.engine.Node;
import org.reknit.model.Literal;
import org.reknit.repair.RepairAttempt;
import org.reknit.repair.RepairOptions;
import org.reknit.repair.Repairer;
import org.reknit.script.Truth;
import org.reknit.symbolic.GroundAction;
import org.reknit.symbolic.PrologStripsPlanner;

/**
 * Repair inside a dialogue, by the repair layer of autonomous runs ({@link Repairer}, its bounds and its
 * events). The breakdowns are those the engine's walk finds, read on the Guide's tree: a step whose turn has
 * come (predecessors done, parent live, not optional, not started) with a false precondition; a live task
 * not decomposed whose every recipe is inapplicable; an occurrence that failed (its postcondition false
 * after the system or the user did it, its grounding script failed, or the user said it failed). They are
 * looked for in every top-level goal, the focus's first, and repaired one after another; each plan is
 * spliced into the goal it broke in, and its steps are then ordinary steps of the tree. A breakdown the
 * repairer cannot mend (no plan, or the bounds: repairs per interaction, nesting) is said once and left to
 * the person; after someone acts it is looked at again, unless the bounds refused it.
 */
final class DialogueRepair {
    private final PlanTree tree;
    private final Phrasing phrasing;
    private final Repairer repairer;
    /** Occurrences that failed since the last turn, oldest first: each is a breakdown of its own. */
    private final Deque<Breakdown> failures = new ArrayDeque<>();
    /** What the repairer could not mend, by node and kind, and why: not asked again at every turn. */
    private final Map<Node, Map<BreakdownKind, RepairAttempt.Why>> givenUp = new IdentityHashMap<>();

    private DialogueRepair(PlanTree tree, Phrasing phrasing, Repairer repairer) {
        this.tree = tree;
        this.phrasing = phrasing;
        this.repairer = repairer;
    }

    /** Null when repair is off or the models have no symbolic layer: then the dialogue is CETask's alone. */
    static DialogueRepair forModels(PlanTree tree, Phrasing phrasing, RepairOptions options) {
        return forModels(tree, phrasing, options, null);
    }

    /** As {@link #forModels(PlanTree, Phrasing, RepairOptions)}, going on from {@code earlier} (null: none) after a load. */
    static DialogueRepair forModels(PlanTree tree, Phrasing phrasing, RepairOptions options, DialogueRepair earlier) {
        boolean world = tree.engine().models().models().stream().anyMatch(m -> m.world() != null);
        if (!world || !options.enabled()) return null;
        DialogueRepair r = new DialogueRepair(tree, phrasing, new Repairer(tree.engine(), new PrologStripsPlanner(), options));
        if (earlier != null) {
            // The count goes on (maxRepairs bounds the whole dialogue), also when the earlier one was restored.
            r.repairer.resumeFrom(earlier.repairer.progress());
            r.givenUp.putAll(earlier.givenUp);
        }
        return r;
    }

    /** What a snapshot keeps: the counts, the failed occurrences still to repair, what was given up. */
    InteractionSnapshot.RepairState state() {
        List<InteractionSnapshot.Failure> pending = new ArrayList<>();
        for (Breakdown b : failures) pending.add(new InteractionSnapshot.Failure(b.kind(), b.node().serial(), b.detail()));
        List<InteractionSnapshot.GivenUp> gaveUp = new ArrayList<>();
        for (Map.Entry<Node, Map<BreakdownKind, RepairAttempt.Why>> e : givenUp.entrySet()) {
            for (Map.Entry<BreakdownKind, RepairAttempt.Why> k : e.getValue().entrySet()) {
                gaveUp.add(new InteractionSnapshot.GivenUp(e.getKey().serial(), k.getKey(), k.getValue()));
            }
        }
        gaveUp.sort(java.util.Comparator.comparingInt(InteractionSnapshot.GivenUp::node));
        return new InteractionSnapshot.RepairState(repairer.progress(), pending, gaveUp);
    }

    /** Goes on from a snapshot's repair bookkeeping (the engine holds the snapshot's tree). */
    void restore(InteractionSnapshot.RepairState state) {
        repairer.resumeFrom(state.progress());
        for (InteractionSnapshot.Failure f : state.failures()) {
            failures.add(new Breakdown(f.kind(), tree.engine().node(f.node()), f.detail()));
        }
        for (InteractionSnapshot.GivenUp g : state.givenUp()) {
            givenUp.computeIfAbsent(tree.engine().node(g.node()), k -> new EnumMap<>(BreakdownKind.class)).put(g.kind(), g.why());
        }
    }

    /**
     * An occurrence failed: a postcondition breakdown at {@code n}, repaired at the next opportunity.
     *
     * @param n             the primitive that occurred and failed
     * @param scriptFailure the grounding script's failure, or null
     */
    void failed(Node n, String scriptFailure) {
        String why = scriptFailure != null ? "the grounding script of " + say(n) + " failed: " + scriptFailure
                : "the postcondition of " + say(n) + " is false";
        failures.add(new Breakdown(BreakdownKind.POSTCONDITION, n, why));
    }

    /**
     * Repairs the breakdowns there are now, one after another, until none is left or the repairer gives up
     * on each; the replies say what broke, why, the goal planned for and the plan, or why it was not repaired.
     *
     * @return the replies, in order; empty when nothing broke down
     */
    List<Reply> repairAll() {
        List<Reply> out = new ArrayList<>();
        for (Breakdown b = next(); b != null; b = next()) {
            // CETask fails the ancestors of a failed step at once; the engine only once repair gave up, and
            // the repairer plans over the plans that are not finished: they are open again while it plans.
            List<Node> failedAbove = new ArrayList<>();
            for (Node a = b.node().parent(); a != null && !PlanTree.isRoot(a); a = a.parent()) if (tree.isFailed(a)) failedAbove.add(a);
            if (!failedAbove.isEmpty()) tree.engine().surgery().clearFailure(b.node().parent());
            RepairAttempt a = repairer.repair(b, tree.topOf(b.node()));
            if (a instanceof RepairAttempt.NotRepaired) for (Node n : failedAbove) if (!tree.isFailed(n)) tree.engine().setSuccess(n, false);
            tree.repaired();
            if (a instanceof RepairAttempt.Repaired r) {
                givenUp.remove(b.node());
                out.add(repaired(b, r));
            } else {
                RepairAttempt.NotRepaired no = (RepairAttempt.NotRepaired) a;
                givenUp.computeIfAbsent(b.node(), k -> new EnumMap<>(BreakdownKind.class)).put(b.kind(), no.why());
                out.add(new Reply.NotRepaired(b.node(), b.kind(), b.detail(), no.why(), no.reason(),
                        phrasing.sentence("unrepaired@word", b.detail() + "; " + no.reason(), false)));
            }
        }
        return out;
    }

    private Reply.Repaired repaired(Breakdown b, RepairAttempt.Repaired r) {
        List<String> plan = new ArrayList<>();
        for (GroundAction g : r.plan()) plan.add(g.toString());
        List<String> steps = new ArrayList<>();
        for (Node n : r.spliced()) steps.add(say(n));
        List<String> goalText = new ArrayList<>();
        for (Literal l : r.goal()) goalText.add(l.toString());
        String goal = String.join(", ", goalText);
        String text = phrasing.sentence("repaired@word", b.detail() + "; to make " + goal + " true I added: "
                + String.join(", then ", steps), false);
        return new Reply.Repaired(b.node(), b.kind(), b.detail(), goal, r.candidate().kind(), r.target(), plan, text);
    }

    /** The next breakdown: a failed occurrence first, then the goals' trees, the focus's goal first. */
    private Breakdown next() {
        while (!failures.isEmpty()) {
            Breakdown b = failures.poll();
            if (tree.isFailed(b.node()) && !b.node().isSuperseded() && !gaveUp(b.node(), b.kind())) return b;
        }
        List<Node> tops = new ArrayList<>(tree.tops());
        Node focus = tree.focus();
        if (focus != null) {
            Node first = tree.topOf(focus);
            tops.remove(first);
            tops.add(0, first);
        }
        for (Node top : tops) {
            if (top.isRepairStep() || tree.isDone(top) || tree.isFailed(top)) continue;
            Breakdown b = broken(top);
            if (b != null) return b;
        }
        return null;
    }

    /** Depth first: the first step whose turn has come and that cannot go on, under live parents. */
    private Breakdown broken(Node n) {
        for (Node c : n.children()) {
            if (tree.isDone(c) || tree.isFailed(c) || c.isSuperseded()) continue;
            if (tree.isLive(n) && hasTurn(c)) {
                if (tree.engine().precondition(c) == Truth.FALSE) {
                    if (!gaveUp(c, BreakdownKind.PRECONDITION)) {
                        return new Breakdown(BreakdownKind.PRECONDITION, c, "the precondition of " + say(c) + " is false");
                    }
                } else if (inapplicable(c) && !gaveUp(c, BreakdownKind.APPLICABILITY)) {
                    return new Breakdown(BreakdownKind.APPLICABILITY, c, "no recipe of " + say(c) + " is applicable");
                }
            }
            Breakdown below = broken(c);
            if (below != null) return below;
        }
        return null;
    }

    /** Not started, not blocked, not optional, not passed: the walk would enter it now. */
    private boolean hasTurn(Node c) {
        return !c.occurred() && !tree.isStarted(c) && !tree.isBlocked(c) && !tree.isOptional(c) && !tree.isPassed(c);
    }

    /** A task with recipes, not decomposed, every one of them inapplicable (CETask: nothing to choose). */
    private boolean inapplicable(Node c) {
        if (c.decomposition() != null || tree.isPrimitive(c) || tree.recipes(c.task()).isEmpty()) return false;
        for (var r : tree.recipes(c.task())) if (tree.engine().applicable(c, r) != Truth.FALSE) return false;
        return true;
    }

    /**
     * Someone acted, so the world may differ: a breakdown given up for want of a plan is looked at again. One
     * refused by the bounds (repairs made, nesting) stays refused.
     */
    void acted() {
        givenUp.values().removeIf(m -> {
            m.values().removeIf(why -> why != RepairAttempt.Why.TOO_MANY_REPAIRS && why != RepairAttempt.Why.TOO_DEEP);
            return m.isEmpty();
        });
    }

    private boolean gaveUp(Node n, BreakdownKind kind) {
        return givenUp.getOrDefault(n, Map.of()).containsKey(kind);
    }

    private String say(Node n) { return phrasing.task(n.task(), n.self()); }
}
