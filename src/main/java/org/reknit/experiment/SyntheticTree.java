package org.reknit.experiment;

import java.util.ArrayList;
import java.util.List;

/**
 * A generated task tree and its world: facts {@code 0..initialFacts-1} start true, fact
 * {@code initialFacts + i} is the effect of the i-th primitive in execution order, and the remaining
 * {@code spareFacts} start false and are never produced (they block recipes that must stay untaken).
 */
final class SyntheticTree {
    final SyntheticTask root;
    final List<SyntheticTask> primitivesInOrder;
    final List<SyntheticTask> abstractsInPreorder;
    final int initialFacts;
    final int spareFacts;

    SyntheticTree(SyntheticTask root, List<SyntheticTask> primitivesInOrder, List<SyntheticTask> abstractsInPreorder,
                  int initialFacts, int spareFacts) {
        this.root = root;
        this.primitivesInOrder = List.copyOf(primitivesInOrder);
        this.abstractsInPreorder = List.copyOf(abstractsInPreorder);
        this.initialFacts = initialFacts;
        this.spareFacts = spareFacts;
    }

    int factCount() {
        return initialFacts + primitivesInOrder.size() + spareFacts;
    }

    boolean initiallyTrue(int fact) {
        return fact < initialFacts;
    }

    /** The primitive whose effect is the fact, or null for initial and spare facts. */
    SyntheticTask producer(int fact) {
        int order = fact - initialFacts;
        return order >= 0 && order < primitivesInOrder.size() ? primitivesInOrder.get(order) : null;
    }

    List<SyntheticTask> tasksInPreorder() {
        List<SyntheticTask> all = new ArrayList<>();
        collect(root, all);
        return all;
    }

    private static void collect(SyntheticTask task, List<SyntheticTask> into) {
        into.add(task);
        for (SyntheticTask child : task.children) collect(child, into);
    }

    static String fact(int index) {
        return "f" + index;
    }
}
