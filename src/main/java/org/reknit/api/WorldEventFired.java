package org.reknit.api;

import org.reknit.trace.TraceEvent;

/** A scenario event ran in the world; {@code error} is set if its script failed. */
public record WorldEventFired(String label, String trigger, String node, String task, String error) implements TraceEvent {
    public String type() { return "world-event"; }
}
