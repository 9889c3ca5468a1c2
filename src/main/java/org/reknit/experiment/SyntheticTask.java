package org.reknit.experiment;

import java.util.ArrayList;
import java.util.List;

/**
 * One task of a generated tree, filled in by {@link SyntheticTreeBuilder}. Facts are indices into the
 * world ({@code f<index>}). Every recipe of an abstract task has the same steps (the children); recipes
 * differ only in their applicability, so the tree that runs is the same whichever recipe is taken.
 */
final class SyntheticTask {
    final String id;
    final List<SyntheticTask> children = new ArrayList<>();

    // abstract tasks
    int chosenRecipe;
    final List<int[]> applicability = new ArrayList<>();
    final List<Boolean> applicabilityTwin = new ArrayList<>();
    int firstOrder;
    int lastOrder;

    // primitive tasks
    int order = -1;
    int[] precondition = new int[0];
    int effect = -1;
    boolean preconditionTwin;
    boolean postconditionTwin;

    SyntheticTask(String id) {
        this.id = id;
    }

    boolean primitive() {
        return children.isEmpty();
    }

    boolean hasPrecondition() {
        return precondition.length > 0;
    }
}
