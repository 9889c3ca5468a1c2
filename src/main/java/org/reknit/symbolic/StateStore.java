package org.reknit.symbolic;

import java.util.Arrays;
import java.util.BitSet;

/**
 * The states of one search, packed: each state is {@code words} longs of fluent bits in one growing array,
 * named by its handle (the order of generation), with its parent and the action that made it, and an
 * open-addressing hash table over the handles for duplicate detection. A million states of a few dozen
 * fluents take tens of megabytes and no object per state, so the cost of a lookup does not grow with the
 * number of states (a {@code HashMap<BitSet, Integer>} allocates three objects per state and its GC cost
 * grows with the live set).
 */
final class StateStore {
    private final int words;
    private long[] bits;
    private int[] parent;
    private int[] via;
    private int size;
    private int[] table; // handle + 1, 0 = empty
    private int mask;

    StateStore(int fluents) {
        words = Math.max(1, (fluents + 63) >>> 6);
        bits = new long[words * 64];
        parent = new int[64];
        via = new int[64];
        table = new int[256];
        mask = table.length - 1;
    }

    int words() {
        return words;
    }

    int size() {
        return size;
    }

    int parent(int handle) {
        return parent[handle];
    }

    int via(int handle) {
        return via[handle];
    }

    boolean get(int handle, int fluent) {
        return (bits[handle * words + (fluent >>> 6)] & (1L << fluent)) != 0;
    }

    /** Copies the bits of {@code handle} into {@code into}. */
    void read(int handle, long[] into) {
        System.arraycopy(bits, handle * words, into, 0, words);
    }

    static long[] pack(BitSet set, int words) {
        long[] out = new long[words];
        long[] raw = set.toLongArray();
        System.arraycopy(raw, 0, out, 0, Math.min(raw.length, words));
        return out;
    }

    /** The handle of a state equal to {@code state}, or -1. */
    int find(long[] state) {
        for (int slot = hash(state) & mask; ; slot = (slot + 1) & mask) {
            int entry = table[slot];
            if (entry == 0) return -1;
            if (equalsAt(entry - 1, state)) return entry - 1;
        }
    }

    /** Adds {@code state} (not present: the caller has checked with {@link #find}) and returns its handle. */
    int add(long[] state, int from, int action) {
        int handle = size;
        if ((handle + 1) * words > bits.length) bits = Arrays.copyOf(bits, bits.length * 2);
        if (handle == parent.length) {
            parent = Arrays.copyOf(parent, handle * 2);
            via = Arrays.copyOf(via, handle * 2);
        }
        System.arraycopy(state, 0, bits, handle * words, words);
        parent[handle] = from;
        via[handle] = action;
        size++;
        if (size * 2 > table.length) rehash();
        else insert(handle, hash(state));
        return handle;
    }

    /** A cheaper parent for a state already stored (A* found a shorter path to it). */
    void reparent(int handle, int from, int action) {
        parent[handle] = from;
        via[handle] = action;
    }

    private void insert(int handle, int hash) {
        int slot = hash & mask;
        while (table[slot] != 0) slot = (slot + 1) & mask;
        table[slot] = handle + 1;
    }

    private void rehash() {
        table = new int[table.length * 2];
        mask = table.length - 1;
        long[] state = new long[words];
        for (int h = 0; h < size; h++) {
            read(h, state);
            insert(h, hash(state));
        }
    }

    private boolean equalsAt(int handle, long[] state) {
        int base = handle * words;
        for (int w = 0; w < words; w++) if (bits[base + w] != state[w]) return false;
        return true;
    }

    private static int hash(long[] state) {
        long h = 0x9E3779B97F4A7C15L;
        for (long w : state) {
            h ^= w;
            h *= 0xBF58476D1CE4E5B9L;
            h ^= h >>> 31;
        }
        return (int) (h ^ (h >>> 32));
    }
}
