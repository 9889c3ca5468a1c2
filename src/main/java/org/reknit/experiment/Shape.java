package org.reknit.experiment;

import java.util.Locale;

/**
 * The paper's model shape R x S x D: {@code recipes} per abstract task, {@code steps} per recipe and
 * {@code depth} levels of abstract tasks above the primitives (depth 1: the goal's steps are primitives).
 */
public record Shape(int recipes, int steps, int depth) {
    public Shape {
        if (recipes < 1 || steps < 1 || depth < 1) {
            throw new IllegalArgumentException("shape needs R, S and D of at least 1, got "
                    + recipes + "x" + steps + "x" + depth);
        }
    }

    /** Parses {@code RxSxD}, e.g. {@code 3x3x3}. */
    public static Shape parse(String text) {
        String[] parts = text.trim().toLowerCase(Locale.ROOT).split("x");
        if (parts.length != 3) {
            throw new IllegalArgumentException("shape '" + text + "' is not of the form RxSxD, e.g. 3x3x3");
        }
        try {
            return new Shape(Integer.parseInt(parts[0]), Integer.parseInt(parts[1]), Integer.parseInt(parts[2]));
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("shape '" + text + "' is not of the form RxSxD, e.g. 3x3x3");
        }
    }

    /** Primitive tasks in the executed tree: S^D. */
    public long primitiveCount() {
        long n = 1;
        for (int i = 0; i < depth; i++) n *= steps;
        return n;
    }

    @Override
    public String toString() {
        return recipes + "x" + steps + "x" + depth;
    }
}
