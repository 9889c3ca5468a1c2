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
        return predicate + "/" + args.size();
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
