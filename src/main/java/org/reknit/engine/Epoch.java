package org.reknit.engine;

/**
 * Counts the changes that can undo what a node learned about its surroundings. Being released (no
 * predecessor, here or above, holds it back) and a recipe's finished prefix only grow while execution runs
 * forward; tree surgery and retries can shrink them, and bump the epoch so the cached facts are recomputed.
 * This keeps the cost of a step independent of how many siblings came before (docs/ENGINE.md).
 */
final class Epoch {
    private int value;

    int value() {
        return value;
    }

    void bump() {
        value++;
    }
}
