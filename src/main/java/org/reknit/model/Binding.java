package org.reknit.model;

/**
 * A binding {@code slot="$step.slot" value="expr"}. {@code target} is the step name, or "this" for the
 * decomposed task; {@code targetSlot} the slot name. The value is a JavaScript expression.
 */
public record Binding(String target, String targetSlot, String value, SourceLocation location) {
    /** The slot attribute as written, e.g. {@code $b.input}. */
    public String slotExpression() {
        return "$" + target + "." + targetSlot;
    }
}
