package org.reknit.model;

import java.util.Arrays;
import java.util.concurrent.ConcurrentHashMap;

/**
 * Predicate indicators ({@code at/2}) made once per name and arity. Planning and checking look indicators up in
 * hash sets for every atom they touch; a string built anew each time has its hash computed anew each time
 * (1.5 % of grounding went to that), while the one kept here computes it once. Atoms are records and cannot
 * keep it themselves. Bounded: past {@link #MAX_PREDICATES} names, indicators are built and not kept.
 */
public final class Indicators {
    static final int MAX_PREDICATES = 100_000;
    private static final int MAX_ARITY = 16;
    private static final ConcurrentHashMap<String, String[]> BY_PREDICATE = new ConcurrentHashMap<>();

    private Indicators() { }

    public static String of(String predicate, int arity) {
        String[] known = BY_PREDICATE.get(predicate);
        if (known != null && arity < known.length && known[arity] != null) return known[arity];
        String made = predicate + "/" + arity;
        if (arity >= MAX_ARITY || BY_PREDICATE.size() >= MAX_PREDICATES) return made;
        // copied on write: a reader holding the old array sees a complete one (or misses, and builds the string)
        BY_PREDICATE.compute(predicate, (name, old) -> {
            String[] next = old == null ? new String[arity + 1] : Arrays.copyOf(old, Math.max(old.length, arity + 1));
            if (next[arity] == null) next[arity] = made;
            return next;
        });
        return BY_PREDICATE.get(predicate)[arity];
    }
}
