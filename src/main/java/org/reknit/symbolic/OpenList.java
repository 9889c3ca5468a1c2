package org.reknit.symbolic;

import java.util.Arrays;

/**
 * A* open list: a binary heap of state handles ordered by f = g + h, then by h (nearer the goal first),
 * then by handle (older first), so that the order, and so the plan, is the same on every call. A state
 * reached again by a shorter path is pushed again; the stale entry is skipped when popped.
 */
final class OpenList {
    private long[] keys = new long[64];
    private int[] handles = new int[64];
    private int[] gs = new int[64];
    private int size;

    boolean isEmpty() {
        return size == 0;
    }

    void push(int handle, int g, int h) {
        if (size == keys.length) {
            keys = Arrays.copyOf(keys, size * 2);
            handles = Arrays.copyOf(handles, size * 2);
            gs = Arrays.copyOf(gs, size * 2);
        }
        long key = ((long) (g + h) << 32) | (h & 0xFFFF_FFFFL);
        int i = size++;
        while (i > 0) {
            int up = (i - 1) >>> 1;
            if (!before(key, handle, keys[up], handles[up])) break;
            move(up, i);
            i = up;
        }
        keys[i] = key;
        handles[i] = handle;
        gs[i] = g;
    }

    /** The f of the best entry (the list is not empty). */
    int peekF() {
        return (int) (keys[0] >>> 32);
    }

    int peekG() {
        return gs[0];
    }

    /** Removes the best entry and returns its handle. */
    int pop() {
        int top = handles[0];
        size--;
        if (size > 0) {
            long key = keys[size];
            int handle = handles[size];
            int g = gs[size];
            int i = 0;
            while (true) {
                int child = 2 * i + 1;
                if (child >= size) break;
                if (child + 1 < size && before(keys[child + 1], handles[child + 1], keys[child], handles[child])) child++;
                if (!before(keys[child], handles[child], key, handle)) break;
                move(child, i);
                i = child;
            }
            keys[i] = key;
            handles[i] = handle;
            gs[i] = g;
        }
        return top;
    }

    private void move(int from, int to) {
        keys[to] = keys[from];
        handles[to] = handles[from];
        gs[to] = gs[from];
    }

    private static boolean before(long key, int handle, long otherKey, int otherHandle) {
        return key < otherKey || (key == otherKey && handle < otherHandle);
    }
}
