package org.reknit.symbolic;

import java.util.List;
import java.util.Objects;

/** A ground fluent such as {@code at(robot,room2)} or {@code raining}. Arguments are objects or numbers. */
public record GroundAtom(String predicate, List<String> args) implements Comparable<GroundAtom> {
    public GroundAtom {
        Objects.requireNonNull(predicate, "predicate");
        args = List.copyOf(args);
    }

    public static GroundAtom of(String predicate, String... args) {
        return new GroundAtom(predicate, List.of(args));
    }

    public String indicator() {
        return args.isEmpty() ? Indicators.nullary(predicate) : predicate + "/" + args.size();
    }

    /** Nullary indicators, asked for millions of times in worlds of propositional facts, made once each. */
    private static final class Indicators {
        private static final java.util.concurrent.ConcurrentHashMap<String, String> NULLARY = new java.util.concurrent.ConcurrentHashMap<>();

        static String nullary(String predicate) {
            String indicator = NULLARY.get(predicate);
            if (indicator != null) return indicator;
            if (NULLARY.size() > 100_000) return predicate + "/0";
            return NULLARY.computeIfAbsent(predicate, p -> p + "/0");
        }
    }

    @Override
    public int compareTo(GroundAtom o) {
        int c = predicate.compareTo(o.predicate);
        if (c != 0) return c;
        c = Integer.compare(args.size(), o.args.size());
        if (c != 0) return c;
        for (int i = 0; i < args.size(); i++) {
            c = args.get(i).compareTo(o.args.get(i));
            if (c != 0) return c;
        }
        return 0;
    }

    @Override
    public String toString() {
        return args.isEmpty() ? predicate : predicate + "(" + String.join(",", args) + ")";
    }
}
