package org.reknit.interaction;

import java.util.List;

import org.reknit.engine.Node;
import org.reknit.model.Recipe;

/**
 * The task tree in CETask's status format: one bracketed line per plan, indented three spaces a level,
 * "User"/"System" before a primitive whose {@code external} is set, the recipe when it must be said, then
 * the flags {@code -optional}, {@code -live} or {@code -succeeded}/{@code -failed}/{@code -done}, and
 * {@code <-focus}.
 */
final class StatusTree {
    private final PlanTree tree;
    private final Phrasing phrasing;

    StatusTree(PlanTree tree, Phrasing phrasing) {
        this.tree = tree;
        this.phrasing = phrasing;
    }

    /** The tops with a blank line before and after, or "" when there is no task. */
    String print(List<Node> tops, Node focus) {
        if (tops.isEmpty()) return "";
        StringBuilder out = new StringBuilder("\n");
        for (Node top : tops) line(out, top, 0, focus);
        return out.append('\n').toString();
    }

    private void line(StringBuilder out, Node n, int depth, Node focus) {
        out.append("   ".repeat(depth)).append('[');
        if (phrasing.verbose() && n.stepName() != null) out.append(n.stepName()).append(": ");
        Object external = tree.engine().runtime().get(n.self(), "external");
        String text = phrasing.task(n.task(), n.self());
        if (tree.isPrimitive(n) && !tree.engine().runtime().isUndefined(external)) {
            boolean user = Boolean.TRUE.equals(tree.engine().runtime().toJava(external));
            out.append(Phrasing.capitalize(phrasing.word(user ? "user@word" : "system@word"))).append(' ').append(text);
        } else {
            out.append(Phrasing.capitalize(text));
        }
        Recipe r = n.decomposition() == null ? null : n.decomposition().recipe();
        if (r != null && (phrasing.verbose() || tree.recipes(n.task()).size() > 1 || phrasing.hasFormat(r))) {
            out.append(' ').append(phrasing.recipe(r));
        }
        out.append(']');
        if (n.isOptionalStep()) out.append(" -optional");
        if (tree.isLive(n)) out.append(" -live");
        else if (tree.isSucceeded(n)) out.append(" -succeeded");
        else if (tree.isFailed(n)) out.append(" -failed");
        else if (tree.isDone(n)) out.append(" -done");
        else if (n.isSuperseded()) out.append(" -superseded");
        if (n.isRepairStep()) out.append(" -repair").append(n.repairNumber());
        if (n == focus) out.append(" <-focus");
        out.append('\n');
        for (Node c : n.children()) line(out, c, depth + 1, focus);
    }
}
