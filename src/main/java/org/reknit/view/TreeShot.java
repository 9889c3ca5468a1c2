package org.reknit.view;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;
import java.util.Map;

import org.reknit.engine.Decomposition;
import org.reknit.engine.Node;
import org.reknit.engine.NodeStatus;
import org.reknit.model.Condition;
import org.reknit.model.Recipe;
import org.reknit.script.Truth;

/**
 * The task tree at one moment, as plain data for pictures: taken from the live nodes without recursion (a
 * recursive recipe may make a tree of any depth) and cut at {@link #MAX_NODES} so a picture stays readable and
 * bounded. Items are in pre-order; each knows its parent's index. Retried attempts come before the current
 * children, as the text tree shows them.
 */
public record TreeShot(List<Item> items, int omitted) {
    public static final int MAX_NODES = 1_500;

    /**
     * One task instance. {@code marks} are the conditions as the text tree shows them ({@code pre T},
     * {@code post ?}, {@code app(r1) F}); {@code repair} is the number of the repair that spliced it, or 0.
     */
    public record Item(int parent, int depth, String name, String task, NodeStatus status, List<String> marks,
                       String recipe, int repair, boolean optional) {
        public Item {
            marks = List.copyOf(marks);
        }
    }

    public TreeShot {
        items = List.copyOf(items);
    }

    public static TreeShot of(Node root) {
        return of(List.of(root));
    }

    /** Several trees side by side, in order: the top-level plans of a dialogue. */
    public static TreeShot of(List<Node> roots) {
        List<Item> items = new ArrayList<>();
        Deque<Object[]> todo = new ArrayDeque<>();
        for (int i = roots.size() - 1; i >= 0; i--) todo.push(new Object[] {roots.get(i), -1, 0});
        int omitted = 0;
        while (!todo.isEmpty()) {
            Object[] next = todo.pop();
            Node n = (Node) next[0];
            if (items.size() >= MAX_NODES) {
                omitted++;
                continue;
            }
            int parent = (Integer) next[1];
            int depth = (Integer) next[2];
            int index = items.size();
            items.add(item(n, parent, depth));
            List<Node> kids = new ArrayList<>();
            for (Decomposition<Node> d : n.history()) kids.addAll(d.children());
            kids.addAll(n.children());
            for (int i = kids.size() - 1; i >= 0; i--) todo.push(new Object[] {kids.get(i), index, depth + 1});
        }
        return new TreeShot(items, omitted);
    }

    private static Item item(Node n, int parent, int depth) {
        List<String> marks = new ArrayList<>();
        if (n.task().precondition() != null) marks.add("pre " + mark(n.evaluated(Condition.Kind.PRECONDITION)));
        if (n.task().postcondition() != null) marks.add("post " + mark(n.evaluated(Condition.Kind.POSTCONDITION)));
        for (Map.Entry<Recipe, Truth> e : n.applicability().entrySet()) {
            if (e.getKey().applicable() != null) marks.add("app(" + e.getKey().id() + ") " + e.getValue().letter());
        }
        String recipe = n.decomposition() != null && n.decomposition().recipe() != null ? n.decomposition().recipe().id() : null;
        String name = n.isRepairStep() ? "+ " + n.repair().action()
                : n.stepName() == null ? n.taskId() : n.stepName() + ": " + n.taskId();
        return new Item(parent, depth, name, n.taskId(), n.status(), marks, recipe, n.repairNumber(), n.isOptionalStep());
    }

    private static char mark(Truth t) {
        return t == null ? '-' : t.letter();
    }

    /** The indices of each item's children, in order. */
    public List<List<Integer>> children() {
        List<List<Integer>> out = new ArrayList<>(items.size());
        for (int i = 0; i < items.size(); i++) out.add(new ArrayList<>());
        for (int i = 0; i < items.size(); i++) {
            int p = items.get(i).parent();
            if (p >= 0) out.get(p).add(i);
        }
        return out;
    }
}
