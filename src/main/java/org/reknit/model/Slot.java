package org.reknit.model;

/**
 * An input or output slot of a task class. {@code type} may be null (the extension namespace makes it
 * optional); {@code modified} names the output an input becomes, or is null.
 */
public record Slot(String name, String type, boolean input, String modified, SourceLocation location) {
}
