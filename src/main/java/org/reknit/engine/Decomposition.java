package org.reknit.engine;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.reknit.model.Recipe;

/**
 * The recipe a node was decomposed by, and the child nodes of its steps ({@code C} is the node type: the
 * decomposition only keeps them, in order and by step name). A repair may add children that belong to no
 * recipe step; {@code recipe} is null for a decomposition made only of repair steps.
 */
public final class Decomposition<C> {
    private final Recipe recipe;
    private final List<C> children = new ArrayList<>();
    private final Map<String, C> byStep = new LinkedHashMap<>();
    /** Children before this index were all finished in epoch {@link #prefixEpoch}; the visit starts there. */
    private int finishedPrefix;
    private int prefixEpoch = -1;

    Decomposition(Recipe recipe) {
        this.recipe = recipe;
    }

    public Recipe recipe() {
        return recipe;
    }

    public List<C> children() {
        return children;
    }

    /** The node of a step variable ({@code $b} gives the node of step {@code b}). */
    public C step(String name) {
        return byStep.get(name);
    }

    /** Appends a child; {@code stepName} is null for a child of no recipe step (a repair step). */
    void add(String stepName, C child) {
        children.add(child);
        if (stepName != null) byStep.putIfAbsent(stepName, child);
    }

    /** The step names and their nodes, for a snapshot ({@link EngineState.DecompositionState}). */
    Map<String, C> stepMap() {
        return java.util.Collections.unmodifiableMap(byStep);
    }

    /** Restoring a snapshot: the node of a step name, as {@link #add} recorded it. */
    void restoreStep(String stepName, C child) {
        byStep.put(stepName, child);
    }

    void insert(int index, C child) {
        children.add(index, child);
        prefixEpoch = -1;
    }

    /** Where a visit may start: every child before it is finished (valid only within one epoch). */
    int finishedPrefix(Epoch epoch) {
        return epoch != null && prefixEpoch == epoch.value() ? finishedPrefix : 0;
    }

    void finishedUpTo(int index, Epoch epoch) {
        if (epoch == null) return;
        finishedPrefix = index;
        prefixEpoch = epoch.value();
    }
}
