package org.reknit.trace;

/**
 * Something that happened during a run. Each layer defines its own event records; all of them go to the
 * one {@link EventStream}, which the text trace, the JSON report and tests read. Records are serialized
 * to JSON by their components, with {@link #type()} added.
 */
public interface TraceEvent {
    /** A short kebab-case name: {@code condition}, {@code task-started}, {@code breakdown}, ... */
    String type();
}
