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
        Reply.Shift, Reply.Unexplained, Reply.Repaired, Reply.NotRepaired, Reply.Warning, Reply.Advice {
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
     * A breakdown was repaired: the step that broke, the kind and why (the broken condition), the goal planned
     * for (the ground literals of the {@code condition} of {@code target}, the candidate the repairer chose)
     * and the plan spliced in.
     *
     * @param broken    the step whose condition broke
     * @param kind      the kind of breakdown
     * @param why       the broken condition, in words
     * @param goal      the goal planned for, as ground literals
     * @param condition which condition of {@code target} the goal is
     * @param target    the candidate the repairer chose
     * @param plan      the ground operators spliced in
     * @param text      the sentence CETask's Guide would print
     */
    record Repaired(Node broken, BreakdownKind kind, String why, String goal, Condition.Kind condition, Node target,
                    List<String> plan, String text) implements Reply { }

    /**
     * A breakdown the repairer could not mend: what broke, why, and why not ({@code cause}, {@code reason}).
     *
     * @param broken the step whose condition broke
     * @param kind   the kind of breakdown
     * @param why    the broken condition, in words
     * @param cause  why repair did not mend it, as a type
     * @param reason why repair did not mend it, in a sentence
     * @param text   the sentence CETask's Guide would print
     */
    record NotRepaired(Node broken, BreakdownKind kind, String why, RepairAttempt.Why cause, String reason, String text)
            implements Reply { }

    /**
     * A command that changed nothing, with the reason ("All input values must be defined--ignored.").
     *
     * @param text the sentence CETask's Guide would print
     */
    record Warning(String text) implements Reply { }

    /**
     * What should happen next ({@link Interaction#next()}, and the proposals the system makes on its own turn):
     * the system proposes to execute a task, the user should do one, an input is missing, a recipe must be
     * chosen, the focus is reiterated, or nothing is left.
     */
    sealed interface Advice extends Reply {

        /**
         * "Shall I execute X?": answer with yes or no.
         *
         * @param task the task the system would execute
         * @param text the sentence CETask's Guide would print
         */
        record ProposeExecute(Node task, String text) implements Advice { }

        /**
         * "Please X." or, for an optional step, "Optionally X.": the user's move.
         *
         * @param task the task the user should do
         * @param optional whether it is an optional step
         * @param text the sentence CETask's Guide would print
         */
        record UserShouldDo(Node task, boolean optional, String text) implements Advice { }

        /**
         * "What is the Y?": answer with {@link Interaction#answer}.
         *
         * @param task the task whose input is missing
         * @param slot the input slot's name
         * @param text the sentence CETask's Guide would print
         */
        record InputMissing(Node task, String slot, String text) implements Advice { }

        /**
         * "How do you want to achieve X?": answer with {@link Interaction#by}.
         *
         * @param task the task to decompose
         * @param choices the names of the recipes that apply
         * @param text the sentence CETask's Guide would print
         */
        record ChooseRecipe(Node task, List<String> choices, String text) implements Advice { }

        /**
         * "Let's achieve X.": the focus still has something live below it, but nothing above applies.
         *
         * @param task the plan in focus
         * @param text the sentence CETask's Guide would print
         */
        record Continue(Node task, String text) implements Advice { }

        /**
         * "I don't know what we're doing." (no focus) or "I don't know what to do next."
         *
         * @param noFocus whether there is no focus at all
         * @param text the sentence CETask's Guide would print
         */
        record NothingLeft(boolean noFocus, String text) implements Advice { }
    }
}
