package org.reknit.experiment;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.TreeSet;

/**
 * Grows a tree of the given shape and wires its world so that the undisturbed run succeeds: conditions
 * read only facts that are already true when they are checked (facts only ever become true), and the
 * recipes that must not be taken are blocked by a fact that becomes true only after the task is done.
 * Half of the primitives with a precondition get a hidden requirement: a fact their grounding script
 * needs that the procedural precondition forgets to test, while the symbolic twin does test it (the
 * symbolic model knows more than the procedure; this is what makes postcondition breakdowns repairable).
 * The symbolic level is applied last, by comparing one uniform draw per condition with the level; the
 * draws happen whatever the level, so the tree does not depend on it.
 */
final class SyntheticTreeBuilder {
    private static final double NO_PRECONDITION = 0.15;
    private static final double SECOND_FACT = 0.4;
    private static final double RECENT_FACT = 0.7;
    private static final double HIDDEN_REQUIREMENT = 0.5;

    private final Shape shape;
    private final double level;
    private final Random random;
    private final List<SyntheticTask> primitives = new ArrayList<>();
    private final List<SyntheticTask> abstracts = new ArrayList<>();
    private int nextId;
    private int initialFacts;
    private int spareFacts;

    SyntheticTreeBuilder(Shape shape, double level, Random random) {
        this.shape = shape;
        this.level = level;
        this.random = random;
    }

    SyntheticTree build() {
        SyntheticTask root = grow(0);
        initialFacts = Math.max(2, shape.steps());
        assign(root);
        return new SyntheticTree(root, primitives, abstracts, initialFacts, spareFacts);
    }

    private SyntheticTask grow(int depth) {
        SyntheticTask task = new SyntheticTask("T" + nextId++);
        if (depth == shape.depth()) {
            task.order = primitives.size();
            task.firstOrder = task.order;
            task.lastOrder = task.order;
            primitives.add(task);
            return task;
        }
        abstracts.add(task);
        for (int s = 0; s < shape.steps(); s++) task.children.add(grow(depth + 1));
        task.firstOrder = task.children.get(0).firstOrder;
        task.lastOrder = task.children.get(task.children.size() - 1).lastOrder;
        return task;
    }

    private void assign(SyntheticTask task) {
        if (task.primitive()) {
            assignPrimitive(task);
            return;
        }
        int available = initialFacts + task.firstOrder;
        task.chosenRecipe = random.nextInt(shape.recipes());
        for (int r = 0; r < shape.recipes(); r++) {
            int[] facts;
            if (r == task.chosenRecipe) {
                facts = pick(available, random.nextDouble() < SECOND_FACT ? 2 : 1);
            } else {
                TreeSet<Integer> blocked = new TreeSet<>();
                blocked.add(blocker(task));
                if (random.nextBoolean()) blocked.add(pickOne(available));
                facts = blocked.stream().mapToInt(Integer::intValue).toArray();
            }
            task.applicability.add(facts);
            task.applicabilityTwin.add(keepsTwin());
        }
        for (SyntheticTask child : task.children) assign(child);
    }

    private void assignPrimitive(SyntheticTask task) {
        task.effect = initialFacts + task.order;
        int available = initialFacts + task.order;
        if (random.nextDouble() >= NO_PRECONDITION) {
            task.precondition = pick(available, random.nextDouble() < SECOND_FACT ? 2 : 1);
            if (random.nextDouble() < HIDDEN_REQUIREMENT && available > task.precondition.length) {
                task.hiddenRequirement = pickOutside(available, task.precondition);
            }
        }
        task.preconditionTwin = keepsTwin();
        task.postconditionTwin = keepsTwin();
    }

    private boolean keepsTwin() {
        return random.nextDouble() < level;
    }

    /** A fact false while the task runs: produced just after it, or a spare fact when nothing follows. */
    private int blocker(SyntheticTask task) {
        int from = task.lastOrder + 1;
        if (from < primitives.size()) {
            return initialFacts + from + random.nextInt(Math.min(shape.steps(), primitives.size() - from));
        }
        return initialFacts + primitives.size() + spareFacts++;
    }

    /** Distinct facts among the first {@code available}, mostly recent ones (local causal chains). */
    private int[] pick(int available, int count) {
        TreeSet<Integer> chosen = new TreeSet<>();
        int wanted = Math.min(count, available);
        while (chosen.size() < wanted) chosen.add(pickOne(available));
        return chosen.stream().mapToInt(Integer::intValue).toArray();
    }

    private int pickOutside(int available, int[] taken) {
        while (true) {
            int f = pickOne(available);
            if (java.util.Arrays.stream(taken).noneMatch(t -> t == f)) return f;
        }
    }

    private int pickOne(int available) {
        if (random.nextDouble() < RECENT_FACT) {
            return available - 1 - random.nextInt(Math.min(available, 2 * shape.steps()));
        }
        return random.nextInt(available);
    }
}
