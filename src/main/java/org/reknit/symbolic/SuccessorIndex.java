package org.reknit.symbolic;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * Which ground actions apply in a packed state, on fluents alone, without testing every action: each action
 * is filed under one of its positive preconditions (the one fewest actions need), so a state looks only at
 * the actions filed under its true fluents, and at those with no positive precondition. The applicable ones
 * come out in problem order, which keeps the search's order of expansion, and so its plans, unchanged.
 */
final class SuccessorIndex {
    private final GroundOperator[] ops;
    private final int[][] byPivot;
    private final int[] always;

    /** The index of a ground task's actions over its {@code fluents} atoms (GroundTask keeps one). */
    SuccessorIndex(List<GroundOperator> list, int fluents) {
        ops = list.toArray(new GroundOperator[0]);
        int[] needed = new int[fluents];
        for (GroundOperator op : ops) for (int p : op.pos()) needed[p]++;
        List<List<Integer>> filed = new ArrayList<>();
        for (int f = 0; f < fluents; f++) filed.add(new ArrayList<>());
        List<Integer> none = new ArrayList<>();
        for (int i = 0; i < ops.length; i++) {
            int[] pos = ops[i].pos();
            if (pos.length == 0) {
                none.add(i);
                continue;
            }
            int pivot = pos[0];
            for (int p : pos) if (needed[p] < needed[pivot]) pivot = p;
            filed.get(pivot).add(i);
        }
        byPivot = new int[fluents][];
        for (int f = 0; f < fluents; f++) byPivot[f] = filed.get(f).stream().mapToInt(Integer::intValue).toArray();
        always = none.stream().mapToInt(Integer::intValue).toArray();
    }

    int size() {
        return ops.length;
    }

    GroundOperator op(int index) {
        return ops[index];
    }

    /** The indices of the actions applicable in {@code state} (fluent preconditions only), ascending, into {@code out}. */
    int applicable(long[] state, int[] out) {
        int n = 0;
        for (int i : always) if (holdsNone(state, ops[i].neg())) out[n++] = i;
        for (int w = 0; w < state.length; w++) {
            for (long bitsLeft = state[w]; bitsLeft != 0; bitsLeft &= bitsLeft - 1) {
                int fluent = (w << 6) + Long.numberOfTrailingZeros(bitsLeft);
                for (int i : byPivot[fluent]) {
                    GroundOperator op = ops[i];
                    if (holdsAll(state, op.pos()) && holdsNone(state, op.neg())) out[n++] = i;
                }
            }
        }
        Arrays.sort(out, 0, n);
        return n;
    }

    /** The state that action {@code index} leads to from {@code state}: deletes first, then adds. */
    void apply(long[] state, int index, long[] into) {
        System.arraycopy(state, 0, into, 0, state.length);
        GroundOperator op = ops[index];
        for (int d : op.del()) into[d >>> 6] &= ~(1L << d);
        for (int a : op.add()) into[a >>> 6] |= 1L << a;
    }

    static boolean holdsAll(long[] state, int[] ids) {
        for (int id : ids) if ((state[id >>> 6] & (1L << id)) == 0) return false;
        return true;
    }

    static boolean holdsNone(long[] state, int[] ids) {
        for (int id : ids) if ((state[id >>> 6] & (1L << id)) != 0) return false;
        return true;
    }
}
