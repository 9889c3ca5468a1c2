package org.reknit.interaction;

import java.util.List;
import java.util.Optional;

import org.reknit.engine.Node;

/**
 * The result of one turn: what the turn did ({@link Kind}), the plan it concerned (null if none), and
 * everything said in answer, in order, including the system's own moves after it.
 *
 * @param kind    what the turn did
 * @param task    the plan it concerned, or null
 * @param replies everything said, in order
 */
public record Turn(Kind kind, Node task, List<Reply> replies) {
    /**
     * Copies the replies.
     *
     * @param kind    what the turn did
     * @param task    the plan it concerned, or null
     * @param replies everything said, in order
     */
    public Turn {
        replies = List.copyOf(replies);
    }

    /** What a turn did. */
    public enum Kind {
        /** A new top-level goal. */ STARTED,
        /** The task named matched a plan already there (it may have received slot values). */ MATCHED,
        /** The user's occurrence was explained by a plan. */ DONE,
        /** The user's occurrence was explained by no plan. */ UNEXPLAINED,
        /** A proposal was accepted. */ ACCEPTED,
        /** A proposal was rejected. */ REJECTED,
        /** A recipe was chosen. */ CHOSEN,
        /** Advice was asked for. */ ADVISED,
        /** Something else that changes the state (clear, authorize, eval). */ CHANGED,
        /** Nothing happened: see the warning. */ IGNORED
    }

    /** {@return the last advice given in this turn, if any} */
    public Optional<Reply.Advice> advice() {
        for (int i = replies.size() - 1; i >= 0; i--) if (replies.get(i) instanceof Reply.Advice a) return Optional.of(a);
        return Optional.empty();
    }
}
