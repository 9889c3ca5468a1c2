package org.reknit.engine;

import java.util.List;
import java.util.Map;

import org.reknit.model.Condition;
import org.reknit.model.TaskRef;
import org.reknit.script.Truth;

/**
 * Everything an {@link Engine} knows, as plain data for a session's snapshot: every node it made (in serial
 * order, the hidden agenda first) with the facts its transitions set, and the engine's counters. A node's
 * {@code $this} (and the view its conditions see after an occurrence with modified inputs) are JavaScript values:
 * here they are indexes into the list of values the caller keeps with the JavaScript world
 * ({@link Engine#exportState}, {@link Engine#importState}). What the engine only caches (released, settled,
 * finished prefixes, the walk's stack) is not kept: it is found again on the next step.
 *
 * @param steps                 engine steps taken (the bound {@link EngineOptions#maxSteps()} counts them)
 * @param primitivesRun         primitives executed so far
 * @param executed              the serials of the primitives executed, in order
 * @param goal                  the goal's serial, or -1
 * @param guide                 {@link Engine#guideExecutesOnlyScriptedSteps}
 * @param askAboutOptionalSteps {@link Engine#askAboutOptionalSteps}
 * @param pending               a breakdown the host's report found, which the next step returns; or null
 * @param unexplained           reported occurrences nothing explained
 * @param nodes                 every node made, by serial
 */
public record EngineState(int steps, int primitivesRun, List<Integer> executed, int goal, boolean guide,
                          boolean askAboutOptionalSteps, Pending pending, List<Unexplained> unexplained,
                          List<NodeState> nodes) {
    public EngineState {
        executed = List.copyOf(executed);
        unexplained = List.copyOf(unexplained);
        nodes = List.copyOf(nodes);
    }

    /** A breakdown waiting to be returned by the next step. */
    public record Pending(BreakdownKind kind, int node, String detail) { }

    /** A reported occurrence that no open node explained. */
    public record Unexplained(String task, String reason) { }

    /**
     * One node. {@code stepRecipe} and {@code stepName} say which step of which recipe of the parent's task it
     * is (null for the goal, repair steps and steps of a {@code @decomposition} script); {@code self} and
     * {@code view} index the JavaScript values ({@code view} is -1 when there is none).
     */
    public record NodeState(int serial, TaskRef task, int parent, String stepRecipe, String stepName, boolean optional,
                            RepairStep repair, int self, int view, boolean occurred, Verdict verdict, boolean complete,
                            boolean superseded, boolean retried, boolean passed, boolean inapplicable,
                            boolean beforeFired, boolean accepted, boolean authorized, int failedAttempts,
                            boolean resumedByRepair, DecompositionState decomposition,
                            List<DecompositionState> history, List<String> triedRecipes, List<String> setUpward,
                            List<Integer> predecessors, boolean chained, int firstCopy,
                            Map<Condition.Kind, Truth> evaluated, List<Applicability> applicability) { }

    /** A decomposition: its recipe's id (null for one made of repair steps or a script), children, and step names. */
    public record DecompositionState(String recipe, List<Integer> children, Map<String, Integer> steps) { }

    /** The recorded applicability of one recipe, in evaluation order. */
    public record Applicability(String recipe, Truth value) { }
}
