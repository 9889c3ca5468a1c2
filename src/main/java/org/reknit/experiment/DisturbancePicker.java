package org.reknit.experiment;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Random;
import java.util.Set;

/**
 * Chooses the trial's breakdown kind and the event that causes it. The event falsifies the facts a
 * condition still ahead needs and, with some probability, one or two links of the chain that produced
 * them, so that a repair has to re-establish a short chain (plans longer than one step).
 * <ul>
 *   <li>precondition: {@code before} a primitive, falsify a fact of its precondition;</li>
 *   <li>applicability: {@code before} an abstract task, falsify the facts of the recipe it would take
 *       (its other recipes are blocked already);</li>
 *   <li>postcondition: {@code atStep} of a primitive (just before it executes), falsify its hidden
 *       requirement: the procedural precondition still holds, the grounding script does nothing, and
 *       the postcondition is false.</li>
 * </ul>
 */
final class DisturbancePicker {
    private static final TrialBreakdown[] KINDS =
            {TrialBreakdown.PRECONDITION, TrialBreakdown.APPLICABILITY, TrialBreakdown.POSTCONDITION};

    private final SyntheticTree tree;
    private final Random random;

    DisturbancePicker(SyntheticTree tree, Random random) {
        this.tree = tree;
        this.random = random;
    }

    Disturbance pick() {
        TrialBreakdown kind = KINDS[random.nextInt(KINDS.length)];
        int chainLinks = chainLinks();
        List<SyntheticTask> withPrecondition = tree.primitivesInOrder.stream()
                .filter(SyntheticTask::hasPrecondition).toList();
        List<SyntheticTask> withHidden = tree.primitivesInOrder.stream()
                .filter(t -> t.hiddenRequirement >= 0).toList();
        if (kind == TrialBreakdown.POSTCONDITION && withHidden.isEmpty()) kind = TrialBreakdown.PRECONDITION;
        if (kind == TrialBreakdown.PRECONDITION && withPrecondition.isEmpty()) kind = TrialBreakdown.APPLICABILITY;
        if (kind == TrialBreakdown.APPLICABILITY) return applicability(chainLinks);
        if (kind == TrialBreakdown.PRECONDITION) {
            SyntheticTask target = withPrecondition.get(random.nextInt(withPrecondition.size()));
            List<String> falsified = facts(withChain(Set.of(preferProduced(target.precondition)), chainLinks, Set.of()));
            return new Disturbance(kind, target.id, target.id, null, falsified);
        }
        SyntheticTask target = withHidden.get(random.nextInt(withHidden.size()));
        // The procedural precondition must stay true, or the engine reports a precondition breakdown.
        Set<Integer> keep = new java.util.HashSet<>();
        for (int f : target.precondition) keep.add(f);
        List<String> falsified = facts(withChain(Set.of(target.hiddenRequirement), chainLinks, keep));
        return new Disturbance(kind, target.id, null, target.order + 1, falsified);
    }

    private Disturbance applicability(int chainLinks) {
        List<SyntheticTask> candidates = tree.abstractsInPreorder.size() > 1
                ? tree.abstractsInPreorder.subList(1, tree.abstractsInPreorder.size())
                : tree.abstractsInPreorder;
        SyntheticTask target = candidates.get(random.nextInt(candidates.size()));
        Set<Integer> start = new LinkedHashSet<>();
        for (int f : target.applicability.get(target.chosenRecipe)) start.add(f);
        return new Disturbance(TrialBreakdown.APPLICABILITY, target.id, target.id, null,
                facts(withChain(start, chainLinks, Set.of())));
    }

    /** 0 links half of the time, 1 in 30 %, 2 in 20 %. */
    private int chainLinks() {
        double u = random.nextDouble();
        return u < 0.5 ? 0 : u < 0.8 ? 1 : 2;
    }

    /** A fact of the condition that some task produces, if there is one (so a repair is possible at all). */
    private int preferProduced(int[] condition) {
        List<Integer> produced = new ArrayList<>();
        for (int f : condition) if (tree.producer(f) != null) produced.add(f);
        if (produced.isEmpty()) return condition[random.nextInt(condition.length)];
        return produced.get(random.nextInt(produced.size()));
    }

    private Set<Integer> withChain(Set<Integer> start, int links, Set<Integer> keep) {
        Set<Integer> all = new LinkedHashSet<>(start);
        List<Integer> frontier = new ArrayList<>(start);
        for (int link = 0; link < links; link++) {
            List<Integer> next = new ArrayList<>();
            for (int fact : frontier) {
                SyntheticTask producer = tree.producer(fact);
                if (producer == null) continue;
                List<Integer> support = new ArrayList<>();
                for (int f : producer.scriptRequirements()) {
                    if (tree.producer(f) != null && !keep.contains(f)) support.add(f);
                }
                if (support.isEmpty()) continue;
                int chosen = support.get(random.nextInt(support.size()));
                if (all.add(chosen)) next.add(chosen);
            }
            frontier = next;
        }
        return all;
    }

    private static List<String> facts(Set<Integer> indices) {
        return indices.stream().sorted().map(SyntheticTree::fact).toList();
    }
}
