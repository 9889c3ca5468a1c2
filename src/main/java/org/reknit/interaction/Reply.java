package org.reknit.interaction;

import java.util.List;

import org.reknit.engine.BreakdownKind;
import org.reknit.engine.Node;
import org.reknit.model.Condition;
import org.reknit.repair.RepairAttempt;

/**
 * What Reknit says in a dialogue, as data: each reply has its kind, the plan it is about, and the sentence
 * CETask's Guide would print ({@link #text()}). Hosts that render their own sentences switch on the type.
 */
public sealed interface Reply permits Reply.Started, Reply.Ok, Reply.Executed, Reply.Completed, Reply.Failed,
        Reply.Shift, Reply.Unexplained, Reply.Repaired, Reply.NotRepaired, Reply.Warning, Advice {
    /** @return the sentence CETask's Guide would print */
    String text();

    /** "Let's start to achieve A." */
    record Started(Node goal, String text) implements Reply { }

    /** "Ok." */
    record Ok(String text) implements Reply { }

    /** "Done execute F.": the system executed a task. */
    record Executed(Node task, String text) implements Reply { }

    /** "Completed achieve D." */
    record Completed(Node task, String text) implements Reply { }

    /** "Failed achieve A ..." */
    record Failed(Node task, String text) implements Reply { }

    /** "We have not finished achieve D.": the focus left a started, unfinished plan. */
    record Shift(Node task, String text) implements Reply { }

    /** "I don't know why you did that.": an occurrence that no live plan explains (added under the focus). */
    record Unexplained(String task, String text) implements Reply { }

    /**
     * A breakdown was repaired: the step that broke, the kind and why (the broken condition), the goal planned
     * for (the ground literals of the {@code condition} of {@code target}, the candidate the repairer chose)
     * and the plan spliced in.
     */
    record Repaired(Node broken, BreakdownKind kind, String why, String goal, Condition.Kind condition, Node target,
                    List<String> plan, String text) implements Reply { }

    /** A breakdown the repairer could not mend: what broke, why, and why not ({@code cause}, {@code reason}). */
    record NotRepaired(Node broken, BreakdownKind kind, String why, RepairAttempt.Why cause, String reason, String text)
            implements Reply { }

    /** A command that changed nothing, with the reason ("All input values must be defined--ignored."). */
    record Warning(String text) implements Reply { }
}
