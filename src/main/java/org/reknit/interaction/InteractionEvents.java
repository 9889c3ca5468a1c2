package org.reknit.interaction;

import org.reknit.trace.TraceEvent;

/** What an interaction puts on the one event stream: each turn as it starts, and each reply given. */
public final class InteractionEvents {
    private InteractionEvents() { }

    /** A turn: {@code kind} is the command ("task", "done", "next", ...), {@code task} the task named, if any. */
    public record TurnTaken(String kind, String task) implements TraceEvent { }

    /** A reply, as given: hosts decide on its type ({@code reply() instanceof Reply.Warning}), not on a name. */
    public record ReplyGiven(Reply reply) implements TraceEvent {
        /** Its record name ({@code ProposeExecute}, {@code Ok}, ...), for traces. */
        public String kind() { return reply.getClass().getSimpleName(); }

        public String text() { return reply.text(); }

        public boolean advice() { return reply instanceof Advice; }
    }
}
