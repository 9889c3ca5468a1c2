package org.reknit.interaction;

import org.reknit.trace.TraceEvent;

/** What an interaction puts on the one event stream: each turn as it starts, and each reply given. */
public final class InteractionEvents {
    private InteractionEvents() { }

    /**
     * A turn, as it starts.
     *
     * @param kind the command ("task", "done", "next", ...)
     * @param task the task named; null if none
     */
    public record TurnTaken(String kind, String task) implements TraceEvent { }

    /**
     * A reply given.
     *
     * @param kind   its record name ({@code ProposeExecute}, {@code Ok}, ...)
     * @param text   its sentence
     * @param advice whether it is an {@link Advice}
     */
    public record ReplyGiven(String kind, String text, boolean advice) implements TraceEvent { }
}
