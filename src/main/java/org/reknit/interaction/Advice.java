package org.reknit.interaction;

import java.util.List;

import org.reknit.engine.Node;

/**
 * What should happen next ({@link Interaction#next()}, and the proposals the system makes on its own turn):
 * the system proposes to execute a task, the user should do one, an input is missing, a recipe must be
 * chosen, the focus is reiterated, or nothing is left.
 */
public sealed interface Advice extends Reply {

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
