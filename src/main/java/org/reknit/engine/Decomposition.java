package org.reknit.engine;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.reknit.model.Recipe;

/**
 * The recipe a node was decomposed by, and the child nodes of its steps. A repair may add children that
 * belong to no recipe step; {@code recipe} is null for a decomposition made only of repair steps.
 */
public final class Decomposition {
    private final Recipe recipe;
    private final List<Node> children = new ArrayList<>();
    private final Map<String, Node> byStep = new LinkedHashMap<>();

    Decomposition(Recipe recipe) {
        this.recipe = recipe;
    }

    public Recipe recipe() {
        return recipe;
    }

    public List<Node> children() {
        return children;
    }

    /** The node of a step variable ({@code $b} gives the node of step {@code b}). */
    public Node step(String name) {
        return byStep.get(name);
    }

    Map<String, Node> stepNodes() {
        return byStep;
    }

    void add(Node child) {
        children.add(child);
        if (child.stepName() != null) byStep.putIfAbsent(child.stepName(), child);
    }

    void insert(int index, Node child) {
        children.add(index, child);
    }
}
