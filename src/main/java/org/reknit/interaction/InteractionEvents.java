package org.reknit.interaction;

import java.util.Locale;

import org.reknit.trace.TraceEvent;

/**
 * What an interaction puts on the one event stream: each turn as it starts ({@link TurnTaken}), each reply
 * and advice as it is given ({@link ReplyGiven}, the typed {@link Reply} itself), and each turn's result as
 * it ends ({@link TurnEnded}).
 */
public final class InteractionEvents {
    private InteractionEvents() { }

    /** The turns a host or the person can take (CETask's console commands). */
    public enum Command {
        /** {@link Interaction#task}. */ TASK,
        /** {@link Interaction#done}. */ DONE,
        /** {@link Interaction#execute}. */ EXECUTE,
        /** {@link Interaction#answer(java.util.Map)}. */ ANSWER,
        /** {@link Interaction#by}. */ BY,
        /** {@link Interaction#yes}. */ YES,
        /** {@link Interaction#no}. */ NO,
        /** {@link Interaction#next}. */ NEXT,
        /** {@link Interaction#authorize}. */ AUTHORIZE,
        /** {@link Interaction#eval}. */ EVAL,
        /** {@link Interaction#clear}. */ CLEAR,
        /** {@link Interaction#load}. */ LOAD;

        /** {@return the console's word for it ("done")} */
        public String word() { return name().toLowerCase(Locale.ROOT); }
    }

    /**
     * A turn starts.
     *
     * @param command the turn
     * @param task    the task it names, or null
     */
    public record TurnTaken(Command command, String task) implements TraceEvent { }

    /**
     * A reply or advice is given.
     *
     * @param reply the reply, typed
     */
    public record ReplyGiven(Reply reply) implements TraceEvent {
        /** {@return its sentence} */
        public String text() { return reply.text(); }

        /** {@return true for advice (what should happen next)} */
        public boolean advice() { return reply instanceof Reply.Advice; }
    }

    /**
     * A turn ends, with its result (its kind, the plan concerned and every reply, in order).
     *
     * @param command the turn
     * @param turn    its result
     */
    public record TurnEnded(Command command, Turn turn) implements TraceEvent { }
}
