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
 * then preconditions before applicability before postconditions, then depth-first, left-to-right order.
 * Tasks not yet expanded contribute through the recipes they could take, to a bounded depth; a task already
 * on the expansion path is not expanded again, so recursive models are safe.
 */
final class CandidateCollector {
    private final ModelSet models;
    private final int expansionDepth;

    CandidateCollector(ModelSet models, int expansionDepth) {
        this.models = models;
        this.expansionDepth = expansionDepth;
    }

    List<Candidate> collect(Node goal, Breakdown breakdown) {
        Map<Node, Integer> upFromBroken = new HashMap<>();
        int d = 0;
        for (Node n = breakdown.node(); n != null; n = n.parent()) upFromBroken.put(n, d++);
        List<Candidate> out = new ArrayList<>();
        int[] walk = {0};
        visit(goal, breakdown, upFromBroken, out, walk);
        out.sort(Comparator.comparingInt(Candidate::distance)
                .thenComparing(c -> !c.broken())
                .thenComparingInt(Candidate::kindRank)
                .thenComparingDouble(Candidate::walkOrder));
        return out;
    }

    private void visit(Node n, Breakdown b, Map<Node, Integer> up, List<Candidate> out, int[] walk) {
        int order = walk[0]++;
        boolean isBroken = n == b.node();
        if (n.isFinished() && !isBroken) return;
        int distance = distance(n, up);
        TaskClass t = n.task();
        Condition pre = t.precondition();
        if (pre != null && pre.symbolic() != null && n.evaluated(Condition.Kind.PRECONDITION) != Truth.TRUE) {
            out.add(new Candidate(Condition.Kind.PRECONDITION, n, List.of(), t, null, pre.symbolic(), distance,
                    isBroken && b.kind() == BreakdownKind.PRECONDITION, order));
        }
        List<Recipe> recipes = models.recipesFor(t.ref());
        if (n.decomposition() == null && !recipes.isEmpty()) {
            if (allRecipesFalse(n, recipes)) {
                for (Recipe r : recipes) {
                    Condition app = r.applicable();
                    if (app == null || app.symbolic() == null) continue;
                    out.add(new Candidate(Condition.Kind.APPLICABILITY, n, List.of(), t, r, app.symbolic(), distance,
                            isBroken && b.kind() == BreakdownKind.APPLICABILITY, order));
                }
            }
            Set<TaskRef> onPath = new HashSet<>();
            onPath.add(t.ref());
            expand(n, t, new ArrayList<>(), onPath, distance, order, out);
        }
        Condition post = t.postcondition();
        if (post != null && post.symbolic() != null && n.evaluated(Condition.Kind.POSTCONDITION) != Truth.TRUE) {
            out.add(new Candidate(Condition.Kind.POSTCONDITION, n, List.of(), t, null, post.symbolic(), distance,
                    isBroken && b.kind() == BreakdownKind.POSTCONDITION, order));
        }
        for (Node c : n.children()) visit(c, b, up, out, walk);
        // Steps kept from recipes abandoned by a retry are history, not candidates.
    }

    private void expand(Node owner, TaskClass task, List<Candidate.Hop> path, Set<TaskRef> onPath, int distance,
                        int order, List<Candidate> out) {
        if (path.size() >= expansionDepth) return;
        List<Recipe> recipes = models.recipesFor(task.ref());
        for (int ri = 0; ri < recipes.size(); ri++) {
            Recipe r = recipes.get(ri);
            for (int si = 0; si < r.steps().size(); si++) {
                Step s = r.steps().get(si);
                TaskClass st = s.task() == null ? null : models.task(s.task());
                if (st == null) continue;
                List<Candidate.Hop> here = new ArrayList<>(path);
                here.add(new Candidate.Hop(r, s));
                int dist = distance + here.size();
                double walkOrder = order + fraction(here, ri, si);
                Condition pre = st.precondition();
                if (pre != null && pre.symbolic() != null) {
                    out.add(new Candidate(Condition.Kind.PRECONDITION, owner, here, st, null, pre.symbolic(), dist, false, walkOrder));
                }
                if (!onPath.contains(st.ref()) && !models.recipesFor(st.ref()).isEmpty()) {
                    onPath.add(st.ref());
                    expand(owner, st, here, onPath, distance, order, out);
                    onPath.remove(st.ref());
                }
                Condition post = st.postcondition();
                if (post != null && post.symbolic() != null) {
                    out.add(new Candidate(Condition.Kind.POSTCONDITION, owner, here, st, null, post.symbolic(), dist, false,
                            walkOrder + 1e-9));
                }
            }
        }
    }

    /** Keeps candidates inside an unexpanded node in depth-first order, after the node, before its next sibling. */
    private static double fraction(List<Candidate.Hop> path, int ri, int si) {
        double f = 0;
        double scale = 0.5;
        for (int i = 0; i < path.size(); i++) {
            scale /= 64;
            f += scale * (1 + (i == path.size() - 1 ? ri * 8 + si : 0));
        }
        return f;
    }

    private static boolean allRecipesFalse(Node n, List<Recipe> recipes) {
        Map<Recipe, Truth> seen = n.applicability();
        for (Recipe r : recipes) {
            if (seen.get(r) != Truth.FALSE) return false;
        }
        return true;
    }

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
