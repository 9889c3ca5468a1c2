package org.reknit.interaction;

import org.reknit.trace.TraceEvent;

/** What an interaction puts on the one event stream: each turn as it starts, and each reply given. */
public final class InteractionEvents {
    private InteractionEvents() { }

    /** A turn: {@code kind} is the command ("task", "done", "next", ...), {@code task} the task named, if any. */
    public record TurnTaken(String kind, String task) implements TraceEvent { }

    /**
     * A reply, as given: hosts decide on its type ({@code reply() instanceof Reply.Warning}), not on a name.
     *
     * @param reply the reply
     */
    public record ReplyGiven(Reply reply) implements TraceEvent {
        /** {@return its record name ({@code ProposeExecute}, {@code Ok}, ...), for traces} */
        public String kind() { return reply.getClass().getSimpleName(); }

        /** {@return its sentence} */
        public String text() { return reply.text(); }

        /** {@return whether it is an {@link Advice}} */
        public boolean advice() { return reply instanceof Advice; }
    }
}
