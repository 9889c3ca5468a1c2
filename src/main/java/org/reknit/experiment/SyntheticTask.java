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
    /** A fact the grounding script needs that the procedural precondition does not test, or -1. */
    int hiddenRequirement = -1;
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

    /** What the grounding script needs: the precondition plus the hidden requirement, sorted. */
    int[] scriptRequirements() {
        if (hiddenRequirement < 0) return precondition;
        int[] all = java.util.Arrays.copyOf(precondition, precondition.length + 1);
        all[precondition.length] = hiddenRequirement;
        java.util.Arrays.sort(all);
        return all;
    }
}
