package org.reknit.symbolic;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.BitSet;
import java.util.List;
import org.reknit.model.Literal;

/**
 * What the delete relaxation says about a {@link GroundTask} before any search: goals that no plan can
 * reach, and a lower bound on the length of every plan. Its tables are made on first use and kept with the
 * task, which is reused for every goal of one world.
 */
final class RelaxedAnalysis {
    private final GroundTask task;

    RelaxedAnalysis(GroundTask task) {
        this.task = task;
    }

    /**
     * Why the goal cannot be reached even with deletes ignored, or null when it might be. Only fluent
     * literals are judged; derived predicates and builtins are assumed reachable.
     */
    String unreachableGoal(PlanningProblem problem, Vocabulary vocabulary) {
        for (Literal l : problem.goal()) {
            if (!vocabulary.isFluent(l.atom().indicator())) continue;
            if (l.positive()) {
                if (task.reachable().stream().noneMatch(a -> GroundTask.matches(l.atom(), a))) {
                    return "goal " + l + " is unreachable even ignoring delete effects";
                }
            } else if (GroundTask.isGround(l.atom())) {
                GroundAtom a = GroundTask.groundGoalAtom(l.atom());
                if (keepsHolding(a, problem)) {
                    return "goal " + l + " cannot hold: " + a + " is true and no applicable operator deletes it";
                }
            }
        }
        return null;
    }

    /**
     * A lower bound on the length of every plan for the goal's ground positive fluents, admissible with
     * deletes and derived preconditions present: the larger of two classical bounds. One is h_max, the
     * first layer of the relaxed planning graph at which all of them are reached. The other counts
     * unique-achiever landmarks: a false goal fluent with a single producer needs that producer in every
     * plan, and so do the false fluent preconditions of such a producer, recursively; distinct landmarks
     * are distinct steps. Returns 0 when it knows nothing (goal literals that are not ground fluents are
     * ignored, and any atom never reachable is left to {@link #unreachableGoal}).
     */
    int planLengthLowerBound(List<Literal> goal, Vocabulary vocabulary) {
        int[] fluents = task.positiveGroundFluents(goal, vocabulary);
        if (fluents == null) return 0;
        List<Integer> targets = new ArrayList<>();
        for (int id : fluents) if (!task.initial().get(id)) targets.add(id);
        if (targets.isEmpty()) return 0;
        int[] level = relaxedLevels();
        int hMax = 0;
        for (int id : targets) hMax = Math.max(hMax, level[id]);
        return Math.max(hMax, uniqueAchieverLandmarks(targets));
    }

    private int[][] producers;
    private int[] levels;

    /** The first relaxed layer of each fluent (Integer.MAX_VALUE when never reached), computed once. */
    private int[] relaxedLevels() {
        if (levels != null) return levels;
        int[] level = new int[task.atoms().size()];
        java.util.Arrays.fill(level, Integer.MAX_VALUE);
        for (int id = task.initial().nextSetBit(0); id >= 0; id = task.initial().nextSetBit(id + 1)) level[id] = 0;
        boolean[] fired = new boolean[task.operators().size()];
        for (int layer = 0; ; layer++) {
            List<int[]> adds = new ArrayList<>();
            for (int i = 0; i < task.operators().size(); i++) {
                if (fired[i]) continue;
                GroundOperator op = task.operators().get(i);
                boolean ready = true;
                for (int p : op.pos()) if (level[p] > layer) { ready = false; break; }
                if (ready) {
                    fired[i] = true;
                    adds.add(op.add());
                }
            }
            if (adds.isEmpty()) break;
            for (int[] add : adds) for (int a : add) if (level[a] == Integer.MAX_VALUE) level[a] = layer + 1;
        }
        levels = level;
        return level;
    }

    private int uniqueAchieverLandmarks(List<Integer> targets) {
        if (producers == null) {
            List<List<Integer>> by = new ArrayList<>();
            for (int i = 0; i < task.atoms().size(); i++) by.add(new ArrayList<>());
            for (int i = 0; i < task.operators().size(); i++) for (int a : task.operators().get(i).add()) by.get(a).add(i);
            producers = new int[task.atoms().size()][];
            for (int i = 0; i < task.atoms().size(); i++) producers[i] = by.get(i).stream().mapToInt(Integer::intValue).distinct().toArray();
        }
        BitSet landmarks = new BitSet();
        BitSet seen = new BitSet();
        ArrayDeque<Integer> open = new ArrayDeque<>(targets);
        while (!open.isEmpty()) {
            int fluent = open.poll();
            if (seen.get(fluent)) continue;
            seen.set(fluent);
            if (producers[fluent].length != 1) continue;
            int op = producers[fluent][0];
            if (landmarks.get(op)) continue;
            landmarks.set(op);
            for (int p : task.operators().get(op).pos()) if (!task.initial().get(p)) open.add(p);
        }
        return landmarks.cardinality();
    }

    private boolean keepsHolding(GroundAtom a, PlanningProblem problem) {
        return problem.initial().contains(a) && task.reachable().contains(a) && !task.deletable().contains(a);
    }
}
