package org.reknit.engine;

/**
 * Execution can go no further at {@code node} for the reason {@code kind}, and the goal is not finished.
 * {@code detail} is a sentence for people.
 */
public record Breakdown(BreakdownKind kind, Node node, String detail) {
}
