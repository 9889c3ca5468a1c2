package org.reknit.symbolic;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * h_max of a packed state for unit-cost actions: the first layer of the relaxed planning graph (deletes,
 * negative preconditions and derived preconditions ignored) at which every target fluent is reached. It
 * never overestimates the length of a plan, and it is consistent (one step lowers it by at most one), so A*
 * with it returns shortest plans without reopening states. {@link #UNREACHABLE} means no plan exists from
 * the state, since the relaxation only adds plans.
 */
final class HMax {
    static final int UNREACHABLE = Integer.MAX_VALUE;

    private final int[][] needs;      // fluent -> actions with it as a positive precondition
    private final int[] preconditions; // action -> number of distinct positive preconditions
    private final int[][] adds;
    private final int[] targets;
    private final int[] level;
    private final int[] missing;
    private final int[] queue;

    HMax(GroundTask task, int[] targetFluents) {
        List<GroundOperator> ops = task.operators();
        int fluents = task.atoms().size();
        List<List<Integer>> by = new ArrayList<>();
        for (int f = 0; f < fluents; f++) by.add(new ArrayList<>());
        preconditions = new int[ops.size()];
        adds = new int[ops.size()][];
        for (int i = 0; i < ops.size(); i++) {
            int[] pos = Arrays.stream(ops.get(i).pos()).distinct().toArray();
            preconditions[i] = pos.length;
            for (int p : pos) by.get(p).add(i);
            adds[i] = ops.get(i).add();
        }
        needs = new int[fluents][];
        for (int f = 0; f < fluents; f++) needs[f] = by.get(f).stream().mapToInt(Integer::intValue).toArray();
        targets = targetFluents.clone();
        level = new int[fluents];
        missing = new int[ops.size()];
        queue = new int[fluents];
    }

    /** h_max of {@code state}: 0 when every target holds, {@link #UNREACHABLE} when one never can. */
    int estimate(long[] state) {
        int open = 0;
        for (int t : targets) if ((state[t >>> 6] & (1L << t)) == 0) open++;
        if (open == 0) return 0;
        Arrays.fill(level, UNREACHABLE);
        System.arraycopy(preconditions, 0, missing, 0, missing.length);
        int head = 0;
        int tail = 0;
        for (int w = 0; w < state.length; w++) {
            for (long left = state[w]; left != 0; left &= left - 1) {
                int f = (w << 6) + Long.numberOfTrailingZeros(left);
                if (f < level.length) {
                    level[f] = 0;
                    queue[tail++] = f;
                }
            }
        }
        for (int i = 0; i < missing.length; i++) {
            if (missing[i] == 0) tail = fire(i, 1, tail);
        }
        // fluents leave the queue in order of level, so an action fires at 1 + the level of its last precondition
        while (head < tail) {
            int f = queue[head++];
            for (int i : needs[f]) {
                if (--missing[i] == 0) tail = fire(i, level[f] + 1, tail);
            }
        }
        int h = 0;
        for (int t : targets) {
            if (level[t] == UNREACHABLE) return UNREACHABLE;
            h = Math.max(h, level[t]);
        }
        return h;
    }

    private int fire(int action, int at, int tail) {
        for (int a : adds[action]) {
            if (level[a] == UNREACHABLE) {
                level[a] = at;
                queue[tail++] = a;
            }
        }
        return tail;
    }
}
