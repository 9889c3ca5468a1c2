package org.reknit.interaction;

import java.util.List;

import org.reknit.engine.Node;

/**
 * What Reknit says in a dialogue, as data: each reply has its kind, the plan it is about, and the sentence
 * CETask's Guide would print ({@link #text()}). Hosts that render their own sentences switch on the type.
 */
public sealed interface Reply permits Reply.Started, Reply.Ok, Reply.Executed, Reply.Completed, Reply.Failed,
        Reply.Shift, Reply.Unexplained, Reply.Repaired, Reply.Warning, Advice {
    /** {@return the sentence CETask's Guide would print} */
    String text();

    /**
     * "Let's start to achieve A."
     *
     * @param goal the plan started
     * @param text the sentence CETask's Guide would print
     */
    record Started(Node goal, String text) implements Reply { }

    /**
     * "Ok."
     *
     * @param text the sentence CETask's Guide would print
     */
    record Ok(String text) implements Reply { }

    /**
     * "Done execute F.": the system executed a task.
     *
     * @param task the task executed
     * @param text the sentence CETask's Guide would print
     */
    record Executed(Node task, String text) implements Reply { }

    /**
     * "Completed achieve D."
     *
     * @param task the plan completed
     * @param text the sentence CETask's Guide would print
     */
    record Completed(Node task, String text) implements Reply { }

    /**
     * "Failed achieve A ..."
     *
     * @param task the plan that failed
     * @param text the sentence CETask's Guide would print
     */
    record Failed(Node task, String text) implements Reply { }

    /**
     * "We have not finished achieve D.": the focus left a started, unfinished plan.
     *
     * @param task the unfinished plan
     * @param text the sentence CETask's Guide would print
     */
    record Shift(Node task, String text) implements Reply { }

    /**
     * "I don't know why you did that.": an occurrence that no live plan explains (added under the focus).
     *
     * @param task the id of the task that occurred
     * @param text the sentence CETask's Guide would print
     */
    record Unexplained(String task, String text) implements Reply { }

    /**
     * A breakdown was repaired: why (the broken condition), the goal chosen and the plan spliced in.
     *
     * @param broken the plan whose condition broke
     * @param why the broken condition, in words
     * @param goal the symbolic goal repair planned for
     * @param plan the ground operators spliced in
     * @param text the sentence CETask's Guide would print
     */
    record Repaired(Node broken, String why, String goal, List<String> plan, String text) implements Reply { }

    /**
     * A command that changed nothing, with the reason ("All input values must be defined--ignored.").
     *
     * @param text the sentence CETask's Guide would print
     */
    record Warning(String text) implements Reply { }
}
