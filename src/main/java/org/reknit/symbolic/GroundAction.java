package org.reknit.symbolic;

import java.util.List;
import java.util.Objects;

/** A ground operator in the report form: {@code unlock(door1)}, or {@code getBulb} without arguments. */
public record GroundAction(String operator, List<String> args) {
    public GroundAction {
        Objects.requireNonNull(operator, "operator");
        args = List.copyOf(args);
    }

    public static GroundAction of(String operator, String... args) {
        return new GroundAction(operator, List.of(args));
    }

    @Override
    public String toString() {
        return args.isEmpty() ? operator : operator + "(" + String.join(",", args) + ")";
    }
}
