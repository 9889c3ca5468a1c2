package org.reknit.repair;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.reknit.engine.Breakdown;
import org.reknit.engine.BreakdownKind;
import org.reknit.engine.Node;
import org.reknit.model.Condition;
import org.reknit.model.ModelSet;
import org.reknit.model.Recipe;
import org.reknit.model.Step;
import org.reknit.model.TaskClass;
import org.reknit.model.TaskRef;
import org.reknit.script.Truth;

/**
 * Collects the candidate goals of a breakdown over the whole tree and orders them (the contract, section 6,
 * lines 2-3): by distance from the broken node in the undirected tree; ties go to the condition that broke,
 * then preconditions before applicability before postconditions, then the order in which one depth-first,
 * left-to-right walk meets their tasks. Tasks not yet expanded contribute through the recipes they could
 * take (not those already tried or seen inapplicable), to a bounded depth; a task already on the expansion
 * path is not expanded again, so recursive models are safe.
 */
final class CandidateCollector {
    private final ModelSet models;
    private final int expansionDepth;

    CandidateCollector(ModelSet models, int expansionDepth) {
        this.models = models;
        this.expansionDepth = expansionDepth;
    }

    List<Candidate> collect(Node goal, Breakdown breakdown) {
        Walk w = new Walk(breakdown);
        for (Node n = breakdown.node(); n != null; n = n.parent()) w.upFromBroken.put(n, w.upFromBroken.size());
        // The goal's siblings on the agenda that are repair steps were spliced before a goal (for its own
        // precondition); other goals beside it (a dialogue's) are not this breakdown's.
        if (goal.parent() == null) visit(goal, w);
        else for (Node top : goal.parent().children()) if (top == goal || top.isRepairStep()) visit(top, w);
        w.out.sort(Comparator.comparingInt(Candidate::distance)
                .thenComparing(c -> !c.broken())
                .thenComparingInt(Candidate::kindRank)
                .thenComparingDouble(Candidate::walkOrder));
        return w.out;
    }

    /** The state of one collection: the breakdown, distances up from it, the walk counter and the result. */
    private static final class Walk {
        final Breakdown breakdown;
        final Map<Node, Integer> upFromBroken = new HashMap<>();
        final List<Candidate> out = new ArrayList<>();
        int order;

        Walk(Breakdown breakdown) {
            this.breakdown = breakdown;
        }
    }

    private void visit(Node n, Walk w) {
        boolean isBroken = n == w.breakdown.node();
        // A finished task (done, superseded, retried...) has nothing left to plan for, except the broken one.
        if (n.isFinished() && !isBroken) return;
        int order = w.order++;
        int distance = distance(n, w.upFromBroken);
        TaskClass t = n.task();
        BreakdownKind broke = isBroken ? w.breakdown.kind() : null;
        Condition pre = t.precondition();
        if (hasTwin(pre) && n.evaluated(Condition.Kind.PRECONDITION) != Truth.TRUE) {
            w.out.add(new Candidate(Condition.Kind.PRECONDITION, n, List.of(), t, null, pre.symbolic(), distance,
                    broke == BreakdownKind.PRECONDITION, order));
        }
        List<Recipe> recipes = models.recipesFor(t.ref());
        if (n.decomposition() == null && !recipes.isEmpty()) {
            if (allRecipesFalse(n, recipes)) {
                for (Recipe r : recipes) {
                    if (!hasTwin(r.applicable())) continue;
                    w.out.add(new Candidate(Condition.Kind.APPLICABILITY, n, List.of(), t, r, r.applicable().symbolic(),
                            distance, broke == BreakdownKind.APPLICABILITY, order));
                }
            }
            Set<TaskRef> onPath = new HashSet<>();
            onPath.add(t.ref());
            expand(n, t, takeable(n, recipes), new ArrayList<>(), onPath, distance, w);
        }
        Condition post = t.postcondition();
        if (hasTwin(post) && n.evaluated(Condition.Kind.POSTCONDITION) != Truth.TRUE) {
            w.out.add(new Candidate(Condition.Kind.POSTCONDITION, n, List.of(), t, null, post.symbolic(), distance,
                    broke == BreakdownKind.POSTCONDITION, order));
        }
        // Steps kept from recipes abandoned by a retry are history (not children), so they are not candidates.
        for (Node c : n.children()) visit(c, w);
    }

    /** The steps of the recipes a task could still take, as if expanded; each step is one walk position. */
    private void expand(Node owner, TaskClass task, List<Recipe> recipes, List<Candidate.Hop> path,
                        Set<TaskRef> onPath, int distance, Walk w) {
        if (path.size() >= expansionDepth) return;
        for (Recipe r : recipes) {
            for (Step s : r.steps()) {
                TaskClass st = s.task() == null ? null : models.task(s.task());
                if (st == null) continue;
                List<Candidate.Hop> here = new ArrayList<>(path);
                here.add(new Candidate.Hop(r, s));
                int dist = distance + here.size();
                int order = w.order++;
                Condition pre = st.precondition();
                if (hasTwin(pre)) {
                    w.out.add(new Candidate(Condition.Kind.PRECONDITION, owner, here, st, null, pre.symbolic(), dist, false, order));
                }
                List<Recipe> inner = models.recipesFor(st.ref());
                if (!inner.isEmpty() && onPath.add(st.ref())) {
                    expand(owner, st, inner, here, onPath, distance, w);
                    onPath.remove(st.ref());
                }
                Condition post = st.postcondition();
                if (hasTwin(post)) {
                    w.out.add(new Candidate(Condition.Kind.POSTCONDITION, owner, here, st, null, post.symbolic(), dist, false, order));
                }
            }
        }
    }

    /** Recipes the node has neither tried nor seen evaluate to false: the ones it could take. */
    private static List<Recipe> takeable(Node n, List<Recipe> recipes) {
        List<Recipe> out = new ArrayList<>();
        Set<Recipe> tried = n.triedRecipes();
        for (Recipe r : recipes) {
            if (tried.contains(r) || n.applicability().get(r) == Truth.FALSE) continue;
            out.add(r);
        }
        return out;
    }

    private static boolean hasTwin(Condition c) {
        return c != null && c.symbolic() != null;
    }

    private static boolean allRecipesFalse(Node n, List<Recipe> recipes) {
        Map<Recipe, Truth> seen = n.applicability();
        for (Recipe r : recipes) {
            if (seen.get(r) != Truth.FALSE) return false;
        }
        return true;
    }

    /** Shortest path in the undirected tree: up from {@code n} to the first ancestor of the broken node, then down. */
    private static int distance(Node n, Map<Node, Integer> upFromBroken) {
        int down = 0;
        for (Node a = n; a != null; a = a.parent()) {
            Integer up = upFromBroken.get(a);
            if (up != null) return up + down;
            down++;
        }
        return Integer.MAX_VALUE / 2;
    }
}
